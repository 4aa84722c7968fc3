#include "server/post_client.hpp"

#include <httplib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
#include "core/small_file.hpp"
#include "io/atomic_file.hpp"
#include "server/content_hash.hpp"
#include "server/post_server.hpp"

namespace semta::server {
namespace fs = std::filesystem;

PostClient::PostClient(const std::string& url, std::optional<std::string> token, RetryPolicy retry)
    : url_(url), token_(std::move(token)), retry_(retry) {
  const auto scheme = url.find("://");
  if (url.rfind("http://", 0) != 0 && url.rfind("https://", 0) != 0)
    throw InputError("post URL " + url + ": expected http://host:port");
  if (url.find('/', scheme + 3) != std::string::npos)
    throw InputError("post URL " + url + ": expected http://host:port without a path");
  // host[:port] or [v6]:port, checked here: httplib would take a bad one and
  // each upload would fail its retries as if the server were down.
  const std::string authority = url.substr(scheme + 3);
  for (const char c : authority)
    if (static_cast<unsigned char>(c) <= 0x20 || c == 0x7f || c == '@' || c == '?' || c == '#')
      throw InputError("post URL " + url + ": expected http://host:port (no spaces, user or query)");
  std::string host = authority, port;
  if (!authority.empty() && authority.front() == '[') {
    const auto close = authority.find(']');
    if (close == std::string::npos) throw InputError("post URL " + url + ": expected [IPv6]:port");
    host = authority.substr(1, close - 1);
    if (close + 1 < authority.size()) {
      if (authority[close + 1] != ':') throw InputError("post URL " + url + ": expected [IPv6]:port");
      port = authority.substr(close + 2);
      if (port.empty()) throw InputError("post URL " + url + ": expected a port after ':'");
    }
  } else if (const auto colon = authority.rfind(':'); colon != std::string::npos) {
    host = authority.substr(0, colon);
    port = authority.substr(colon + 1);
    if (port.empty()) throw InputError("post URL " + url + ": expected a port after ':'");
    if (host.find(':') != std::string::npos) throw InputError("post URL " + url + ": expected [IPv6]:port for an IPv6 address");
  }
  if (host.empty()) throw InputError("post URL " + url + ": expected a host, e.g. http://127.0.0.1:8470");
  if (!port.empty() && (port.size() > 5 || port.find_first_not_of("0123456789") != std::string::npos ||
                        std::stoi(port) < 1 || std::stoi(port) > 65535))
    throw InputError("post URL " + url + ": port " + port.substr(0, 20) + ": expected 1 to 65535");
}

SendResult PostClient::send(const std::string& run, int unit, const UploadFiles& files) const {
  httplib::MultipartFormDataItems items;
  for (const auto& [name, content] : files) items.push_back({name, content, name, "text/plain"});
  httplib::Headers headers;
  if (token_) headers.emplace("Authorization", "Bearer " + *token_);
  const std::string path = "/api/runs/" + run + "/units/" + std::to_string(unit);

  SendResult r;
  auto delay = retry_.first_delay;
  for (int attempt = 1; attempt <= retry_.attempts; ++attempt) {
    httplib::Client cli(url_);
    cli.set_connection_timeout(5);
    cli.set_read_timeout(60);
    cli.set_write_timeout(60);
    const auto res = cli.Post(path, headers, items);
    if (!res) {
      r = {false, false, 0, "no answer from " + url_ + " (" + httplib::to_string(res.error()) + ")"};
    } else {
      r.status = res->status;
      r.delivered = res->status >= 200 && res->status < 300;
      r.permanent = res->status >= 400 && res->status < 500 && res->status != 408 && res->status != 429;
      r.message = res->body.substr(0, 400);
      while (!r.message.empty() && (r.message.back() == '\n' || r.message.back() == '\r')) r.message.pop_back();
      if (r.delivered || r.permanent) return r;
    }
    if (attempt == retry_.attempts) break;
    std::this_thread::sleep_for(delay);
    delay = std::min(retry_.max_delay,
                     std::chrono::milliseconds(static_cast<long long>(static_cast<double>(delay.count()) * retry_.factor)));
  }
  return r;
}

std::string post_url(const std::string& s) {
  if (s.find("://") != std::string::npos) return s;
  return "http://" + s;
}

std::optional<std::string> post_token(const std::string& token_file) {
  if (!token_file.empty()) return read_token_file(token_file);
  if (const char* t = std::getenv("SEMTA_POST_TOKEN"); t && *t) return std::string(t);
  return std::nullopt;
}

std::string run_name_for(const fs::path& run_dir, const std::string& scenario_toml) {
  std::string base = run_dir.filename().string();
  for (auto& c : base)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-') c = '_';
  if (base.empty() || base.front() == '.') base = "run" + base;
  return base.substr(0, 80) + "-" + sha256_hex(scenario_toml).substr(0, 12);
}

Spool::Spool(const fs::path& run_dir) : dir_(run_dir / "spool") {}

fs::path Spool::add(const std::string& run, int unit, const UploadFiles& files) const {
  fs::create_directories(dir_);
  const fs::path p = dir_ / ("unit_" + std::to_string(unit) + ".json");
  nlohmann::json j{{"run", run}, {"unit", unit}, {"files", files}};
  io::write_file_atomic(p, j.dump() + "\n");
  return p;
}

std::vector<fs::path> Spool::pending() const {
  std::vector<fs::path> out;
  std::error_code ec;
  for (const auto& e : fs::directory_iterator(dir_, ec)) {
    const auto name = e.path().filename().string();
    if (e.is_regular_file() && name.rfind("unit_", 0) == 0 && name.ends_with(".json")) out.push_back(e.path());
  }
  std::sort(out.begin(), out.end());
  return out;
}

void Spool::mark_sent(const fs::path& entry) const {
  fs::create_directories(dir_ / "sent");
  fs::rename(entry, dir_ / "sent" / entry.filename());
}

SpoolEntry read_spool_entry(const fs::path& entry) {
  const auto text = read_small_file(entry, {"spool entry", kMaxSpoolEntryBytes});
  const std::string where = entry.string() + ": ";
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(text);
  } catch (const nlohmann::json::exception& e) {
    throw InputError(where + "not JSON (" + std::string(e.what()).substr(0, 120) + ")");
  }
  if (!j.is_object() || j.size() != 3 || !j.contains("run") || !j.contains("unit") || !j.contains("files"))
    throw InputError(where + "expected an object of \"run\", \"unit\" and \"files\" (a spool entry semta wrote)");
  SpoolEntry e;
  const auto& run = j["run"];
  if (!run.is_string() || run.get<std::string>().empty() || run.get<std::string>().size() > 200)
    throw InputError(where + "run: expected the run's name (a string)");
  e.run = run.get<std::string>();
  for (const char c : e.run)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '.' && c != '_' && c != '-')
      throw InputError(where + "run: expected letters, digits, '.', '_' and '-' (the name run_name_for makes)");
  const auto& unit = j["unit"];
  if (!unit.is_number_integer() || unit.get<long long>() < 0 || unit.get<long long>() > 1'000'000)
    throw InputError(where + "unit: expected a unit index (an integer 0 or more)");
  e.unit = unit.get<int>();
  if (entry.filename().string() != "unit_" + std::to_string(e.unit) + ".json")
    throw InputError(where + "unit: " + std::to_string(e.unit) + " is not the unit of its file name");
  const auto& files = j["files"];
  if (!files.is_object() || files.empty()) throw InputError(where + "files: expected an object of file texts");
  for (const auto& [name, content] : files.items()) {
    if (!content.is_string()) throw InputError(where + "files." + name.substr(0, 40) + ": expected the file's text");
    e.files.emplace(name, content.get<std::string>());
  }
  return e;
}

