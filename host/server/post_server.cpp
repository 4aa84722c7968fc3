#include "server/post_server.hpp"

#include <httplib.h>
#include <sys/socket.h>

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/embedded_files.hpp"
#include "core/small_file.hpp"
#include "server/post_processing.hpp"

namespace semta::server {
namespace {

using nlohmann::json;

void reply(httplib::Response& res, int status, const json& body) {
  res.status = status;
  // replace: a message may quote bytes a client sent that are not UTF-8.
  res.set_content(body.dump(-1, ' ', false, json::error_handler_t::replace) + "\n", "application/json");
}

void error(httplib::Response& res, int status, const std::string& message) {
  reply(res, status, {{"error", message}});
}

// Constant-time comparison, so the time of a 401 says nothing about the token.
bool same_token(const std::string& a, const std::string& b) {
  if (a.size() != b.size() || b.empty()) return false;
  unsigned char d = 0;
  for (std::size_t i = 0; i < a.size(); ++i) d |= static_cast<unsigned char>(a[i] ^ b[i]);
  return d == 0;
}

json run_json(const RunInfo& r) {
  json units = json::array();
  for (const auto& u : r.uploads)
    units.push_back({{"unit", u.unit}, {"digest", u.digest}, {"bytes", u.bytes}, {"received_s", u.received_s}});
  return {{"name", r.name},
          {"status", r.status},
          {"message", r.message},
          {"expected_units", r.expected_units},
          {"received_units", r.uploads.size()},
          {"units", units},
          {"times_processed", r.times_processed},
          {"units_processed", r.units_processed},
          {"created_s", r.created_s},
          {"updated_s", r.updated_s},
          {"results", r.results}};
}

const char* content_type(const std::string& file) {
  if (file.ends_with(".json")) return "application/json";
  if (file.ends_with(".csv")) return "text/csv";
  return "application/octet-stream";
}

}  // namespace

std::string read_token_file(const std::filesystem::path& file) {
  const auto text = read_small_file(file, {"token file", kMaxTokenFileBytes});
  if (readable_by_others(file))
    std::cerr << "semta: warning: " << file.string()
              << ": the token file can be read by other users (chmod 600 " << file.string() << ")\n";
  const std::string line = text.substr(0, text.find('\n'));
  const auto b = line.find_first_not_of(" \t\r");
  const auto e = line.find_last_not_of(" \t\r");
  if (b == std::string::npos) throw InputError(file.string() + ": the token file's first line is empty");
  return line.substr(b, e - b + 1);
}

PostServer::PostServer(const ServerOptions& options)
    : options_(options), store_(options.data_dir), http_(std::make_unique<httplib::Server>()) {
  if (std::ifstream js(SEMTA_CHARTJS, std::ios::binary); js) {
    std::ostringstream s;
    s << js.rdbuf();
    chart_js_ = s.str();
  }
  const int threads = options_.threads;
  http_->new_task_queue = [threads] { return new httplib::ThreadPool(static_cast<std::size_t>(threads)); };
  http_->set_payload_max_length(options_.max_body_bytes);
  // httplib listens with a backlog of 5: a burst of clients overflows it and
  // their handshakes are dropped. The socket is taken here (before bind) and
  // listened on again below with the system's maximum.
  int listen_fd = -1;
  http_->set_socket_options([&listen_fd](int sock) {
    httplib::default_socket_options(sock);
    listen_fd = sock;
  });
  routes();
  if (options_.port == 0) {
    port_ = http_->bind_to_any_port(options_.host);
    if (port_ < 0) throw InputError("--listen " + options_.host + ":0: cannot bind");
  } else {
    if (!http_->bind_to_port(options_.host, options_.port))
      throw InputError("--listen " + options_.host + ":" + std::to_string(options_.port) +
                       ": cannot bind (in use, or not an address of this machine)");
    port_ = options_.port;
  }
  if (listen_fd >= 0) ::listen(listen_fd, SOMAXCONN);
  worker_ = std::thread([this] { worker_loop(); });
  for (const auto& run : store_.runs_processing()) enqueue(run);  // resume what a crash cut off
}

PostServer::~PostServer() {
  stop();
  {
    std::lock_guard lock(queue_mutex_);
    stopping_ = true;
  }
  queue_cv_.notify_all();
  if (worker_.joinable()) worker_.join();
}

void PostServer::serve() { http_->listen_after_bind(); }

void PostServer::stop() {
  if (http_) http_->stop();
}

void PostServer::enqueue(const std::string& run) {
  {
    std::lock_guard lock(queue_mutex_);
    queue_.push_back(run);
  }
  queue_cv_.notify_one();
}

void PostServer::worker_loop() {
  for (;;) {
    std::string run;
    {
      std::unique_lock lock(queue_mutex_);
      queue_cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      run = queue_.front();
      queue_.pop_front();
    }
    try {
      process(run);
    } catch (const std::exception& e) {
      std::cerr << "semta serve: run " << run << ": " << e.what() << "\n";
    }
  }
}

void PostServer::process(const std::string& run) {
  const auto uploads = store_.uploads(run);
  std::map<std::string, std::string> files;
  bool ok = true;
  std::string message;
  try {
    std::vector<UnitData> units;
    for (const auto& [unit, f] : uploads) units.push_back(parse_upload(f, unit));
    const auto post = post_process(units);
    files = post.files;
    files["dashboard.json"] = dashboard_json(run, units, &post).dump() + "\n";
    message = "processed " + std::to_string(units.size()) + " unit(s)";
  } catch (const std::exception& e) {
    ok = false;
    message = e.what();
    files.clear();
  }
  if (store_.finish_processing(run, static_cast<int>(uploads.size()), files, ok, message)) enqueue(run);
}

void PostServer::routes() {
  auto& s = *http_;
  const auto authorized = [this](const httplib::Request& req, httplib::Response& res) {
    if (!options_.token) return true;
    const auto h = req.get_header_value("Authorization");
    if (h.rfind("Bearer ", 0) == 0 && same_token(h.substr(7), *options_.token)) return true;
    res.set_header("WWW-Authenticate", "Bearer");
    error(res, 401, "this server needs \"Authorization: Bearer <token>\" for uploads (the token of --token-file)");
    return false;
  };
  const auto valid_run = [](const std::string& name, httplib::Response& res) {
    if (is_valid_run_name(name)) return true;
    error(res, 400, "run name: expected 1 to 100 of A-Z a-z 0-9 . _ - (not starting with '.')");
    return false;
  };

  s.set_exception_handler([](const httplib::Request&, httplib::Response& res, std::exception_ptr ep) {
    std::string what = "internal error";
    try {
      std::rethrow_exception(ep);
    } catch (const std::exception& e) {
      what = std::string("internal error: ") + e.what();
    } catch (...) {
    }
    error(res, 500, what);
  });
  // Statuses httplib sets itself (400 for an unreadable request, 413, 404)
  // get a JSON body saying which.
  s.set_error_handler(httplib::Server::HandlerWithResponse([](const httplib::Request& req, httplib::Response& res) {
    if (!res.body.empty()) return httplib::Server::HandlerResponse::Unhandled;
    std::string msg = "error";
    if (res.status == 413) msg = "request body too large";
    else if (res.status == 404) msg = "no such resource: " + req.path.substr(0, 200);
    else if (res.status == 400) msg = "malformed request (truncated or unreadable body, headers or multipart)";
    else if (res.status == 405) msg = "method not allowed";
    error(res, res.status, msg);
    return httplib::Server::HandlerResponse::Handled;
  }));

  s.Get("/", [](const httplib::Request&, httplib::Response& res) {
    const auto page = embedded::find("host/server/dashboard.html");
    res.set_content(page ? std::string(*page) : std::string("dashboard missing from this build"), "text/html");
  });
  s.Get("/static/chart.js", [this](const httplib::Request&, httplib::Response& res) {
    if (chart_js_.empty()) return error(res, 404, std::string(SEMTA_CHARTJS) + " is missing (scripts/setup.sh installs libjs-chart.js)");
    res.set_content(chart_js_, "application/javascript");
  });
  s.Get("/api/health", [this](const httplib::Request&, httplib::Response& res) {
    reply(res, 200, {{"ok", true}, {"runs", store_.list_runs().size()}, {"blobs", store_.blob_count()}});
  });

  s.Get("/api/runs", [this](const httplib::Request&, httplib::Response& res) {
    json runs = json::array();
    for (const auto& r : store_.list_runs()) runs.push_back(run_json(r));
    reply(res, 200, {{"runs", runs}});
  });
  s.Post("/api/runs", [=, this](const httplib::Request& req, httplib::Response& res) {
    if (!authorized(req, res)) return;
    json body;
    try {
      body = json::parse(req.body);
    } catch (const json::exception& e) {
      return error(res, 400, std::string("body: not JSON (") + e.what() + ")");
    }
    if (!body.is_object() || !body.contains("name") || !body["name"].is_string())
      return error(res, 400, "body: expected {\"name\": \"<run>\", \"expected_units\": <1..64>}");
    const std::string name = body["name"];
    if (!valid_run(name, res)) return;
    if (!body.contains("expected_units") || !body["expected_units"].is_number_integer() ||
        body["expected_units"].get<long long>() < 1 || body["expected_units"].get<long long>() > 64)
      return error(res, 400, "expected_units: expected an integer from 1 to 64");
    try {
      const bool created = store_.create_run(name, body["expected_units"].get<int>());
      reply(res, created ? 201 : 200, run_json(*store_.run(name)));
    } catch (const Conflict& e) {
      error(res, 409, e.what());
    }
  });

  s.Get(R"(/api/runs/([^/]+))", [=, this](const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1];
    if (!valid_run(name, res)) return;
    const auto r = store_.run(name);
    if (!r) return error(res, 404, "run " + name + ": no such run");
    reply(res, 200, run_json(*r));
  });

