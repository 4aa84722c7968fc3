#include "server/post_client.hpp"

#include <httplib.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <thread>

#include "core/errors.hpp"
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

bool send_spooled(const fs::path& entry, const PostClient& client, std::ostream& log) {
  std::ifstream in(entry);
  nlohmann::json j;
  try {
    j = nlohmann::json::parse(in);
  } catch (const nlohmann::json::exception& e) {
    log << "semta post: " << entry.string() << ": unreadable spool entry (" << e.what() << "); left in place\n";
    return false;
  }
  const std::string run = j.at("run");
  const int unit = j.at("unit");
  const UploadFiles files = j.at("files").get<UploadFiles>();
  const auto r = client.send(run, unit, files);
  if (r.delivered) {
    Spool(entry.parent_path().parent_path()).mark_sent(entry);
    log << "semta post: run " << run << ", unit " << unit << " -> " << client.url() << " (" << r.status << ")\n";
    return true;
  }
  log << "semta post: run " << run << ", unit " << unit << " kept in " << entry.string() << ": "
      << (r.status ? "server answered " + std::to_string(r.status) + " " : std::string()) << r.message
      << (r.permanent ? "" : "; send it later with `semta post RUN_DIR URL`") << "\n";
  return false;
}

FlushReport flush_spool(const fs::path& run_dir, const PostClient& client, std::ostream& log) {
  FlushReport rep;
  for (const auto& e : Spool(run_dir).pending()) (send_spooled(e, client, log) ? rep.delivered : rep.kept)++;
  return rep;
}

}  // namespace semta::server
