#pragma once
// `semta serve`: the post-processing HTTP server (the seed's tracking
// server). The JSON API is in docs/server.md; the
// dashboard is GET /. Uploads are stored and answered at once; the
// post-processing runs on one worker thread, never on a request thread.
//
// Security: bound to 127.0.0.1 unless told otherwise; with a token file,
// every POST needs "Authorization: Bearer <token>" (401 otherwise); request
// bodies over max_body_bytes get 413; no part of a request names a file
// (runs and result files are database keys, files are named by hash); what
// a client sends is parsed as numbers, TOML and JSON, never executed.
#include <condition_variable>
#include <deque>
#include <filesystem>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>

#include "server/run_store.hpp"

namespace httplib {
class Server;
}

namespace semta::server {

struct ServerOptions {
  std::string host = "127.0.0.1";
  int port = 8470;  // 0: any free port (see PostServer::port)
  std::filesystem::path data_dir = "semta-data";
  std::optional<std::string> token;  // bearer token for POSTs
  std::size_t max_body_bytes = 64u << 20;
  int threads = 16;  // request threads
};

// The bearer token in a token file: its first line, trimmed. Throws
// InputError when the file cannot be read or the token is empty.
// A token is a line; 64 KiB holds any and keeps /dev/zero out. A file that
// others can read earns a warning on stderr.
inline constexpr std::size_t kMaxTokenFileBytes = 64 * 1024;
std::string read_token_file(const std::filesystem::path& file);

class PostServer {
 public:
  // Opens the store and binds the port (InputError when it cannot), queues
  // the runs a previous process left in processing.
  explicit PostServer(const ServerOptions& options);
  ~PostServer();

  int port() const { return port_; }
  // Serves until stop() (from another thread or a signal watcher).
  void serve();
  void stop();

  RunStore& store() { return store_; }

 private:
  void routes();
  void enqueue(const std::string& run);
  void worker_loop();
  void process(const std::string& run);

  ServerOptions options_;
  RunStore store_;
  std::unique_ptr<httplib::Server> http_;
  int port_ = 0;
  std::string chart_js_;

  std::mutex queue_mutex_;
  std::condition_variable queue_cv_;
  std::deque<std::string> queue_;
  bool stopping_ = false;
  std::thread worker_;
};

}  // namespace semta::server
