#pragma once
// The unit side of the post server (the seed's SendToTrackingServer):
// every finished unit's upload is first written to the run directory's
// spool, then sent; a 2xx moves it to spool/sent/. What the server did not
// take (down, refused, 5xx after the retries) stays in spool/ for
// `semta post RUN_DIR URL` or the next `semta run --post`. The server
// stores an upload by content, so a resend after a lost answer is stored
// once: nothing is lost and nothing is stored twice.
//
//   <run_dir>/spool/unit_<k>.json        {"run": "<name>", "unit": k, "files": {"<part>": "<text>", ...}}
//   <run_dir>/spool/sent/unit_<k>.json   the same, once the server answered 2xx
#include <chrono>
#include <filesystem>
#include <functional>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "server/unit_upload.hpp"

namespace semta::server {

struct RetryPolicy {
  int attempts = 4;  // tries of one upload before it is left in the spool
  std::chrono::milliseconds first_delay{250};
  double factor = 2.0;  // each wait is factor times the one before ...
  std::chrono::milliseconds max_delay{4000};  // ... up to this
};

struct SendResult {
  bool delivered = false;  // a 2xx: stored now or already stored
  bool permanent = false;  // a 4xx that a retry would not change (bad upload, wrong token)
  int status = 0;          // last HTTP status, 0 for no answer
  std::string message;     // the server's error or the connection failure
};

class PostClient {
 public:
  // url: http://host:port (a trailing slash or path is refused: InputError).
  // token: sent as "Authorization: Bearer <token>" when set.
  PostClient(const std::string& url, std::optional<std::string> token, RetryPolicy retry = {});

  const std::string& url() const { return url_; }
  // One unit's upload, with retries for no answer, 408, 429 and 5xx.
  SendResult send(const std::string& run, int unit, const UploadFiles& files) const;

 private:
  std::string url_;
  std::optional<std::string> token_;
  RetryPolicy retry_;
};

// "host:port" ([simulation] server_IP) or a URL -> a URL for PostClient.
std::string post_url(const std::string& url_or_host_port);

// The token from SEMTA_POST_TOKEN, or from token_file when given (InputError
// when it cannot be read), or none.
std::optional<std::string> post_token(const std::string& token_file);

// The server's name for a run: the run directory's name and the first 12
// hex of scenario.toml's SHA-256 (two runs of one scene and seed give the
// same results, so they may share a name).
std::string run_name_for(const std::filesystem::path& run_dir, const std::string& scenario_toml);

class Spool {
 public:
  explicit Spool(const std::filesystem::path& run_dir);

  // Writes spool/unit_<k>.json atomically; returns its path.
  std::filesystem::path add(const std::string& run, int unit, const UploadFiles& files) const;
  // The uploads not yet delivered, by name.
  std::vector<std::filesystem::path> pending() const;
  void mark_sent(const std::filesystem::path& entry) const;

 private:
  std::filesystem::path dir_;
};

struct FlushReport {
  int delivered = 0, kept = 0;
  int rejected = 0;  // not spool entries: set aside in spool/rejected/, never sent
};
enum class SpoolOutcome { delivered, kept, rejected };

// A spool entry as read back: checked to be what Spool::add writes.
struct SpoolEntry {
  std::string run;
  int unit = 0;
  UploadFiles files;
};
// Spool entries hold one unit's files; the server takes at most 4096 MiB.
inline constexpr std::size_t kMaxSpoolEntryBytes = std::size_t{4096} << 20;
// Throws InputError naming the file and what is wrong with it (not JSON,
// not an object of run, unit and files, a unit that is not its name's).
SpoolEntry read_spool_entry(const std::filesystem::path& entry);

// Sends one spooled upload; on 2xx moves it to sent/. An entry that is not
// one (read_spool_entry) is moved to spool/rejected/ with a warning and
// never sent. Log lines go to `log`.
SpoolOutcome send_spooled(const std::filesystem::path& entry, const PostClient& client, std::ostream& log);
void count(FlushReport& report, SpoolOutcome outcome);

// Everything pending in a run directory's spool.
FlushReport flush_spool(const std::filesystem::path& run_dir, const PostClient& client, std::ostream& log);

}  // namespace semta::server