  s.Post(R"(/api/runs/([^/]+)/units/([^/]+))", [=, this](const httplib::Request& req, httplib::Response& res) {
    if (!authorized(req, res)) return;
    const std::string name = req.matches[1];
    if (!valid_run(name, res)) return;
    const std::string unit_text = req.matches[2];
    if (unit_text.empty() || unit_text.size() > 2 || unit_text.find_first_not_of("0123456789") != std::string::npos)
      return error(res, 400, "unit: expected a unit index 0 to 63 in the URL");
    const int unit = std::stoi(unit_text);
    if (!req.is_multipart_form_data())
      return error(res, 400, "body: expected multipart/form-data with the parts scenario.toml, units.csv, "
                             "truth.csv, frames.csv, measurements.csv, tracks.csv");
    UploadFiles files;
    for (const auto& [field, part] : req.files) {
      if (files.count(field)) return error(res, 400, "part " + field.substr(0, 64) + " appears twice");
      files[field] = part.content;
    }
    try {
      const auto data = parse_upload(files, unit);
      const auto out = store_.put_upload(name, unit, data.scene.multi.num_receivers, files);
      if (out.start_processing) enqueue(name);
      json j = run_json(*store_.run(name));
      j["stored"] = out.stored;
      j["digest"] = upload_digest(files);
      reply(res, out.stored ? 201 : 200, j);
    } catch (const Conflict& e) {
      error(res, 409, e.what());
    } catch (const InputError& e) {
      error(res, 400, e.what());
    }
  });

