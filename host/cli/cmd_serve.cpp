// semta serve [--listen ADDR:PORT] [--data DIR] [--token-file F]: the
// post-processing server and its dashboard (server/post_server.hpp).
#include <atomic>
#include <chrono>
#include <csignal>
#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "server/post_server.hpp"

namespace semta::cli {
namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM, polled by a watcher thread
extern "C" void on_stop_signal(int) { g_stop.store(true); }

}  // namespace

int run_serve(const std::string& listen, const std::string& data_dir, const std::string& token_file,
              double max_body_mb) {
  server::ServerOptions o;
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == listen.size() ||
      listen.find_first_not_of("0123456789", colon + 1) != std::string::npos || listen.size() - colon > 6)
    throw InputError("--listen " + listen + ": expected ADDR:PORT, e.g. 127.0.0.1:8470");
  o.host = listen.substr(0, colon);
  o.port = std::stoi(listen.substr(colon + 1));
  if (o.port > 65535) throw InputError("--listen " + listen + ": port must be 0 to 65535");
  o.data_dir = data_dir;
  if (!token_file.empty()) o.token = server::read_token_file(token_file);
  o.max_body_bytes = static_cast<std::size_t>(max_body_mb * 1024 * 1024);

  server::PostServer srv(o);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);
  std::cout << "semta serve: http://" << o.host << ":" << srv.port() << "/ (data " << o.data_dir.string()
            << (o.token ? ", uploads need the bearer token" : ", no token: anyone who reaches it may upload")
            << ")" << std::endl;
  std::thread watcher([&srv] {
    while (!g_stop.load()) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    srv.stop();
  });
  srv.serve();
  g_stop.store(true);
  watcher.join();
  return 0;
}

}  // namespace semta::cli
