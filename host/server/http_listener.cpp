#include "server/http_listener.hpp"

#include <fcntl.h>
#include <netdb.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/eventfd.h>
#include <sys/socket.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstring>
#include <map>

// Eigen (through other server headers) before httplib elsewhere; this file
// includes no Eigen, and httplib only for its Stream interface.
#include <httplib.h>

#include "core/errors.hpp"

namespace semta::server {
namespace {

using Clock = std::chrono::steady_clock;

// Waits for `events` on fd for up to `timeout`; false on timeout or error.
bool wait_for(int fd, short events, std::chrono::milliseconds timeout) {
  const auto end = Clock::now() + timeout;
  for (;;) {
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(end - Clock::now()).count();
    pollfd p{fd, events, 0};
    const int n = ::poll(&p, 1, static_cast<int>(std::max<long long>(left, 0)));
    if (n > 0) return (p.revents & (events | POLLHUP | POLLERR)) != 0;
    if (n == 0 || errno != EINTR) return false;
  }
}

std::string numeric_host(const sockaddr* a, socklen_t len, int& port) {
  char host[NI_MAXHOST] = {0}, serv[NI_MAXSERV] = {0};
  if (::getnameinfo(a, len, host, sizeof host, serv, sizeof serv, NI_NUMERICHOST | NI_NUMERICSERV) != 0) {
    port = 0;
    return "unknown";
  }
  port = std::atoi(serv);
  return host;
}

// The bytes sent when the poll loop gives up on a request itself.
std::string plain_response(int status, const char* reason, const std::string& message) {
  const std::string body = "{\"error\":\"" + message + "\"}\n";
  return "HTTP/1.1 " + std::to_string(status) + " " + reason +
         "\r\nContent-Type: application/json\r\nConnection: close\r\nContent-Length: " + std::to_string(body.size()) +
         "\r\n\r\n" + body;
}

}  // namespace

// One client connection: the httplib::Stream a request thread reads the
// request from (the bytes the poll loop already took first), and what the
// poll loop keeps about it while it waits.
class HttpListener::Connection final : public httplib::Stream {
 public:
  Connection(int fd, std::string peer, int peer_port, std::chrono::milliseconds io_timeout)
      : fd_(fd), peer_(std::move(peer)), peer_port_(peer_port), io_timeout_(io_timeout) {}
  ~Connection() override {
    ::shutdown(fd_, SHUT_RDWR);
    ::close(fd_);
  }
  Connection(const Connection&) = delete;
  Connection& operator=(const Connection&) = delete;

  bool is_readable() const override { return unread() > 0 || wait_for(fd_, POLLIN, io_timeout_); }
  bool is_writable() const override { return wait_for(fd_, POLLOUT, io_timeout_); }

  ssize_t read(char* ptr, size_t size) override {
    if (unread() == 0) {
      buffer_.clear();
      offset_ = scanned_ = 0;
      for (;;) {
        if (!wait_for(fd_, POLLIN, io_timeout_)) return -1;
        const auto n = ::recv(fd_, ptr, size, 0);
        if (n >= 0) return n;
        if (errno != EAGAIN && errno != EWOULDBLOCK && errno != EINTR) return -1;
      }
    }
    const std::size_t n = std::min(size, unread());
    std::memcpy(ptr, buffer_.data() + offset_, n);
    offset_ += n;
    return static_cast<ssize_t>(n);
  }

