#include "server/post_server.hpp"

#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "core/embedded_files.hpp"
#include "core/small_file.hpp"
#include "server/post_processing.hpp"
// After post_processing.hpp (Eigen): see server/http_router.hpp.
#include "server/http_router.hpp"
#include "server/upload_request.hpp"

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

// The credentials of an Authorization header in the Bearer scheme, or
// nullopt. RFC 7235: the scheme is case-insensitive and one or more spaces
// separate it from the credentials.
std::optional<std::string> bearer_credentials(const std::string& header) {
  constexpr std::string_view scheme = "bearer";
  if (header.size() <= scheme.size() || header[scheme.size()] != ' ') return std::nullopt;
  for (std::size_t i = 0; i < scheme.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(header[i])) != scheme[i]) return std::nullopt;
  const auto start = header.find_first_not_of(' ', scheme.size());
  if (start == std::string::npos) return std::nullopt;
  return header.substr(start);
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
    : options_(options),
      data_lock_(options.data_dir),
      store_(options.data_dir),
      router_(std::make_unique<HttpRouter>()) {
  if (std::ifstream js(SEMTA_CHARTJS, std::ios::binary); js) {
    std::ostringstream s;
    s << js.rdbuf();
    chart_js_ = s.str();
  }
  router_->set_payload_max_length(options_.max_body_bytes);
  // What the Keep-Alive response header announces: the listener's limits.
  router_->set_keep_alive_max_count(static_cast<std::size_t>(options_.limits.max_requests_per_connection));
  router_->set_keep_alive_timeout(
      std::chrono::duration_cast<std::chrono::seconds>(options_.limits.idle_timeout).count());
  routes();
  try {
    listener_ = std::make_unique<HttpListener>(options_.host, options_.port, options_.limits,
                                               [this](httplib::Stream& c, bool last) { return serve_request(c, last); });
  } catch (const InputError& e) {
    throw InputError("--listen: " + std::string(e.what()));
  }
  port_ = listener_->port();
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

void PostServer::serve() { listener_->serve(); }

void PostServer::stop() {
  if (listener_) listener_->stop();
}

bool PostServer::serve_request(httplib::Stream& connection, bool last) {
  bool client_closes = false;
  const bool sent = router_->serve_request(connection, last, client_closes);
  return sent && !client_closes && !last;
}

void PostServer::enqueue(const std::string& run) {
  {
    std::lock_guard lock(queue_mutex_);
    if (!queued_.insert(run).second) return;  // queued already: one processing covers both
    queue_.push_back(run);
  }
  queue_cv_.notify_one();
}

void PostServer::ensure_scheduled(const std::string& run) {
  {
    std::lock_guard lock(queue_mutex_);
    if (in_hand_ == run || queued_.count(run)) return;
  }
  enqueue(run);
}

void PostServer::worker_loop() {
  for (;;) {
    std::string run;
    {
      std::unique_lock lock(queue_mutex_);
      if (!in_hand_.empty()) in_hand_.clear();
      queue_cv_.wait(lock, [this] { return stopping_ || !queue_.empty(); });
      if (stopping_) return;
      run = queue_.front();
      queue_.pop_front();
      queued_.erase(run);
      in_hand_ = run;
    }
    process(run);
  }
}

void PostServer::process(const std::string& run) {
  // Every way out of here records the outcome: results, or `failed` with the
  // reason, whether the units, the post-processing or the store failed.
  int units_in = 0;
  std::string failure;
  try {
    const auto uploads = store_.uploads(run);
    units_in = static_cast<int>(uploads.size());
    std::vector<UnitData> units;
    for (const auto& [unit, f] : uploads) units.push_back(parse_upload(f, unit));
    const auto post = post_process(units);
    auto files = post.files;
    files["dashboard.json"] = dashboard_json(run, units, &post).dump() + "\n";
    if (store_.finish_processing(run, units_in, files, true, "processed " + std::to_string(units.size()) + " unit(s)"))
      enqueue(run);
    return;
  } catch (const std::exception& e) {
    failure = e.what();
  }
  try {
    if (store_.finish_processing(run, units_in, {}, false, failure)) enqueue(run);
  } catch (const std::exception& e) {
    // The database itself cannot be written: the run stays `processing` on
    // disk, and POST .../process (ensure_scheduled) or a restart retries it.
    std::cerr << "semta serve: run " << run << ": processing failed (" << failure
              << ") and the failure could not be recorded: " << e.what() << "\n";
  }
}

void PostServer::routes() {
  auto& s = *router_;
  const auto authorized = [this](const httplib::Request& req, httplib::Response& res) {
    if (!options_.token) return true;
    const auto credentials = bearer_credentials(req.get_header_value("Authorization"));
    if (credentials && same_token(*credentials, *options_.token)) return true;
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
    try {
      const auto files = upload_parts(req);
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
      // Already `processing`: queued, in hand, or cut off by a failure that
      // could not be recorded; only the last needs queueing again.
      if (store_.request_processing(name)) enqueue(name);
      else ensure_scheduled(name);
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
