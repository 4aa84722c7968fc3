#include "server/run_store.hpp"

#include <atomic>
#include <chrono>
#include <fstream>
#include <sstream>
#include <unistd.h>

#include "server/content_hash.hpp"

namespace semta::server {
namespace fs = std::filesystem;
namespace {

double now_s() {
  return std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
}

constexpr const char* kSchema = R"sql(
CREATE TABLE IF NOT EXISTS runs(
  id INTEGER PRIMARY KEY, name TEXT UNIQUE NOT NULL, expected_units INTEGER NOT NULL,
  status TEXT NOT NULL, message TEXT NOT NULL DEFAULT '', times_processed INTEGER NOT NULL DEFAULT 0,
  units_processed INTEGER NOT NULL DEFAULT 0, created REAL NOT NULL, updated REAL NOT NULL);
CREATE TABLE IF NOT EXISTS uploads(
  id INTEGER PRIMARY KEY, run_id INTEGER NOT NULL REFERENCES runs(id), unit INTEGER NOT NULL,
  digest TEXT NOT NULL, bytes INTEGER NOT NULL, received REAL NOT NULL, UNIQUE(run_id, unit));
CREATE TABLE IF NOT EXISTS upload_files(
  upload_id INTEGER NOT NULL REFERENCES uploads(id), name TEXT NOT NULL, sha256 TEXT NOT NULL,
  PRIMARY KEY(upload_id, name));
CREATE TABLE IF NOT EXISTS results(
  run_id INTEGER NOT NULL REFERENCES runs(id), name TEXT NOT NULL, sha256 TEXT NOT NULL,
  PRIMARY KEY(run_id, name));
)sql";

std::atomic<unsigned long> g_blob_counter{0};

}  // namespace

RunStore::RunStore(const fs::path& data_dir)
    : data_dir_(data_dir),
      blobs_(data_dir / "blobs"),
      tmp_(data_dir / "blobs" / "tmp"),
      db_((fs::create_directories(data_dir / "blobs" / "tmp"), data_dir / "semta.db")) {
  db_.exec(kSchema);
  // Temporary files of a process that was killed while writing a blob.
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(tmp_, ec)) fs::remove(e.path(), ec);
}

std::string RunStore::put_blob(const std::string& content) {
  const std::string sha = sha256_hex(content);
  const fs::path dir = blobs_ / sha.substr(0, 2);
  const fs::path final_path = dir / sha;
  std::error_code ec;
  if (fs::exists(final_path, ec)) return sha;
  fs::create_directories(dir, ec);
  const fs::path tmp = tmp_ / (sha + "." + std::to_string(::getpid()) + "." + std::to_string(g_blob_counter++));
  {
    std::ofstream out(tmp, std::ios::binary);
    out.write(content.data(), static_cast<std::streamsize>(content.size()));
    out.flush();
    if (!out) {
      fs::remove(tmp, ec);
      throw IoError(tmp.string() + ": cannot write (disk full?)");
    }
  }
  fs::rename(tmp, final_path, ec);
  if (ec) {
    fs::remove(tmp, ec);
    throw IoError(final_path.string() + ": cannot store: " + ec.message());
  }
  return sha;
}

