#include "campaign/trial_store.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <fstream>
#include <sstream>

#include "core/errors.hpp"

namespace semta::campaign {
namespace {

constexpr const char* kSuffix = ".csv";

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

TrialStore::TrialStore(std::filesystem::path campaign_dir) : records_(std::move(campaign_dir) / "records") {}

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
  write_file_durable(path(task), csv_line(names) + "\n" + csv_line(values) + "\n");
}

std::set<long long> TrialStore::done() const {
  std::set<long long> tasks;
  std::error_code ec;
  for (const auto& e : std::filesystem::directory_iterator(records_, ec)) {
    const auto name = e.path().filename().string();
    if (name.size() <= 4 || name.substr(name.size() - 4) != kSuffix) continue;
    const auto stem = name.substr(0, name.size() - 4);
    if (stem.find_first_not_of("0123456789") != std::string::npos) continue;
    tasks.insert(std::stoll(stem));
  }
  return tasks;
}

Fields TrialStore::read(long long task) const {
  const auto p = path(task);
  std::ifstream in(p, std::ios::binary);
  std::string header, values;
  if (!in || !std::getline(in, header) || !std::getline(in, values))
    throw IoError(p.string() + ": cannot read the trial record");
  const auto names = parse_csv_line(header);
  const auto vals = parse_csv_line(values);
  if (names.size() != vals.size())
    throw IoError(p.string() + ": the trial record has " + std::to_string(names.size()) + " names and " +
                  std::to_string(vals.size()) + " values");
  Fields f;
  for (std::size_t i = 0; i < names.size(); ++i) f.push_back({names[i], vals[i]});
  return f;
}

}  // namespace semta::campaign