  ssize_t write(const char* ptr, size_t size) override {
    std::size_t sent = 0;
    while (sent < size) {
      const auto n = ::send(fd_, ptr + sent, size - sent, MSG_NOSIGNAL);
      if (n > 0) {
        sent += static_cast<std::size_t>(n);
      } else if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR)) {
        if (!wait_for(fd_, POLLOUT, io_timeout_)) return -1;
      } else {
        return -1;
      }
    }
    return static_cast<ssize_t>(sent);
  }

  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = peer_;
    port = peer_port_;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    sockaddr_storage a{};
    socklen_t len = sizeof a;
    port = 0;
    ip.clear();
    if (::getsockname(fd_, reinterpret_cast<sockaddr*>(&a), &len) == 0)
      ip = numeric_host(reinterpret_cast<sockaddr*>(&a), len, port);
  }
  socket_t socket() const override { return fd_; }

  // The poll loop's side. Takes one chunk of what has arrived, without
  // waiting (one chunk: a body sent right behind the headers is the request
  // thread's to read, not the poll loop's); false at the end of the stream
  // or an error.
  bool fill() {
    char chunk[16384];
    const auto n = ::recv(fd_, chunk, sizeof chunk, MSG_DONTWAIT);
    if (n > 0) {
      buffer_.append(chunk, static_cast<std::size_t>(n));
      return true;
    }
    if (n == 0) return false;
    return errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR;
  }
  // The blank line that ends the request headers has arrived.
  bool headers_complete() {
    const auto at = buffer_.find("\r\n\r\n", std::max(offset_, scanned_));
    if (at != std::string::npos) return true;
    scanned_ = buffer_.size() >= 3 ? buffer_.size() - 3 : 0;
    return false;
  }
  std::size_t unread() const { return buffer_.size() - offset_; }
  // After a request: what the thread did not read is the start of the next.
  void drop_read_bytes() {
    buffer_.erase(0, offset_);
    offset_ = scanned_ = 0;
  }
  void send_best_effort(const std::string& bytes) { (void)::send(fd_, bytes.data(), bytes.size(), MSG_NOSIGNAL | MSG_DONTWAIT); }

  int fd() const { return fd_; }
  const std::string& peer() const { return peer_; }

  Clock::time_point deadline{};
  bool idle = false;         // kept alive, no byte of a next request yet
  bool closed = false;       // counted out; destroyed by the poll loop
  std::uint64_t arrival = 0;  // order of arrival in the waiting list (oldest first)
  int requests = 0;

 private:
  int fd_;
  std::string peer_;
  int peer_port_;
  std::chrono::milliseconds io_timeout_;
  std::string buffer_;
  std::size_t offset_ = 0;   // bytes of buffer_ already read by the request thread
  std::size_t scanned_ = 0;  // no "\r\n\r\n" starts before this
};

struct HttpListener::AddressState {
  int open = 0;        // connections of this address, in any state
  int in_service = 0;  // on a request thread now
  std::deque<std::unique_ptr<Connection>> waiting_turn;  // complete requests over max_in_service
};

struct HttpListener::Returned {
  std::unique_ptr<Connection> connection;
  bool keep = false;
};

HttpListener::HttpListener(const std::string& host, int port, const ListenerLimits& limits, RequestHandler handler)
    : limits_(limits), handler_(std::move(handler)) {
  const std::string where = (host.find(':') != std::string::npos ? "[" + host + "]" : host) + ":" + std::to_string(port);
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_STREAM;
  hints.ai_flags = AI_PASSIVE | AI_NUMERICSERV;
  addrinfo* found = nullptr;
  if (const int rc = ::getaddrinfo(host.c_str(), std::to_string(port).c_str(), &hints, &found); rc != 0)
    throw InputError("cannot bind " + where + ": " + ::gai_strerror(rc));
  std::string reason = "no address";
  for (auto* a = found; a && listen_fd_ < 0; a = a->ai_next) {
    const int fd = ::socket(a->ai_family, a->ai_socktype | SOCK_CLOEXEC | SOCK_NONBLOCK, a->ai_protocol);
    if (fd < 0) {
      reason = std::strerror(errno);
      continue;
    }
    const int yes = 1;
    ::setsockopt(fd, SOL_SOCKET, SO_REUSEADDR, &yes, sizeof yes);
    if (::bind(fd, a->ai_addr, a->ai_addrlen) != 0 || ::listen(fd, SOMAXCONN) != 0) {
      const int e = errno;
      reason = std::strerror(e);
      if (e == EADDRINUSE) reason += " (another server listens on this port)";
      if (e == EADDRNOTAVAIL) reason += " (not an address of this machine)";
      ::close(fd);
      continue;
    }
    listen_fd_ = fd;
  }
  ::freeaddrinfo(found);
  if (listen_fd_ < 0) throw InputError("cannot bind " + where + ": " + reason);
  sockaddr_storage bound{};
  socklen_t len = sizeof bound;
  ::getsockname(listen_fd_, reinterpret_cast<sockaddr*>(&bound), &len);
  (void)numeric_host(reinterpret_cast<sockaddr*>(&bound), len, port_);
  wake_fd_ = ::eventfd(0, EFD_NONBLOCK | EFD_CLOEXEC);
  if (wake_fd_ < 0) {
    ::close(listen_fd_);
    throw Error(std::string("eventfd: ") + std::strerror(errno));
  }
}

