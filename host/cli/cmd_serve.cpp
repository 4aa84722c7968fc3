// semta serve [--listen ADDR:PORT] [--data DIR] [--token-file F]: the
// post-processing server and its dashboard (server/post_server.hpp).
#include <sys/stat.h>

#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <iostream>
#include <thread>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "server/post_server.hpp"

namespace semta::cli {
namespace {

std::atomic<bool> g_stop{false};  // set by SIGINT/SIGTERM, polled by a watcher thread
extern "C" void on_stop_signal(int) { g_stop.store(true); }

// ADDR:PORT, with an IPv6 address in brackets ([::1]:8470, as in a URL).
void parse_listen(const std::string& listen, server::ServerOptions& o) {
  const auto bad = [&] {
    return InputError("--listen " + listen + ": expected ADDR:PORT, e.g. 127.0.0.1:8470 or [::1]:8470");
  };
  const auto colon = listen.rfind(':');
  if (colon == std::string::npos || colon == 0 || colon + 1 == listen.size() ||
      listen.find_first_not_of("0123456789", colon + 1) != std::string::npos || listen.size() - colon > 6)
    throw bad();
  std::string host = listen.substr(0, colon);
  if (host.front() == '[') {
    if (host.size() < 3 || host.back() != ']') throw bad();
    host = host.substr(1, host.size() - 2);
  } else if (host.find(':') != std::string::npos) {
    throw InputError("--listen " + listen + ": an IPv6 address goes in brackets, e.g. [::1]:8470");
  }
  o.host = host;
  o.port = std::stoi(listen.substr(colon + 1));
  if (o.port > 65535) throw InputError("--listen " + listen + ": port must be 0 to 65535");
}

// The token is a password: a file others can read gives it away.
void warn_if_token_file_is_open(const std::string& token_file) {
  struct stat st {};
  if (::stat(token_file.c_str(), &st) != 0 || (st.st_mode & (S_IRWXG | S_IRWXO)) == 0) return;
  char mode[8];
  std::snprintf(mode, sizeof mode, "%04o", static_cast<unsigned>(st.st_mode & 07777));
  std::cerr << "semta serve: warning: --token-file " << token_file << " is readable by other users (mode " << mode
            << "); chmod 600 " << token_file << "\n";
}

}  // namespace

int run_serve(const std::string& listen, const std::string& data_dir, const std::string& token_file,
              double max_body_mb) {
  server::ServerOptions o;
  parse_listen(listen, o);
  o.data_dir = data_dir;
  if (!token_file.empty()) o.token = server::read_token_file(token_file);
  if (!token_file.empty()) warn_if_token_file_is_open(token_file);
  o.max_body_bytes = static_cast<std::size_t>(max_body_mb * 1024 * 1024);

  server::PostServer srv(o);
  std::signal(SIGINT, on_stop_signal);
  std::signal(SIGTERM, on_stop_signal);
  std::signal(SIGPIPE, SIG_IGN);
  const std::string shown_host = o.host.find(':') != std::string::npos ? "[" + o.host + "]" : o.host;
  std::cout << "semta serve: http://" << shown_host << ":" << srv.port() << "/ (data " << o.data_dir.string()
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
