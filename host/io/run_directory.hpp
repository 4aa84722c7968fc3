#pragma once
// The run directory (docs/run-directory.md): <out>/<filename>[_<UTC timestamp>], never
// an existing directory (a suffix _2, _3, ... is added), so nothing a user
// made is overwritten. Every file is written atomically (io/atomic_file.hpp).
#include <filesystem>
#include <string>
#include <vector>

namespace semta::io {

class RunDirectory {
 public:
  // Creates the directory. timestamp: e.g. "20261214T021500Z" or empty.
  RunDirectory(const std::filesystem::path& parent, const std::string& prefix, const std::string& timestamp);

  // A run directory that exists already (semta plot): nothing is created.
  static RunDirectory existing(const std::filesystem::path& path);

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path file(const std::string& name) const { return path_ / name; }

  // Files present under final names (for the interruption message).
  std::vector<std::string> kept_files() const;
  // Removes temporary files left by an interrupted writer (semta's or semta.plot's).
  void remove_temporaries() const;

 private:
  RunDirectory() = default;
  std::filesystem::path path_;
};

std::string utc_timestamp();

// An output folder semta can make or use, checked before anything is
// written: InputError naming `named_by` ("--out") and the path when a file
// is in its place, it lies under a file, or the folder it would be made in
// cannot be written (read-only mount, no permission).
void check_output_folder(const std::filesystem::path& dir, const std::string& named_by);

}  // namespace semta::io