HttpListener::~HttpListener() {
  if (listen_fd_ >= 0) ::close(listen_fd_);
  if (wake_fd_ >= 0) ::close(wake_fd_);
}

void HttpListener::wake() {
  const std::uint64_t one = 1;
  (void)!::write(wake_fd_, &one, sizeof one);
}

void HttpListener::stop() {
  stopping_ = true;
  wake();
}

void HttpListener::request_thread() {
  for (;;) {
    std::unique_ptr<Connection> c;
    {
      std::unique_lock lock(mutex_);
      ready_cv_.wait(lock, [this] { return threads_stopping_ || !ready_.empty(); });
      if (threads_stopping_) return;
      c = std::move(ready_.front());
      ready_.pop_front();
    }
    ++c->requests;
    bool keep = false;
    try {
      keep = handler_(*c, c->requests >= limits_.max_requests_per_connection);
    } catch (...) {
      keep = false;  // the handler answers its own errors; anything else ends the connection
    }
    c->drop_read_bytes();
    {
      std::lock_guard lock(mutex_);
      returned_.push_back({std::move(c), keep && !stopping_});
    }
    wake();
  }
}

void HttpListener::serve() {
  std::vector<std::thread> threads;
  for (int i = 0; i < std::max(1, limits_.request_threads); ++i) threads.emplace_back([this] { request_thread(); });

  std::vector<std::unique_ptr<Connection>> waiting;  // for their (next) request's headers
  std::map<std::string, AddressState> addresses;
  int open = 0;
  std::uint64_t arrivals = 0;

  const auto close_out = [&](Connection& c) {
    if (c.closed) return;
    c.closed = true;
    --open;
    --addresses[c.peer()].open;
  };
  const auto forget_address_if_unused = [&](const std::string& peer) {
    const auto it = addresses.find(peer);
    if (it != addresses.end() && it->second.open <= 0 && it->second.in_service <= 0 && it->second.waiting_turn.empty())
      addresses.erase(it);
  };
  const auto to_thread = [&](std::unique_ptr<Connection> c) {
    auto& a = addresses[c->peer()];
    if (a.in_service >= limits_.max_in_service_per_address) {
      a.waiting_turn.push_back(std::move(c));
      return;
    }
    ++a.in_service;
    {
      std::lock_guard lock(mutex_);
      ready_.push_back(std::move(c));
    }
    ready_cv_.notify_one();
  };
  // The connection of `peer` (any peer when empty) that has waited longest for its headers.
  const auto oldest_waiting = [&](const std::string* peer) -> Connection* {
    Connection* oldest = nullptr;
    for (auto& w : waiting)
      if (w && !w->closed && (!peer || w->peer() == *peer) && (!oldest || w->arrival < oldest->arrival))
        oldest = w.get();
    return oldest;
  };
  const auto start_waiting = [&](std::unique_ptr<Connection> c, Clock::time_point now) {
    if (c->headers_complete()) return to_thread(std::move(c));  // the client already sent its next request
    c->idle = c->unread() == 0;
    c->deadline = now + (c->idle ? limits_.idle_timeout : limits_.header_timeout);
    c->arrival = arrivals++;
    waiting.push_back(std::move(c));
  };
  const auto admit = [&](int fd, const std::string& peer, int peer_port, Clock::time_point now) {
    auto& a = addresses[peer];
    if (a.open >= limits_.max_connections_per_address) {
      if (auto* victim = oldest_waiting(&peer)) close_out(*victim);
    }
    if (open >= limits_.max_connections) {
      if (auto* victim = oldest_waiting(nullptr)) close_out(*victim);
    }
    if (a.open >= limits_.max_connections_per_address || open >= limits_.max_connections) {
      ::close(fd);  // every connection of this address (or of all) is in service: refuse
      forget_address_if_unused(peer);
      return;
    }
    ++a.open;
    ++open;
    start_waiting(std::make_unique<Connection>(fd, peer, peer_port, limits_.io_timeout), now);
  };

  std::vector<pollfd> fds;
  std::vector<Connection*> polled;
  while (!stopping_) {
    auto now = Clock::now();
    auto next = now + std::chrono::seconds(1);
    fds.assign({pollfd{wake_fd_, POLLIN, 0}, pollfd{listen_fd_, POLLIN, 0}});
    polled.clear();
    for (auto& w : waiting) {
      fds.push_back(pollfd{w->fd(), POLLIN, 0});
      polled.push_back(w.get());
      next = std::min(next, w->deadline);
    }
    const auto wait_ms = std::chrono::duration_cast<std::chrono::milliseconds>(next - now).count();
    if (::poll(fds.data(), fds.size(), static_cast<int>(std::clamp<long long>(wait_ms, 0, 1000))) < 0 &&
        errno != EINTR)
      break;
    now = Clock::now();

    // Headers arriving (or connections ending) while they wait.
    for (std::size_t i = 0; i < polled.size(); ++i) {
      auto& c = *polled[i];
      if (c.closed || fds[i + 2].revents == 0) continue;
      const bool open_still = c.fill();
      if (c.idle && c.unread() > 0) {
        c.idle = false;
        c.deadline = now + limits_.header_timeout;
      }
      if (!open_still && !c.headers_complete()) {
        close_out(c);
        continue;
      }
      // Complete headers are served even when the client has half-closed after them.
      if (c.headers_complete()) {
        for (auto& w : waiting)
          if (w.get() == &c) to_thread(std::move(w));
      } else if (c.unread() > limits_.max_header_bytes) {
        c.send_best_effort(plain_response(431, "Request Header Fields Too Large", "request headers too large"));
        close_out(c);
      }
    }
    // Served requests: back to waiting for the next, or closed; the address's
    // next complete request takes the freed turn.
    if (fds[0].revents != 0) {
      std::uint64_t count = 0;
      (void)!::read(wake_fd_, &count, sizeof count);
    }
    std::vector<Returned> back;
    {
      std::lock_guard lock(mutex_);
      back.swap(returned_);
    }
    for (auto& r : back) {
      const std::string peer = r.connection->peer();
      auto& a = addresses[peer];
      --a.in_service;
      if (r.keep) {
        start_waiting(std::move(r.connection), now);
      } else {
        close_out(*r.connection);
        r.connection.reset();
      }
      auto& after = addresses[peer];
      while (!after.waiting_turn.empty() && after.in_service < limits_.max_in_service_per_address) {
        auto next_turn = std::move(after.waiting_turn.front());
        after.waiting_turn.pop_front();
        to_thread(std::move(next_turn));
      }
      forget_address_if_unused(peer);
    }
    // New connections.
    if (fds[1].revents != 0) {
      for (int k = 0; k < 64; ++k) {
        sockaddr_storage a{};
        socklen_t len = sizeof a;
        const int fd = ::accept4(listen_fd_, reinterpret_cast<sockaddr*>(&a), &len, SOCK_NONBLOCK | SOCK_CLOEXEC);
        if (fd < 0) {
          // Out of descriptors: give up the longest waiter so the next accept can succeed.
          if (errno == EMFILE || errno == ENFILE) {
            if (auto* victim = oldest_waiting(nullptr)) close_out(*victim);
            else std::this_thread::sleep_for(std::chrono::milliseconds(1));  // all in service: wait, do not spin
          }
          break;
        }
        int peer_port = 0;
        const std::string peer = numeric_host(reinterpret_cast<sockaddr*>(&a), len, peer_port);
        admit(fd, peer, peer_port, now);
      }
    }
    // Headers not complete in time; idle connections past their keep-alive.
    for (auto& w : waiting) {
      if (!w || w->closed || now < w->deadline) continue;
      if (!w->idle)
        w->send_best_effort(plain_response(408, "Request Timeout", "request headers not complete in time"));
      close_out(*w);
    }
    std::string last_peer;
    for (auto& w : waiting)
      if (w && w->closed) {
        last_peer = w->peer();
        w.reset();
        forget_address_if_unused(last_peer);
      }
    std::erase_if(waiting, [](const auto& w) { return !w; });
  }

  // Stop: no new connection; the request threads finish what they serve.
  {
    std::lock_guard lock(mutex_);
    threads_stopping_ = true;
  }
  ready_cv_.notify_all();
  for (auto& t : threads) t.join();
  std::lock_guard lock(mutex_);
  ready_.clear();
  returned_.clear();
}

}  // namespace semta::server
