#pragma once
// Compiled OpenCL programs, built once per process and kept on disk keyed by
// (source hash, device, driver version, build options) so that a second run
// does not recompile. Owned by a ClContext, never global.
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <string_view>

#include "cl/device.hpp"
#include "cl/handles.hpp"

namespace semta::cl {

class ProgramCache {
 public:
  struct Stats {
    int memory_hits = 0;
    int disk_hits = 0;
    int builds = 0;
  };

  // `dir` empty: memory only.
  ProgramCache(cl_context context, DeviceInfo device, std::filesystem::path dir);

  // The built program for kernels/<file> with `options` (-D ... flags).
  // A build failure throws ClError carrying the build log.
  cl_program get(std::string_view file, const std::string& options);

  const Stats& stats() const { return stats_; }

  // Called with the kernel file just before a program is compiled from
  // source (not when it comes from memory or disk), so a front end can say
  // what the wait is for.
  void set_build_notice(std::function<void(std::string_view file)> notice) { notice_ = std::move(notice); }
  const std::filesystem::path& dir() const { return dir_; }

  // $SEMTA_CACHE_DIR, else $XDG_CACHE_HOME/semta, else ~/.cache/semta.
  static std::filesystem::path default_dir();

 private:
  ProgramHandle build_from_source(const std::string& source, const std::string& options, std::string_view file);
  ProgramHandle load_binary(const std::filesystem::path& path, const std::string& key, const std::string& options);
  void store_binary(cl_program program, const std::filesystem::path& path, const std::string& key);

  cl_context context_;
  DeviceInfo device_;
  std::filesystem::path dir_;
  std::map<std::string, ProgramHandle> programs_;
  Stats stats_;
  std::function<void(std::string_view)> notice_;
};

}  // namespace semta::cl
