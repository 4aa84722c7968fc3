#pragma once
// What the server keeps under --data: semta.db (SQLite, WAL) with the runs,
// their units' uploads and their results, and blobs/<2 hex>/<sha256>, every
// file received or produced, named by its content hash (so the same content
// is stored once, and no name a client sent is ever a path).
//
// Order of writes: a blob is complete (temporary name, then rename) before
// the row that names it commits, so a killed server leaves at worst an
// unreferenced blob or a temporary file (removed at the next start), never
// a row without its file. An upload is answered 2xx only after its commit.
//
// Run status: receiving -> processing (every expected unit is in, or
// processing was asked for) -> processed | failed. A run found `processing`
// at start was cut off by a crash and is processed again (resume). A failed
// run goes back to receiving (or processing, when complete) when a unit
// sends corrected files, and to processing when asked again.
#include <filesystem>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

#include "core/errors.hpp"
#include "server/sqlite_db.hpp"
#include "server/unit_upload.hpp"

namespace semta::server {

// The request contradicts what is stored (409): another upload for the same
// unit, another number of expected units.
class Conflict : public InputError {
 public:
  using InputError::InputError;
};

struct UploadInfo {
  int unit = 0;
  std::string digest;
  std::int64_t bytes = 0;
  double received_s = 0;
};

struct RunInfo {
  std::string name;
  int expected_units = 0;
  std::string status;
  std::string message;
  int times_processed = 0;  // completed processings (processed or failed)
  int units_processed = 0;  // units in the latest result
  double created_s = 0, updated_s = 0;
  std::vector<UploadInfo> uploads;  // by unit
  std::vector<std::string> results;  // result file names
};

struct PutOutcome {
  bool stored = false;         // false: this exact upload was already stored
  bool start_processing = false;  // the run just became complete: hand it to the worker
};

class RunStore {
 public:
  explicit RunStore(const std::filesystem::path& data_dir);

  // Creates a run expecting `expected_units`; true when created, false when
  // it exists with the same count. Conflict when the count differs.
  bool create_run(const std::string& name, int expected_units);

  // Stores one unit's upload (creating the run with `expected_units` if
  // new). Conflict when the unit already sent different files (unless the
  // run failed: then the new files replace them), when the run expects
  // another number of units, or when another unit of the run sent another
  // scenario.toml.
  PutOutcome put_upload(const std::string& run, int unit, int expected_units, const UploadFiles& files);

  // receiving|processed|failed -> processing; false when already processing
  // or no unit has arrived. Throws InputError for an unknown run.
  bool request_processing(const std::string& run);

  // Runs left `processing` by a previous process (to resume).
  std::vector<std::string> runs_processing();

  // Every stored upload of a run, by unit.
  std::map<int, UploadFiles> uploads(const std::string& run);

  // Records the outcome of a processing over `units` units. Returns true when
  // more units arrived meanwhile and the run is complete again: process it again.
  bool finish_processing(const std::string& run, int units, const std::map<std::string, std::string>& files,
                         bool ok, const std::string& message);

  std::vector<RunInfo> list_runs();
  std::optional<RunInfo> run(const std::string& name);
  std::optional<std::string> result(const std::string& run, const std::string& file);

  // Number of blob files and upload rows (for tests and /api/health).
  std::size_t blob_count() const;

 private:
  std::string put_blob(const std::string& content);  // returns its sha256
  std::string read_blob(const std::string& sha) const;
  std::optional<std::int64_t> run_id(const std::string& name);
  RunInfo read_run(Statement& s);

  std::filesystem::path data_dir_, blobs_, tmp_;
  std::mutex mutex_;  // the one connection; blob I/O happens outside it
  SqliteDb db_;
};

}  // namespace semta::server