  s.Post(R"(/api/runs/([^/]+)/process)", [=, this](const httplib::Request& req, httplib::Response& res) {
    if (!authorized(req, res)) return;
    const std::string name = req.matches[1];
    if (!valid_run(name, res)) return;
    if (!store_.run(name)) return error(res, 404, "run " + name + ": no such run");
    try {
      if (store_.request_processing(name)) enqueue(name);
    } catch (const InputError& e) {
      return error(res, 409, e.what());
    }
    reply(res, 202, run_json(*store_.run(name)));
  });

  s.Get(R"(/api/runs/([^/]+)/results/([^/]+))", [=, this](const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1];
    if (!valid_run(name, res)) return;
    const std::string file = req.matches[2];
    const auto content = store_.result(name, file);
    if (!content) return error(res, 404, "run " + name + ": no result named " + file.substr(0, 64) + " (yet)");
    res.set_header("Content-Disposition", "attachment; filename=\"" + name + "_" + file + "\"");
    res.set_content(*content, content_type(file));
  });

  s.Get(R"(/api/runs/([^/]+)/dashboard)", [=, this](const httplib::Request& req, httplib::Response& res) {
    const std::string name = req.matches[1];
    if (!valid_run(name, res)) return;
    const auto r = store_.run(name);
    if (!r) return error(res, 404, "run " + name + ": no such run");
    if (r->status == "processed") {
      if (const auto d = store_.result(name, "dashboard.json")) return res.set_content(*d, "application/json");
    }
    std::vector<UnitData> units;
    for (const auto& [unit, f] : store_.uploads(name)) units.push_back(parse_upload(f, unit));
    reply(res, 200, dashboard_json(name, units, nullptr));
  });

  // Known paths with the wrong method: 405, not 404.
  const auto not_allowed = [](const char* allow) {
    return [allow](const httplib::Request&, httplib::Response& res) {
      res.set_header("Allow", allow);
      error(res, 405, std::string("method not allowed (allowed: ") + allow + ")");
    };
  };
  s.Get(R"(/api/runs/([^/]+)/units/([^/]+))", not_allowed("POST"));
  s.Get(R"(/api/runs/([^/]+)/process)", not_allowed("POST"));
  s.Post("/", not_allowed("GET"));
  s.Post(R"(/api/runs/([^/]+))", not_allowed("GET"));
  s.Post(R"(/api/runs/([^/]+)/results/([^/]+))", not_allowed("GET"));
  s.Post(R"(/api/runs/([^/]+)/dashboard)", not_allowed("GET"));
  for (const char* p : {"/", "/api/runs", R"(/api/runs/([^/]+))", R"(/api/runs/([^/]+)/units/([^/]+))",
                        R"(/api/runs/([^/]+)/process)", R"(/api/runs/([^/]+)/results/([^/]+))"}) {
    s.Put(p, not_allowed("GET, POST"));
    s.Patch(p, not_allowed("GET, POST"));
    s.Delete(p, not_allowed("GET, POST"));
  }
}

}  // namespace semta::server