void count(FlushReport& report, SpoolOutcome outcome) {
  (outcome == SpoolOutcome::delivered ? report.delivered : outcome == SpoolOutcome::kept ? report.kept : report.rejected)++;
}

SpoolOutcome send_spooled(const fs::path& entry, const PostClient& client, std::ostream& log) {
  SpoolEntry e;
  try {
    e = read_spool_entry(entry);
  } catch (const InputError& bad) {
    // Set aside, so that it never blocks this run or a later one.
    const auto rejected = entry.parent_path() / "rejected";
    std::error_code ec;
    fs::create_directories(rejected, ec);
    if (!ec) fs::rename(entry, rejected / entry.filename(), ec);
    log << "semta post: warning: " << bad.what() << "; "
        << (ec ? "left in place (cannot move it: " + ec.message() + ")" : "set aside in " + rejected.string())
        << ", not sent\n";
    return SpoolOutcome::rejected;
  }
  const std::string& run = e.run;
  const int unit = e.unit;
  const UploadFiles& files = e.files;
  const auto r = client.send(run, unit, files);
  if (r.delivered) {
    Spool(entry.parent_path().parent_path()).mark_sent(entry);
    log << "semta post: run " << run << ", unit " << unit << " -> " << client.url() << " (" << r.status << ")\n";
    return SpoolOutcome::delivered;
  }
  log << "semta post: run " << run << ", unit " << unit << " kept in " << entry.string() << ": "
      << (r.status ? "server answered " + std::to_string(r.status) + " " : std::string()) << r.message
      << (r.permanent ? "" : "; send it later with `semta post RUN_DIR URL`") << "\n";
  return SpoolOutcome::kept;
}

FlushReport flush_spool(const fs::path& run_dir, const PostClient& client, std::ostream& log) {
  FlushReport rep;
  for (const auto& e : Spool(run_dir).pending()) count(rep, send_spooled(e, client, log));
  return rep;
}

}  // namespace semta::server
