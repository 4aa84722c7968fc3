#pragma once
// The durable record of finished trials: one small file per trial,
// records/<task>.csv (a header line and one row), written to a temporary
// name, fsync'ed, renamed into place and the directory fsync'ed, before the
// next trial starts. A trial is done exactly when its record exists, so a
// campaign killed at any moment (SIGKILL included) loses at most the trial
// that was running, and --resume runs exactly the tasks without a record.
// Temporary files a kill left behind are removed on resume.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "campaign/trial_fields.hpp"

namespace semta::campaign {

class TrialStore {
 public:
  explicit TrialStore(std::filesystem::path campaign_dir);

  const std::filesystem::path& dir() const { return records_; }
  void create() const;  // the records/ folder (IoError when it cannot)
  void remove_temporaries() const;

  void write(long long task, const Fields& fields) const;
  std::set<long long> done() const;
  // Throws IoError for a record that cannot be read or parsed.
  Fields read(long long task) const;
  std::filesystem::path path(long long task) const;

 private:
  std::filesystem::path records_;
};

// Writes `content` to `path` so that after return it survives a crash:
// temporary file, fsync, rename, fsync of the directory.
void write_file_durable(const std::filesystem::path& path, const std::string& content);

// CSV fields with quotes where a field has a comma, quote or newline.
std::string csv_line(const std::vector<std::string>& fields);
std::vector<std::string> parse_csv_line(const std::string& line);

}  // namespace semta::campaign
