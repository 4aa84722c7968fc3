#pragma once
// The body of the upload fuzz target (tests/fuzz/upload_fuzzer.cpp), shared
// with the corpus regression test of the default suite (corpus_test.cpp): the
// input is the body of one unit's upload request (multipart/form-data with
// the boundary kUploadBoundary), read by httplib's request parser through the
// server's router (server/http_router.hpp), split into its parts by
// server::upload_parts and checked by server::parse_upload, as the upload
// route does before it stores anything. Any input must end in an upload, a
// 4xx from the parser, or a semta::Error; another exception is a bug
// (UploadHarness::feed throws it on), as is a sanitizer report.
#include "server/upload_request.hpp"
// After the server headers (Eigen): see server/http_router.hpp.
#include "server/http_router.hpp"

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <stdexcept>
#include <string>
#include <string_view>

#include "core/errors.hpp"

namespace semta::fuzz {

inline constexpr std::string_view kUploadBoundary = "semta-fuzz-boundary";

// A request held in a string: what the router reads, its response discarded.
class MemoryStream final : public httplib::Stream {
 public:
  explicit MemoryStream(std::string request) : request_(std::move(request)) {}
  bool is_readable() const override { return at_ < request_.size(); }
  bool is_writable() const override { return true; }
  ssize_t read(char* ptr, size_t size) override {
    const std::size_t n = std::min(size, request_.size() - at_);
    std::memcpy(ptr, request_.data() + at_, n);
    at_ += n;
    return static_cast<ssize_t>(n);
  }
  ssize_t write(const char*, size_t size) override { return static_cast<ssize_t>(size); }
  void get_remote_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 1;
  }
  void get_local_ip_and_port(std::string& ip, int& port) const override {
    ip = "127.0.0.1";
    port = 2;
  }
  socket_t socket() const override { return 0; }

 private:
  std::string request_;
  std::size_t at_ = 0;
};

class UploadHarness {
 public:
  UploadHarness() {
    router_.Post(R"(/api/runs/fuzz/units/0)", [this](const httplib::Request& req, httplib::Response& res) {
      try {
        (void)server::parse_upload(server::upload_parts(req), 0);
        res.status = 201;
      } catch (const Error&) {
        res.status = 400;
      } catch (const std::exception& e) {
        unexpected_ = e.what();  // httplib would turn it into a 500: hand it on
        res.status = 500;
      }
    });
  }

  // Throws std::logic_error when the upload ended in an exception that is not a semta::Error.
  void feed(const std::uint8_t* data, std::size_t size) {
    std::string request = "POST /api/runs/fuzz/units/0 HTTP/1.1\r\nHost: fuzz\r\n"
                          "Content-Type: multipart/form-data; boundary=" +
                          std::string(kUploadBoundary) + "\r\nContent-Length: " + std::to_string(size) + "\r\n\r\n";
    request.append(reinterpret_cast<const char*>(data), size);
    MemoryStream stream(std::move(request));
    bool client_closes = false;
    unexpected_.clear();
    (void)router_.serve_request(stream, true, client_closes);
    if (!unexpected_.empty()) throw std::logic_error("upload: an exception that is not a semta::Error: " + unexpected_);
  }

 private:
  server::HttpRouter router_;
  std::string unexpected_;
};

}  // namespace semta::fuzz
