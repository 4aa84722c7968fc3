#pragma once
// HTTP helpers for the server tests: a multipart upload as `semta run
// --post` sends it, waiting for a run's status, and a raw socket for
// requests no HTTP library would send (cut off mid-body).
// Eigen (through server/) before httplib: <resolv.h>, which httplib pulls in,
// defines a macro _res that Eigen uses as a parameter name.
#include "server/unit_upload.hpp"

#include <arpa/inet.h>
#include <httplib.h>
#include <netinet/in.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <nlohmann/json.hpp>
#include <string>
#include <thread>

namespace semta::test {

inline httplib::Result upload(httplib::Client& cli, const std::string& run, int unit,
                              const server::UploadFiles& files, const std::string& token = "") {
  httplib::MultipartFormDataItems items;
  for (const auto& [name, content] : files) items.push_back({name, content, name, "text/plain"});
  httplib::Headers h;
  if (!token.empty()) h.emplace("Authorization", "Bearer " + token);
  return cli.Post("/api/runs/" + run + "/units/" + std::to_string(unit), h, items);
}

inline nlohmann::json get_json(httplib::Client& cli, const std::string& path) {
  auto r = cli.Get(path);
  if (!r || r->status != 200) return nullptr;
  return nlohmann::json::parse(r->body);
}

// Polls the run until its status is `status` (or the guard of 120 s runs
// out, which fails the test that waits: not a timing assertion, a hang guard).
inline nlohmann::json wait_for_status(httplib::Client& cli, const std::string& run, const std::string& status) {
  nlohmann::json j;
  for (int i = 0; i < 1200; ++i) {
    j = get_json(cli, "/api/runs/" + run);
    if (j.is_object() && j["status"] == status) return j;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  return j;
}

// A TCP connection to 127.0.0.1:port that sends exactly what it is given.
class RawConnection {
 public:
  explicit RawConnection(int port) {
    fd_ = socket(AF_INET, SOCK_STREAM, 0);
    sockaddr_in a{};
    a.sin_family = AF_INET;
    a.sin_port = htons(static_cast<std::uint16_t>(port));
    a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    ok_ = fd_ >= 0 && connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
  }
  ~RawConnection() { close(); }
  bool ok() const { return ok_; }
  void send(const std::string& s) { (void)::send(fd_, s.data(), s.size(), MSG_NOSIGNAL); }
  // Everything until the server closes (or 10 s pass).
  std::string receive() {
    timeval tv{10, 0};
    setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &tv, sizeof tv);
    std::string out;
    char buf[4096];
    for (;;) {
      const auto n = ::recv(fd_, buf, sizeof buf, 0);
      if (n <= 0) break;
      out.append(buf, static_cast<std::size_t>(n));
    }
    return out;
  }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_ = -1;
  bool ok_ = false;
};

}  // namespace semta::test