std::string RunStore::read_blob(const std::string& sha) const {
  if (!is_sha256_hex(sha)) throw IoError("database names a blob that is not a sha256: " + sha);
  const fs::path p = blobs_ / sha.substr(0, 2) / sha;
  std::ifstream in(p, std::ios::binary);
  if (!in) throw IoError(p.string() + ": blob missing");
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::optional<std::int64_t> RunStore::run_id(const std::string& name) {
  Statement s(db_, "SELECT id FROM runs WHERE name = ?");
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return s.integer(0);
}

bool RunStore::create_run(const std::string& name, int expected_units) {
  std::lock_guard lock(mutex_);
  Transaction tx(db_);
  Statement q(db_, "SELECT expected_units FROM runs WHERE name = ?");
  q.bind(1, name);
  if (q.step()) {
    if (q.integer(0) != expected_units)
      throw Conflict("run " + name + " exists with " + std::to_string(q.integer(0)) + " expected units, not " +
                     std::to_string(expected_units));
    return false;
  }
  const double t = now_s();
  Statement ins(db_, "INSERT INTO runs(name, expected_units, status, created, updated) VALUES(?, ?, 'receiving', ?, ?)");
  ins.bind(1, name).bind(2, std::int64_t{expected_units}).bind(3, t).bind(4, t).run();
  tx.commit();
  return true;
}

PutOutcome RunStore::put_upload(const std::string& run, int unit, int expected_units, const UploadFiles& files) {
  const std::string digest = upload_digest(files);
  std::map<std::string, std::string> shas;
  std::int64_t bytes = 0;
  for (const auto& [name, content] : files) {
    shas[name] = put_blob(content);
    bytes += static_cast<std::int64_t>(content.size());
  }

  std::lock_guard lock(mutex_);
  Transaction tx(db_);
  const double t = now_s();
  auto id = run_id(run);
  if (!id) {
    Statement ins(db_,
                  "INSERT INTO runs(name, expected_units, status, created, updated) VALUES(?, ?, 'receiving', ?, ?)");
    ins.bind(1, run).bind(2, std::int64_t{expected_units}).bind(3, t).bind(4, t).run();
    id = db_.last_insert_id();
  }
  Statement run_row(db_, "SELECT expected_units, status FROM runs WHERE id = ?");
  run_row.bind(1, *id);
  run_row.step();
  const bool failed = run_row.text(1) == "failed";
  if (run_row.integer(0) != expected_units)
    throw Conflict("run " + run + " expects " + std::to_string(run_row.integer(0)) + " units, but unit " +
                   std::to_string(unit) + "'s scenario.toml has " + std::to_string(expected_units) +
                   " ([multi] num_receivers)");
  Statement existing(db_, "SELECT id, digest FROM uploads WHERE run_id = ? AND unit = ?");
  existing.bind(1, *id).bind(2, std::int64_t{unit});
  const bool replaces = existing.step();
  if (replaces) {
    if (existing.text(1) == digest) return {false, false};
    // A failed run takes a corrected upload in place of the one it failed
    // on; a run that is receiving, processing or processed keeps what it has.
    if (!failed)
      throw Conflict("run " + run + ", unit " + std::to_string(unit) +
                     ": this unit already sent different results (digest " + existing.text(1).substr(0, 12) + ")");
  }
  // Every unit of a run comes from the one scene: fusing units of two scenes is meaningless.
  Statement scene(db_,
                  "SELECT u.unit, f.sha256 FROM uploads u JOIN upload_files f ON f.upload_id = u.id "
                  "WHERE u.run_id = ? AND u.unit != ? AND f.name = 'scenario.toml' ORDER BY u.unit LIMIT 1");
  scene.bind(1, *id).bind(2, std::int64_t{unit});
  if (scene.step() && scene.text(1) != shas.at("scenario.toml"))
    throw Conflict("run " + run + ", unit " + std::to_string(unit) + ": scenario.toml differs from unit " +
                   std::to_string(scene.integer(0)) + "'s (every unit of a run sends the same scene)");
  if (replaces) {
    const auto old_id = existing.integer(0);
    Statement drop_files(db_, "DELETE FROM upload_files WHERE upload_id = ?");
    drop_files.bind(1, old_id).run();
    Statement drop(db_, "DELETE FROM uploads WHERE id = ?");
    drop.bind(1, old_id).run();
  }
  Statement ins(db_, "INSERT INTO uploads(run_id, unit, digest, bytes, received) VALUES(?, ?, ?, ?, ?)");
  ins.bind(1, *id).bind(2, std::int64_t{unit}).bind(3, digest).bind(4, bytes).bind(5, t).run();
  const auto upload_id = db_.last_insert_id();
  for (const auto& [name, sha] : shas) {
    Statement f(db_, "INSERT INTO upload_files(upload_id, name, sha256) VALUES(?, ?, ?)");
    f.bind(1, upload_id).bind(2, name).bind(3, sha).run();
  }
  // The last expected unit moves the run to processing, in this same
  // transaction, so exactly one upload hands it to the worker.
  Statement st(db_,
               "SELECT r.expected_units, r.status, (SELECT COUNT(*) FROM uploads u WHERE u.run_id = r.id) "
               "FROM runs r WHERE r.id = ?");
  st.bind(1, *id);
  st.step();
  const bool complete = st.integer(2) >= st.integer(0);
  const std::string status = st.text(1);
  bool start = false;
  if (complete && status != "processing") {
    Statement up(db_, "UPDATE runs SET status = 'processing', updated = ? WHERE id = ?");
    up.bind(1, t).bind(2, *id).run();
    start = true;
  } else {
    // A failed run that took a corrected unit waits for the rest again.
    Statement up(db_, "UPDATE runs SET status = ?, updated = ? WHERE id = ?");
    up.bind(1, std::string_view(failed ? "receiving" : status)).bind(2, t).bind(3, *id).run();
  }
  tx.commit();
  return {true, start};
}

bool RunStore::request_processing(const std::string& run) {
  std::lock_guard lock(mutex_);
  Transaction tx(db_);
  Statement q(db_, "SELECT r.id, r.status, (SELECT COUNT(*) FROM uploads u WHERE u.run_id = r.id) FROM runs r "
                   "WHERE r.name = ?");
  q.bind(1, run);
  if (!q.step()) throw InputError("run " + run + ": no such run");
  if (q.text(1) == "processing") return false;
  if (q.integer(2) == 0) throw InputError("run " + run + ": no unit has sent its results yet");
  Statement up(db_, "UPDATE runs SET status = 'processing', updated = ? WHERE id = ?");
  up.bind(1, now_s()).bind(2, q.integer(0)).run();
  tx.commit();
  return true;
}

std::vector<std::string> RunStore::runs_processing() {
  std::lock_guard lock(mutex_);
  Statement s(db_, "SELECT name FROM runs WHERE status = 'processing' ORDER BY id");
  std::vector<std::string> out;
  while (s.step()) out.push_back(s.text(0));
  return out;
}

std::map<int, UploadFiles> RunStore::uploads(const std::string& run) {
  std::vector<std::tuple<int, std::string, std::string>> rows;
  {
    std::lock_guard lock(mutex_);
    Statement s(db_,
                "SELECT u.unit, f.name, f.sha256 FROM uploads u JOIN runs r ON r.id = u.run_id "
                "JOIN upload_files f ON f.upload_id = u.id WHERE r.name = ? ORDER BY u.unit");
    s.bind(1, run);
    while (s.step()) rows.emplace_back(static_cast<int>(s.integer(0)), s.text(1), s.text(2));
  }
  std::map<int, UploadFiles> out;
  for (const auto& [unit, name, sha] : rows) out[unit][name] = read_blob(sha);
  return out;
}

bool RunStore::finish_processing(const std::string& run, int units, const std::map<std::string, std::string>& files,
                                 bool ok, const std::string& message) {
  std::map<std::string, std::string> shas;
  for (const auto& [name, content] : files) shas[name] = put_blob(content);
  std::lock_guard lock(mutex_);
  Transaction tx(db_);
  Statement q(db_, "SELECT r.id, r.expected_units, (SELECT COUNT(*) FROM uploads u WHERE u.run_id = r.id) "
                   "FROM runs r WHERE r.name = ?");
  q.bind(1, run);
  if (!q.step()) throw IoError("run " + run + " vanished from the database");
  const auto id = q.integer(0);
  const bool again = q.integer(2) > units && q.integer(2) >= q.integer(1);
  Statement del(db_, "DELETE FROM results WHERE run_id = ?");
  del.bind(1, id).run();
  for (const auto& [name, sha] : shas) {
    Statement ins(db_, "INSERT INTO results(run_id, name, sha256) VALUES(?, ?, ?)");
    ins.bind(1, id).bind(2, name).bind(3, sha).run();
  }
  Statement up(db_,
               "UPDATE runs SET status = ?, message = ?, times_processed = times_processed + 1, "
               "units_processed = ?, updated = ? WHERE id = ?");
  up.bind(1, std::string_view(again ? "processing" : ok ? "processed" : "failed"))
      .bind(2, message)
      .bind(3, std::int64_t{units})
      .bind(4, now_s())
      .bind(5, id)
      .run();
  tx.commit();
  return again;
}

RunInfo RunStore::read_run(Statement& s) {
  RunInfo r;
  const auto id = s.integer(0);
  r.name = s.text(1);
  r.expected_units = static_cast<int>(s.integer(2));
  r.status = s.text(3);
  r.message = s.text(4);
  r.times_processed = static_cast<int>(s.integer(5));
  r.units_processed = static_cast<int>(s.integer(6));
  r.created_s = s.real(7);
  r.updated_s = s.real(8);
  Statement u(db_, "SELECT unit, digest, bytes, received FROM uploads WHERE run_id = ? ORDER BY unit");
  u.bind(1, id);
  while (u.step()) r.uploads.push_back({static_cast<int>(u.integer(0)), u.text(1), u.integer(2), u.real(3)});
  Statement f(db_, "SELECT name FROM results WHERE run_id = ? ORDER BY name");
  f.bind(1, id);
  while (f.step()) r.results.push_back(f.text(0));
  return r;
}

constexpr const char* kRunColumns =
    "SELECT id, name, expected_units, status, message, times_processed, units_processed, created, updated FROM runs ";

std::vector<RunInfo> RunStore::list_runs() {
  std::lock_guard lock(mutex_);
  Statement s(db_, (std::string(kRunColumns) + "ORDER BY id").c_str());
  std::vector<RunInfo> out;
  while (s.step()) out.push_back(read_run(s));
  return out;
}

std::optional<RunInfo> RunStore::run(const std::string& name) {
  std::lock_guard lock(mutex_);
  Statement s(db_, (std::string(kRunColumns) + "WHERE name = ?").c_str());
  s.bind(1, name);
  if (!s.step()) return std::nullopt;
  return read_run(s);
}

std::optional<std::string> RunStore::result(const std::string& run, const std::string& file) {
  std::string sha;
  {
    std::lock_guard lock(mutex_);
    Statement s(db_, "SELECT f.sha256 FROM results f JOIN runs r ON r.id = f.run_id WHERE r.name = ? AND f.name = ?");
    s.bind(1, run).bind(2, file);
    if (!s.step()) return std::nullopt;
    sha = s.text(0);
  }
  return read_blob(sha);
}

std::size_t RunStore::blob_count() const {
  std::size_t n = 0;
  std::error_code ec;
  for (const auto& d : fs::directory_iterator(blobs_, ec)) {
    if (!d.is_directory() || d.path() == tmp_) continue;
    for (const auto& f : fs::directory_iterator(d.path(), ec)) n += f.is_regular_file() ? 1 : 0;
  }
  return n;
}

}  // namespace semta::server
