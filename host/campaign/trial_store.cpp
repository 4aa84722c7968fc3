#include "campaign/trial_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"
#include "core/hash.hpp"
#include "core/small_file.hpp"

namespace semta::campaign {
namespace {

constexpr const char* kSuffix = ".csv";
constexpr const char* kProof = "# semta trial record: campaign ";
constexpr std::size_t kTaskDigits = 9;  // records/000000042.csv; kMaxCampaignTasks < 10^9

std::string proof_line(const std::string& campaign_id, long long task) {
  return kProof + campaign_id + " task " + std::to_string(task);
}

// The lines of a record, a newline inside a quoted field kept in its field.
std::vector<std::string> csv_records(const std::string& text) {
  std::vector<std::string> lines(1);
  bool quoted = false;
  for (const char c : text) {
    if (c == '"') quoted = !quoted;  // "" inside a quoted field toggles twice
    if (c == '\n' && !quoted) {
      lines.emplace_back();
      continue;
    }
    lines.back() += c;
  }
  if (lines.back().empty()) lines.pop_back();
  return lines;
}

bool is_number(const std::string& v) {
  if (v.empty() || v.size() > 64) return false;
  char* end = nullptr;
  errno = 0;
  const double x = std::strtod(v.c_str(), &end);
  return end == v.c_str() + v.size() && std::isfinite(x);
}

std::string shown(const std::string& s) {
  std::string out;
  for (char c : s.substr(0, 40)) out += static_cast<unsigned char>(c) < 0x20 || c == 0x7f ? '?' : c;
  return "\"" + out + (s.size() > 40 ? "...\"" : "\"");
}

void write_all(int fd, const std::string& content, const std::filesystem::path& path) {
  std::size_t off = 0;
  while (off < content.size()) {
    const auto n = ::write(fd, content.data() + off, content.size() - off);
    if (n < 0 && errno == EINTR) continue;
    if (n < 0) throw IoError(path.string() + ": write failed: " + std::strerror(errno));
    off += static_cast<std::size_t>(n);
  }
}

void fsync_dir(const std::filesystem::path& dir) {
  const int fd = ::open(dir.c_str(), O_RDONLY | O_DIRECTORY);
  if (fd < 0) throw IoError(dir.string() + ": cannot open the folder to sync it: " + std::strerror(errno));
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw IoError(dir.string() + ": fsync failed: " + std::strerror(errno));
}

}  // namespace

void write_file_durable(const std::filesystem::path& path, const std::string& content) {
  auto tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  const int fd = ::open(tmp.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw IoError(path.string() + ": cannot create the file: " + std::strerror(errno));
  try {
    write_all(fd, content, path);
    if (::fsync(fd) != 0) throw IoError(path.string() + ": fsync failed: " + std::strerror(errno));
  } catch (...) {
    ::close(fd);
    ::unlink(tmp.c_str());
    throw;
  }
  ::close(fd);
  if (::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    ::unlink(tmp.c_str());
    throw IoError(path.string() + ": cannot move the finished file into place: " + why);
  }
  fsync_dir(path.parent_path().empty() ? std::filesystem::path(".") : path.parent_path());
}

std::string csv_line(const std::vector<std::string>& fields) {
  std::string out;
  for (std::size_t i = 0; i < fields.size(); ++i) {
    if (i) out += ',';
    const auto& f = fields[i];
    if (f.find_first_of(",\"\n") == std::string::npos) {
      out += f;
      continue;
    }
    out += '"';
    for (char c : f) out += c == '"' ? std::string("\"\"") : std::string(1, c);
    out += '"';
  }
  return out;
}

std::vector<std::string> parse_csv_line(const std::string& line) {
  std::vector<std::string> out(1);
  bool quoted = false;
  for (std::size_t i = 0; i < line.size(); ++i) {
    const char c = line[i];
    if (quoted) {
      if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') out.back() += '"', ++i;
      else if (c == '"') quoted = false;
      else out.back() += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      out.emplace_back();
    } else {
      out.back() += c;
    }
  }
  return out;
}

std::string campaign_identity(const Campaign& c) { return hex64(fnv1a64(write_campaign_toml(c))); }

long long record_task(const std::string& name) {
  if (name.size() != kTaskDigits + 4 || !name.ends_with(kSuffix)) return -1;
  const auto stem = name.substr(0, kTaskDigits);
  if (stem.find_first_not_of("0123456789") != std::string::npos) return -1;
  return std::stoll(stem);
}

TrialStore::TrialStore(std::filesystem::path campaign_dir, std::string campaign_id)
    : records_(std::move(campaign_dir) / "records"), campaign_id_(std::move(campaign_id)) {}

void TrialStore::create() const {
  std::error_code ec;
  std::filesystem::create_directories(records_, ec);
  if (ec) throw IoError(records_.string() + ": cannot create the folder: " + ec.message());
}

std::filesystem::path TrialStore::path(long long task) const {
  char name[32];
  std::snprintf(name, sizeof name, "%09lld%s", task, kSuffix);
  return records_ / name;
}

void TrialStore::remove_temporaries() const {
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(records_, ec))
    if (e.path().filename().string().find(".tmp-") != std::string::npos) std::filesystem::remove(e.path(), ec);
}

void TrialStore::write(long long task, const Fields& fields) const {
  std::vector<std::string> names, values;
  for (const auto& f : fields) {
    names.push_back(f.name);
    values.push_back(f.value);
  }
  write_file_durable(path(task), proof_line(campaign_id_, task) + "\n" + csv_line(names) + "\n" + csv_line(values) + "\n");
}

std::vector<std::filesystem::path> TrialStore::record_files() const {
  std::vector<std::filesystem::path> files;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(records_, ec)) {
    const auto name = e.path().filename().string();
    if (!name.ends_with(kSuffix) || name.find(".tmp-") != std::string::npos) continue;
    std::error_code type_ec;
    if (e.is_directory(type_ec)) continue;
    files.push_back(e.path());
  }
  std::sort(files.begin(), files.end());
  return files;
}

