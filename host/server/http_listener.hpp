#pragma once
// The connections of `semta serve`: one poll loop that accepts every
// connection and holds it until its request headers are complete, and a pool
// of request threads that each serve one request at a time.
//
// Why not httplib's own listen(): it gives each accepted connection a thread
// at once, and that thread waits for the headers as long as the client keeps
// them trickling (every byte restarts its read timeout), so as many slow
// clients as there are threads lock everyone out. Here a connection waiting
// for its headers, or idle between two requests, costs a poll entry and no
// thread, and:
//   - its headers must be complete within header_timeout (408 otherwise);
//   - one client address holds at most max_connections_per_address
//     connections: a new one beyond that closes the address's connection
//     that has waited longest for its headers (the slow ones go first, a
//     client that sends whole requests is never the oldest waiter for long);
//   - one client address has at most max_in_service_per_address requests on
//     request threads at once; its further complete requests wait their turn
//     in the poll loop, so one client never takes every thread.
//
// Binding: SO_REUSEADDR only (a restarted server binds past TIME_WAIT), never
// SO_REUSEPORT, which httplib sets by default and with which a second server
// binds the same port and takes part of the first one's traffic.
#include <atomic>
#include <chrono>
#include <condition_variable>
#include <cstddef>
#include <deque>
#include <functional>
#include <memory>
#include <mutex>
#include <string>
#include <thread>
#include <utility>
#include <vector>

namespace httplib {
class Stream;
}

namespace semta::server {

struct ListenerLimits {
  int request_threads = 16;
  // From connect, or from the first byte of a kept-alive connection's next
  // request, to the blank line that ends the headers.
  std::chrono::milliseconds header_timeout{10'000};
  // A kept-alive connection that sends no next request.
  std::chrono::milliseconds idle_timeout{5'000};
  // On a request thread: the longest wait for the next byte of a body, or
  // for room to send.
  std::chrono::milliseconds io_timeout{10'000};
  // Above what one host of many units posting at once opens (the load test
  // runs 50 clients from one address), far below the descriptors we have.
  int max_connections_per_address = 128;
  // Three quarters of the request threads: a quarter stays for other clients.
  int max_in_service_per_address = 12;
  // All addresses together: keeps descriptors below select()'s FD_SETSIZE,
  // which httplib's request code refuses (500) above.
  int max_connections = 512;
  std::size_t max_header_bytes = 64u << 10;  // request line and headers (431 beyond)
  int max_requests_per_connection = 100;
};

class HttpListener {
 public:
  // Serves one request on a connection whose headers are in (`last`: the
  // connection's final one); true when the connection stays open for another.
  using RequestHandler = std::function<bool(httplib::Stream& connection, bool last)>;

  // Binds host:port (a numeric IPv4 or IPv6 address, without brackets, or a
  // name) and listens. Throws InputError "cannot bind ..." with the reason
  // (the port in use, not an address of this machine, ...).
  HttpListener(const std::string& host, int port, const ListenerLimits& limits, RequestHandler handler);
  ~HttpListener();
  HttpListener(const HttpListener&) = delete;
  HttpListener& operator=(const HttpListener&) = delete;

  int port() const { return port_; }

  // Accepts and serves until stop(); returns once every request thread has
  // finished its request.
  void serve();
  // From any thread.
  void stop();

  class Connection;

 private:
  struct AddressState;
  struct Returned;
  void wake();
  void request_thread();

  ListenerLimits limits_;
  RequestHandler handler_;
  int listen_fd_ = -1;
  int wake_fd_ = -1;
  int port_ = 0;
  std::atomic<bool> stopping_{false};

  // Handed between the poll loop and the request threads.
  std::mutex mutex_;
  std::condition_variable ready_cv_;
  std::deque<std::unique_ptr<Connection>> ready_;  // complete requests for the request threads
  std::vector<Returned> returned_;                 // served, back to the poll loop
  bool threads_stopping_ = false;
};

}  // namespace semta::server
