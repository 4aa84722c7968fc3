#pragma once
// save_sigmf: each unit's receive signal as <filename>_unit<N>.sigmf-data and
// .sigmf-meta in the run directory (io/sigmf_format.hpp). The samples go to
// the data file's temporary as each CPI is produced (nothing of the run is
// buffered but the metadata); commit() writes the metadata and moves both
// files into place once the run is complete, like the run's other files.
// Files not committed are removed.
#include <filesystem>
#include <fstream>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <vector>

#include "engine/recording.hpp"
#include "io/run_directory.hpp"

namespace semta::io {

class SigmfUnitWriter;

class SigmfRecordings {
 public:
  SigmfRecordings(const RunDirectory& dir, std::string prefix);
  ~SigmfRecordings();
  SigmfRecordings(const SigmfRecordings&) = delete;
  SigmfRecordings& operator=(const SigmfRecordings&) = delete;

  // engine::RunOptions::recorder: one writer per unit (units may run concurrently).
  engine::RecorderFactory factory();
  // Every unit's metadata written and both files renamed; the paths of the .sigmf-meta files.
  std::vector<std::filesystem::path> commit();

 private:
  std::filesystem::path dir_;
  std::string prefix_;
  double epoch_s_;  // UTC of the run's start: core:datetime is this plus the simulated time
  std::mutex mutex_;
  std::vector<std::shared_ptr<SigmfUnitWriter>> units_;
};

// The path of the .sigmf-data beside a .sigmf-meta (or a base name).
std::filesystem::path sigmf_data_path(const std::filesystem::path& meta);

// ISO-8601 UTC of an epoch (seconds since 1970) plus t seconds, microseconds.
std::string iso8601_utc(double epoch_s);

}  // namespace semta::io