std::set<long long> TrialStore::done() const {
  std::set<long long> tasks;
  for (const auto& f : record_files())
    if (const long long t = record_task(f.filename().string()); t >= 0) tasks.insert(t);
  return tasks;
}

Fields TrialStore::read(long long task) const {
  const auto p = path(task);
  const auto lines = csv_records(read_small_file(p, {"trial record", kMaxTrialRecordBytes, false}));
  const std::size_t first = !lines.empty() && lines[0].rfind(kProof, 0) == 0 ? 1 : 0;
  if (lines.size() != first + 2) throw IoError(p.string() + ": cannot read the trial record (expected a header and one row)");
  const auto names = parse_csv_line(lines[first]);
  const auto vals = parse_csv_line(lines[first + 1]);
  if (names.size() != vals.size())
    throw IoError(p.string() + ": the trial record has " + std::to_string(names.size()) + " names and " +
                  std::to_string(vals.size()) + " values");
  Fields f;
  for (std::size_t i = 0; i < names.size(); ++i) f.push_back({names[i], vals[i]});
  return f;
}

std::string TrialStore::check(long long task, const Campaign& c, const std::vector<Point>& points) const {
  const long long total = task_count(c, points.size());
  if (task < 0 || task >= total)
    return "task " + std::to_string(task) + " is not in the campaign (" + std::to_string(points.size()) +
           " point(s) x " + std::to_string(c.trials) + " trials)";
  std::string text;
  try {
    text = read_small_file(path(task), {"trial record", kMaxTrialRecordBytes, false});
  } catch (const Error& e) {
    return std::string("cannot be read: ") + e.what();
  }
  for (const char ch : text)
    if ((static_cast<unsigned char>(ch) < 0x20 && ch != '\n' && ch != '\r') || ch == 0x7f)
      return "holds control characters (not a trial record)";
  const auto lines = csv_records(text);
  if (lines.empty() || lines[0].rfind(kProof, 0) != 0)
    return "no \"" + std::string(kProof) + "...\" line (not a trial record of this semta)";
  if (lines[0] != proof_line(campaign_id_, task)) {
    const auto task_at = lines[0].rfind(" task ");
    if (lines[0].substr(0, std::string(kProof).size() + campaign_id_.size()) != kProof + campaign_id_)
      return "the record of another campaign (" + shown(lines[0]) + ")";
    return "the record of another task (" + shown(task_at == std::string::npos ? lines[0] : lines[0].substr(task_at + 1)) +
           ", expected task " + std::to_string(task) + ")";
  }
  if (lines.size() != 3) return "expected a header and one row after the first line, found " + std::to_string(lines.size() - 1) + " line(s)";
  const auto names = parse_csv_line(lines[1]);
  const auto vals = parse_csv_line(lines[2]);
  if (names.size() != vals.size())
    return std::to_string(names.size()) + " names and " + std::to_string(vals.size()) + " values";
  const auto& point = points[static_cast<std::size_t>(task / c.trials)];
  const auto ids = id_fields(c, point, static_cast<int>(task % c.trials));
  if (names.size() < ids.size()) return "fewer columns than the identifying ones";
  for (std::size_t i = 0; i < ids.size(); ++i) {
    if (names[i] != ids[i].name) return "column " + std::to_string(i + 1) + " is " + shown(names[i]) + ", expected " + ids[i].name;
    if (vals[i] != ids[i].value)
      return ids[i].name + " = " + shown(vals[i]) + ", expected " + shown(ids[i].value) + " for task " +
             std::to_string(task);
  }
  std::set<std::string> seen(names.begin(), names.begin() + static_cast<std::ptrdiff_t>(ids.size()));
  for (std::size_t i = ids.size(); i < names.size(); ++i) {
    if (!is_trial_column(names[i])) return "column " + shown(names[i]) + " is not one semta writes";
    if (!seen.insert(names[i]).second) return "column " + names[i] + " twice";
    if (!vals[i].empty() && !is_number(vals[i])) return names[i] + " = " + shown(vals[i]) + ", expected a number or nothing";
  }
  return "";
}

std::vector<TrialStore::Rejected> TrialStore::audit(const Campaign& c, const std::vector<Point>& points) const {
  std::vector<Rejected> out;
  const long long total = task_count(c, points.size());
  for (const auto& f : record_files()) {
    const long long t = record_task(f.filename().string());
    if (t < 0) {
      out.push_back({f, "not a record name (expected " + std::to_string(kTaskDigits) + " digits, e.g. 000000042.csv)"});
      continue;
    }
    if (t >= total) {
      out.push_back({f, "task " + std::to_string(t) + " is not in the campaign (" + std::to_string(total) + " trials)"});
      continue;
    }
    if (auto why = check(t, c, points); !why.empty()) out.push_back({f, std::move(why)});
  }
  return out;
}

std::filesystem::path TrialStore::set_aside(const std::filesystem::path& file) const {
  const auto dir = records_ / "rejected";
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw IoError(dir.string() + ": cannot create the folder: " + ec.message());
  auto dest = dir / file.filename();
  for (int n = 2; std::filesystem::exists(dest); ++n) dest = dir / (file.filename().string() + "." + std::to_string(n));
  std::filesystem::rename(file, dest, ec);
  if (ec) throw IoError(file.string() + ": cannot move it to " + dest.string() + ": " + ec.message());
  return dest;
}

}  // namespace semta::campaign
