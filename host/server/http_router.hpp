#pragma once
// httplib's request parsing, routing and response writing, one request at a
// time on a stream the caller owns (HttpListener's connections, the upload
// fuzz target's memory stream), instead of httplib's own accept loop.
// Include server headers that pull in Eigen before this one: <resolv.h>,
// which httplib includes, defines a macro _res that Eigen uses as a name.
#include <httplib.h>

#include <functional>

namespace semta::server {

class HttpRouter : public httplib::Server {
 public:
  // Reads one request from `stream`, routes it and writes the response.
  // `last`: answer with "Connection: close". `client_closes` is set when the
  // request asked to close. `setup` sees the parsed request before routing.
  // False when no request could be read or the response could not be sent.
  bool serve_request(httplib::Stream& stream, bool last, bool& client_closes,
                     const std::function<void(httplib::Request&)>& setup = nullptr) {
    return process_request(stream, last, client_closes, setup);
  }
};

}  // namespace semta::server
