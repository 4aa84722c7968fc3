#pragma once
// `semta serve`: the post-processing HTTP server (the seed's tracking
// server). The JSON API is in docs/server.md; the
// dashboard is GET /. Uploads are stored and answered at once; the
// post-processing runs on one worker thread, never on a request thread.
//
// Security: bound to 127.0.0.1 unless told otherwise; with a token file,
// every POST needs "Authorization: Bearer <token>" (401 otherwise; the
// scheme in any case, RFC 7235); request bodies over max_body_bytes get 413;
// no part of a request names a file (runs and result files are database
// keys, files are named by hash); what a client sends is parsed as numbers,
// TOML and JSON, never executed; slow and greedy clients are held off by the
// connection handling of server/http_listener.hpp; one server per port (no
// SO_REUSEPORT) and per --data directory (server/data_dir_lock.hpp).
//
// Processing always ends: a failure anywhere (a unit's data, the store, a
// full disk) leaves the run `failed` with its reason, and POST .../process
// starts it again, also for a run whose failure could not be recorded.
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <set>
#include <string>
#include <thread>

#include "server/data_dir_lock.hpp"
#include "server/http_listener.hpp"
#include "server/run_store.hpp"

namespace semta::server {

class HttpRouter;

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8470;  // 0: any free port (see PostServer::port)
  std::filesystem::path data_dir = "semta-data";
  std::optional<std::string> token;  // bearer token for POSTs
  std::size_t max_body_bytes = 64u << 20;
  ListenerLimits limits;  // request threads, timeouts, connections per client
};

// The bearer token in a token file: its first line, trimmed. Throws
// InputError when the file cannot be read or the token is empty.
// A token is a line; 64 KiB holds any and keeps /dev/zero out. A file that
// others can read earns a warning on stderr.
inline constexpr std::size_t kMaxTokenFileBytes = 64 * 1024;
std::string read_token_file(const std::filesystem::path& file);

class PostServer {
 public:
  // Locks the data directory, opens the store and binds the port (InputError
  // when it cannot: the flag, the path or address, and why), queues the runs
  // a previous process left in processing.
  explicit PostServer(const ServerOptions& options);
  ~PostServer();

  int port() const { return port_; }
  // Serves until stop() (from another thread or a signal watcher).
  void serve();
  void stop();

  RunStore& store() { return store_; }

 private:
  void routes();
  bool serve_request(httplib::Stream& connection, bool last);
  void enqueue(const std::string& run);
  // Queues the run unless the worker has it queued or in hand.
  void ensure_scheduled(const std::string& run);
  void worker_loop();
  void process(const std::string& run);

  ServerOptions options_;
  DataDirLock data_lock_;  // before the store: a second server never opens the database
  RunStore store_;
  std::unique_ptr<HttpRouter> router_;
  std::unique_ptr<HttpListener> listener_;
  int port_ = 0;
  std::string chart_js_;

  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<std::string> queue_;
  std::set<std::string> queued_;  // the runs in queue_
  std::string in_hand_;           // the run the worker processes now ("" when none)
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace semta::server
