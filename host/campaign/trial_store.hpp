#pragma once
// The durable record of finished trials: one small file per trial,
// records/<task>.csv (a header line and one row), written to a temporary
// name, fsync'ed, renamed into place and the directory fsync'ed, before the
// next trial starts. A trial is done exactly when its record exists, so a
// campaign killed at any moment (SIGKILL included) loses at most the trial
// that was running, and --resume runs exactly the tasks without a record.
// Temporary files a kill left behind are removed on resume.
//
// A record proves what it is: its first line names the campaign (a hash of
// the resolved campaign.toml) and the task, and its identifying columns
// (point, fidelity, sweep values, trial, seed) must be the task's. A record
// that does not (copied under another name, from another campaign, cut
// short, binary, with columns semta never writes) is refused by check();
// a resume sets it aside in records/rejected/ and runs its task again.
#include <filesystem>
#include <optional>
#include <set>
#include <string>
#include <vector>

#include "campaign/trial_fields.hpp"

namespace semta::campaign {

// Trial records are a few KiB; larger is not a record.
inline constexpr std::size_t kMaxTrialRecordBytes = 256 * 1024;

// The identity records carry: a hash of the campaign's resolved campaign.toml.
std::string campaign_identity(const Campaign& c);

class TrialStore {
 public:
  // campaign_id: what write() puts in each record's first line (campaign_identity).
  explicit TrialStore(std::filesystem::path campaign_dir, std::string campaign_id = {});

  const std::filesystem::path& dir() const { return records_; }
  void create() const;  // the records/ folder (IoError when it cannot)
  void remove_temporaries() const;

  void write(long long task, const Fields& fields) const;
  // The tasks with a record file (records/<nine digits>.csv), checked or not.
  std::set<long long> done() const;
  // Throws IoError for a record that cannot be read or parsed.
  Fields read(long long task) const;
  std::filesystem::path path(long long task) const;

  // Why the record of `task` is not the record of that task of campaign `c`
  // (whose points are `points`), or "" when it is.
  std::string check(long long task, const Campaign& c, const std::vector<Point>& points) const;

  // Every *.csv in records/ that is not a good record of `c` (a name that
  // is no task of it, or a record check() refuses), with the reason.
  struct Rejected {
    std::filesystem::path file;
    std::string reason;
  };
  std::vector<Rejected> audit(const Campaign& c, const std::vector<Point>& points) const;
  // The *.csv files in records/ (temporaries and records/rejected/ left out).
  std::vector<std::filesystem::path> record_files() const;
  // Moves a rejected file to records/rejected/ (a new name there); returns where.
  std::filesystem::path set_aside(const std::filesystem::path& file) const;

 private:
  std::filesystem::path records_;
  std::string campaign_id_;
};

// The task of a record file name ("000000042.csv": 42), or -1 for any other name.
long long record_task(const std::string& file_name);

// Writes `content` to `path` so that after return it survives a crash:
// temporary file, fsync, rename, fsync of the directory.
void write_file_durable(const std::filesystem::path& path, const std::string& content);

// CSV fields with quotes where a field has a comma, quote or newline.
std::string csv_line(const std::vector<std::string>& fields);
std::vector<std::string> parse_csv_line(const std::string& line);

}  // namespace semta::campaign
