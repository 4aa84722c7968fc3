// `semta serve` against a hostile user, on 127.0.0.1 and [::1]: one server
// per port and per --data directory, --data that cannot hold a database,
// slow clients that would hold every request thread, uploads the
// post-processing cannot use, a failure while processing, the Bearer scheme
// in any case, and a token file others can read.
#include <gtest/gtest.h>
#include <arpa/inet.h>
#include <netinet/in.h>
#include <poll.h>
#include <sys/socket.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <fstream>
#include <memory>
#include <sstream>
#include <thread>

#include "support/cli.hpp"
#include "support/http.hpp"
#include "support/server_process.hpp"
#include "support/server_uploads.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;
using nlohmann::json;

void write(const fs::path& p, const std::string& s) {
  std::ofstream out(p);
  out << s;
}

int status_of(const httplib::Result& r) { return r ? r->status : -1; }

// `semta serve ...` that must refuse to start: `timeout` ends one that does
// start (exit 124), which fails the test that expects 2.
test::CliResult serve_refused(const std::string& args) { return test::run_cli("serve " + args, "timeout 20"); }

// One line, exit 2, naming what it must name.
void expect_one_line_exit_2(const test::CliResult& r, const std::vector<std::string>& names) {
  EXPECT_EQ(r.status, 2) << r.err;
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  for (const auto& n : names) EXPECT_NE(r.err.find(n), std::string::npos) << "missing '" << n << "' in: " << r.err;
}

// The cell of a CSV table (row 0: the first data row), replaced.
std::string with_value(const std::string& csv, std::size_t row, const std::string& column, const std::string& value) {
  std::istringstream in(csv);
  std::vector<std::string> lines;
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  const auto split = [](const std::string& l) {
    std::vector<std::string> cells;
    std::stringstream ss(l);
    for (std::string c; std::getline(ss, c, ',');) cells.push_back(c);
    return cells;
  };
  std::size_t header = 0;
  while (lines.at(header).empty() || lines[header][0] == '#') ++header;
  const auto names = split(lines[header]);
  const auto at = static_cast<std::size_t>(std::find(names.begin(), names.end(), column) - names.begin());
  auto cells = split(lines.at(header + 1 + row));
  cells.at(at) = value;
  std::string joined;
  for (const auto& c : cells) joined += (joined.empty() ? "" : ",") + c;
  lines[header + 1 + row] = joined;
  std::string out;
  for (const auto& l : lines) out += l + "\n";
  return out;
}

// A TCP connection to the server that sends exactly what it is told, and
// sees whether the server answered or closed.
class Socket {
 public:
  // IPv4 loopback, or IPv6 ::1 with `ipv6`.
  Socket(int port, bool ipv6 = false) {
    fd_ = ::socket(ipv6 ? AF_INET6 : AF_INET, SOCK_STREAM | SOCK_CLOEXEC, 0);
    if (fd_ < 0) return;
    if (ipv6) {
      sockaddr_in6 a{};
      a.sin6_family = AF_INET6;
      a.sin6_port = htons(static_cast<std::uint16_t>(port));
      a.sin6_addr = in6addr_loopback;
      ok_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    } else {
      sockaddr_in a{};
      a.sin_family = AF_INET;
      a.sin_port = htons(static_cast<std::uint16_t>(port));
      a.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
      ok_ = ::connect(fd_, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    }
  }
  ~Socket() {
    if (fd_ >= 0) ::close(fd_);
  }
  Socket(const Socket&) = delete;
  Socket& operator=(const Socket&) = delete;
  bool ok() const { return ok_; }
  void send(const std::string& s) { (void)::send(fd_, s.data(), s.size(), MSG_NOSIGNAL); }

  struct Outcome {
    bool closed = false;  // end of stream or reset
    std::string bytes;    // what the server sent
  };
  // Waits up to `ms` for the server to send or close.
  Outcome wait_for_server(int ms) {
    Outcome o;
    pollfd p{fd_, POLLIN, 0};
    if (::poll(&p, 1, ms) <= 0) return o;
    for (int guard = 0; guard < 1000; ++guard) {
      char buf[4096];
      const auto n = ::recv(fd_, buf, sizeof buf, MSG_DONTWAIT);
      if (n > 0) {
        o.bytes.append(buf, static_cast<std::size_t>(n));
        continue;
      }
      o.closed = n == 0 || (errno != EAGAIN && errno != EWOULDBLOCK);
      if (!o.closed && o.bytes.empty() && ::poll(&p, 1, ms) > 0) continue;
      break;
    }
    return o;
  }
  // Everything until the server closes (guard: 10 s without a byte).
  std::string response() {
    std::string all;
    for (int guard = 0; guard < 1000; ++guard) {
      auto o = wait_for_server(10000);
      all += o.bytes;
      if (o.closed || o.bytes.empty()) break;
    }
    return all;
  }

 private:
  int fd_ = -1;
  bool ok_ = false;
};

// ---- one server per port and per data directory ---------------------------

TEST(SystemServerHardening, ASecondServerOnTheSamePortOrDataDirectoryStopsAtStart) {
  const auto data = test::fresh_temp_dir("serve-twice");
  test::ServerProcess first(data / "a");
  const std::string port = std::to_string(first.port());
  // Another directory, the same port: without a check it would listen beside the first.
  expect_one_line_exit_2(serve_refused("--listen 127.0.0.1:" + port + " --data " + (data / "b").string()),
                         {"--listen", "cannot bind", "127.0.0.1:" + port});
  // The same directory, another port: two servers would share one database.
  expect_one_line_exit_2(serve_refused("--listen 127.0.0.1:0 --data " + (data / "a").string()),
                         {"--data", (data / "a").string(), "another semta serve"});
  // The first is unaffected and the lock goes with it.
  httplib::Client cli(first.url());
  EXPECT_EQ(status_of(cli.Get("/api/health")), 200);
  EXPECT_EQ(first.stop(SIGTERM), 0);
  test::ServerProcess again(data / "a");
  httplib::Client cli2(again.url());
  EXPECT_EQ(status_of(cli2.Get("/api/health")), 200);
  fs::remove_all(data);
}

TEST(SystemServerHardening, DataThatCannotHoldADatabaseIsAUserError) {
  const auto dir = test::fresh_temp_dir("serve-data");
  write(dir / "file", "not a directory\n");
  for (const auto& bad : {(dir / "file").string(), (dir / "file" / "sub").string(), std::string("/proc"),
                          std::string("/proc/self/semta")})
    expect_one_line_exit_2(serve_refused("--listen 127.0.0.1:0 --data " + bad), {"--data " + bad});
  // A directory without write permission (root writes anyway: only as a user).
  if (::geteuid() != 0) {
    fs::create_directories(dir / "ro");
    fs::permissions(dir / "ro", fs::perms::owner_read | fs::perms::owner_exec);
    expect_one_line_exit_2(serve_refused("--listen 127.0.0.1:0 --data " + (dir / "ro").string()),
                           {"--data " + (dir / "ro").string(), "cannot write"});
    fs::permissions(dir / "ro", fs::perms::owner_all);
  }
  fs::remove_all(dir);
}

// ---- slow clients -----------------------------------------------------------

// 64 connections that each send one header line every 2 s (4 times the
// request threads): a health request and an authenticated upload are still
// answered, each within a client timeout of 2 s (the behaviour bound of the
// acceptance: without it they wait for a thread that never frees).
TEST(SystemServerHardening, SixtyFourSlowClientsLockNobodyOut) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-slow");
  write(data / "token", "slow-tok\n");
  ::chmod((data / "token").c_str(), 0600);
  test::ServerProcess srv(data / "db", {"--token-file", (data / "token").string()});
  std::vector<std::unique_ptr<Socket>> slow;
  for (int i = 0; i < 64; ++i) {
    slow.push_back(std::make_unique<Socket>(srv.port()));
    ASSERT_TRUE(slow.back()->ok());
    slow.back()->send("GET /api/health HTTP/1.1\r\nHost: slow\r\n");
  }
  std::atomic<bool> done{false};
  std::thread trickle([&] {
    for (int k = 0; k < 60 && !done; ++k) {  // bounded: 60 lines at most
      for (auto& c : slow) c->send("X-Slow-" + std::to_string(k) + ": still coming\r\n");
      for (int t = 0; t < 20 && !done; ++t) std::this_thread::sleep_for(std::chrono::milliseconds(100));
    }
  });
  std::this_thread::sleep_for(std::chrono::milliseconds(500));  // let every slow one be accepted first

  httplib::Client cli(srv.url());
  cli.set_connection_timeout(2);
  cli.set_read_timeout(2);
  cli.set_write_timeout(2);
  const auto health = cli.Get("/api/health");
  EXPECT_EQ(status_of(health), 200) << (health ? health->body : httplib::to_string(health.error()));
  const auto up = test::upload(cli, "slow", 0, s.units.at(0), "slow-tok");
  EXPECT_EQ(status_of(up), 201) << (up ? up->body : httplib::to_string(up.error()));
  EXPECT_EQ(status_of(cli.Get("/api/runs/slow")), 200);
  done = true;
  trickle.join();
  fs::remove_all(data);
}

// Headers that trickle in forever are cut off: 408, and the connection closed,
// before 40 lines a second apart are out (the server allows 10 s).
TEST(SystemServerHardening, HeadersThatNeverEndAreCutOff) {
  const auto data = test::fresh_temp_dir("serve-trickle");
  test::ServerProcess srv(data / "db");
  Socket c(srv.port());
  ASSERT_TRUE(c.ok());
  c.send("GET /api/health HTTP/1.1\r\nHost: slow\r\n");
  Socket::Outcome o;
  for (int k = 0; k < 40 && !o.closed && o.bytes.empty(); ++k) {
    c.send("X-Slow-" + std::to_string(k) + ": still coming\r\n");
    o = c.wait_for_server(1000);
  }
  EXPECT_TRUE(o.closed || !o.bytes.empty()) << "still open after 40 header lines";
  EXPECT_EQ(o.bytes.rfind("HTTP/1.1 408", 0), 0u) << o.bytes;
  httplib::Client cli(srv.url());
  EXPECT_EQ(status_of(cli.Get("/api/health")), 200);
  fs::remove_all(data);
}

// One address holds at most 128 connections: the 129th closes the one that has
// waited longest for its headers (here a trickling one, which without the cap
// would hold its thread for ever), with no answer (it was not timed out); the
// newest connections still get their answers.
TEST(SystemServerHardening, OneClientAddressCannotHoldUnboundedConnections) {
  const auto data = test::fresh_temp_dir("serve-many");
  test::ServerProcess srv(data / "db");
  Socket oldest(srv.port());
  ASSERT_TRUE(oldest.ok());
  oldest.send("GET /api/health HTTP/1.1\r\nHost: slow\r\n");
  std::this_thread::sleep_for(std::chrono::milliseconds(200));  // accepted before the others
  std::vector<std::unique_ptr<Socket>> others;
  for (int i = 0; i < 128; ++i) {
    others.push_back(std::make_unique<Socket>(srv.port()));
    ASSERT_TRUE(others.back()->ok());
    others.back()->send("GET /api/health HTTP/1.1\r\n");
  }
  Socket::Outcome o;
  for (int k = 0; k < 6 && !o.closed && o.bytes.empty(); ++k) {  // 6 lines: well inside the 10 s header deadline
    oldest.send("X-Slow-" + std::to_string(k) + ": still coming\r\n");
    o = oldest.wait_for_server(1000);
  }
  EXPECT_TRUE(o.closed) << "the oldest waiting connection of the address was not closed";
  EXPECT_TRUE(o.bytes.empty()) << o.bytes;
  others.back()->send("Host: last\r\nConnection: close\r\n\r\n");
  EXPECT_EQ(others.back()->response().rfind("HTTP/1.1 200", 0), 0u);
  fs::remove_all(data);
}

// ---- uploads ----------------------------------------------------------------

// Uploads that are well-formed CSV but that the post-processing cannot use
// (each one used to be stored with 201 and then fail the run): 400 naming the
// part, row and column. The unchanged upload is then taken, and processed.
TEST(SystemServerHardening, UploadsThePostProcessingCannotUseAreRefusedByPartRowAndColumn) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-shapes");
  test::ServerProcess srv(data / "db");
  httplib::Client cli(srv.url());
  struct Case {
    std::string part, column, value, expected;
  };
  const std::vector<Case> cases = {
      {"measurements.csv", "range_var_m2", "0", "measurements.csv: row 1, column range_var_m2"},
      {"measurements.csv", "angle_var_rad2", "0", "measurements.csv: row 1, column angle_var_rad2"},
      {"measurements.csv", "range_m", "1e308", "measurements.csv: row 1, column range_m"},
      {"measurements.csv", "radial_velocity_mps", "1e300", "measurements.csv: row 1, column radial_velocity_mps"},
      {"measurements.csv", "angle_rad", "2", "measurements.csv: row 1, column angle_rad"},
      {"measurements.csv", "time_s", "1e300", "measurements.csv: row 1, column time_s"},
      {"frames.csv", "time_s", "1e300", "frames.csv: row 1, column time_s"},
      {"truth.csv", "x_m", "1e300", "truth.csv: row 1, column x_m"},
      {"truth.csv", "time_s", "1e300", "truth.csv: row 1, column time_s"},
      {"tracks.csv", "var_x", "0", "tracks.csv: row 1, column var_x"},
      {"tracks.csv", "time_s", "1e300", "tracks.csv: row 1, column time_s"},
  };
  for (const auto& c : cases) {
    auto files = s.units.at(0);
    files[c.part] = with_value(files.at(c.part), 0, c.column, c.value);
    const auto r = test::upload(cli, "shapes", 0, files);
    EXPECT_EQ(status_of(r), 400) << c.part << " " << c.column << " = " << c.value;
    if (r) EXPECT_NE(r->body.find(c.expected), std::string::npos) << r->body;
  }
  // One frame too few for the scene.
  auto short_frames = s.units.at(0);
  auto& f = short_frames["frames.csv"];
  f.erase(f.rfind('\n', f.size() - 2) + 1);
  const auto r = test::upload(cli, "shapes", 0, short_frames);
  EXPECT_EQ(status_of(r), 400);
  if (r) EXPECT_NE(r->body.find("frames.csv"), std::string::npos) << r->body;
  EXPECT_EQ(test::get_json(cli, "/api/runs/shapes"), nullptr);  // nothing of them was stored

  for (int u = 0; u < 3; ++u) EXPECT_EQ(status_of(test::upload(cli, "shapes", u, s.units.at(u))), 201);
  EXPECT_EQ(test::wait_for_status(cli, "shapes", "processed")["status"], "processed");
  fs::remove_all(data);
}

// Units of two scenes in one run, and a run created for another number of
// units than the scene has: 409, and the run keeps only what fits.
TEST(SystemServerHardening, UnitsOfAnotherSceneOrCountAreConflicts) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-mixed");
  test::ServerProcess srv(data / "db");
  httplib::Client cli(srv.url());
  ASSERT_EQ(status_of(test::upload(cli, "mixed", 0, s.units.at(0))), 201);
  // Another scene, in a key none of unit 1's own tables depends on (the run's output name).
  auto other_scene = s.units.at(1);
  auto& toml = other_scene["scenario.toml"];
  const std::string name = "filename = \"spooled\"";
  const auto at = toml.find(name);
  ASSERT_NE(at, std::string::npos);
  toml.replace(at, name.size(), "filename = \"another\"");
  auto r = test::upload(cli, "mixed", 1, other_scene);
  EXPECT_EQ(status_of(r), 409) << (r ? r->body : "");
  if (r) EXPECT_NE(r->body.find("scenario.toml differs from unit 0"), std::string::npos) << r->body;
  EXPECT_EQ(test::get_json(cli, "/api/runs/mixed")["received_units"], 1);

  httplib::Headers none;
  ASSERT_EQ(status_of(cli.Post("/api/runs", none, R"({"name": "count", "expected_units": 2})", "application/json")),
            201);
  r = test::upload(cli, "count", 0, s.units.at(0));
  EXPECT_EQ(status_of(r), 409) << (r ? r->body : "");
  if (r) EXPECT_NE(r->body.find("num_receivers"), std::string::npos) << r->body;
  fs::remove_all(data);
}

// ---- a failure while processing ----------------------------------------------

// The store cannot write the results (blobs/tmp is made a file: the same
// failure as a full disk, for root too): the run ends `failed` with the
// reason, not stuck in `processing`; once the store can write again, a
// retry processes it, and a failed run takes a corrected unit in place of
// the one it had. No restart in between.
TEST(SystemServerHardening, AFailureWhileProcessingEndsInFailedAndARetryWorks) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-fail");
  test::ServerProcess srv(data / "db");
  httplib::Client cli(srv.url());
  for (const std::string run : {"retried", "corrected"})
    for (int u : {0, 2}) ASSERT_EQ(status_of(test::upload(cli, run, u, s.units.at(u))), 201);
  const auto tmp = data / "db" / "blobs" / "tmp";
  fs::remove_all(tmp);
  write(tmp, "in the way\n");
  for (const std::string run : {"retried", "corrected"}) {
    EXPECT_EQ(status_of(cli.Post("/api/runs/" + run + "/process")), 202);
    const auto failed = test::wait_for_status(cli, run, "failed");
    ASSERT_EQ(failed["status"], "failed") << failed.dump();
    EXPECT_NE(failed["message"].get<std::string>().find("cannot write"), std::string::npos) << failed.dump();
  }
  fs::remove(tmp);
  fs::create_directories(tmp);

  // Asked again, once the store can write.
  EXPECT_EQ(status_of(cli.Post("/api/runs/retried/process")), 202);
  auto run = test::wait_for_status(cli, "retried", "processed");
  EXPECT_EQ(run["status"], "processed") << run.dump();
  EXPECT_EQ(run["units_processed"], 2);

  // A unit of the failed run sends corrected files: they replace its stored
  // ones, and the run completes with the last unit.
  auto corrected = s.units.at(0);
  corrected["truth.csv"] += "# sent again, corrected\n";
  const auto r = test::upload(cli, "corrected", 0, corrected);
  EXPECT_EQ(status_of(r), 201) << (r ? r->body : "");
  EXPECT_EQ(test::get_json(cli, "/api/runs/corrected")["units"][0]["digest"], server::upload_digest(corrected));
  ASSERT_EQ(status_of(test::upload(cli, "corrected", 1, s.units.at(1))), 201);
  run = test::wait_for_status(cli, "corrected", "processed");
  EXPECT_EQ(run["status"], "processed") << run.dump();
  EXPECT_EQ(run["units_processed"], 3);
  fs::remove_all(data);
}

// ---- what the field's servers do ---------------------------------------------

// RFC 7235: "bearer", "BEARER" and more than one space are the Bearer scheme.
TEST(SystemServerHardening, TheBearerSchemeIsCaseInsensitive) {
  const auto data = test::fresh_temp_dir("serve-bearer");
  write(data / "token", "case-tok\n");
  ::chmod((data / "token").c_str(), 0600);
  test::ServerProcess srv(data / "db", {"--token-file", (data / "token").string()});
  httplib::Client cli(srv.url());
  const auto create = [&](const std::string& authorization, const std::string& name) {
    httplib::Headers h{{"Authorization", authorization}};
    return status_of(cli.Post("/api/runs", h, R"({"name": ")" + name + R"(", "expected_units": 3})", "application/json"));
  };
  EXPECT_EQ(create("bearer case-tok", "a"), 201);
  EXPECT_EQ(create("BEARER case-tok", "b"), 201);
  EXPECT_EQ(create("Bearer   case-tok", "c"), 201);
  EXPECT_EQ(create("Basic case-tok", "d"), 401);
  EXPECT_EQ(create("bearer wrong", "e"), 401);
  EXPECT_EQ(create("bearercase-tok", "f"), 401);
  fs::remove_all(data);
}

TEST(SystemServerHardening, ATokenFileOthersCanReadIsWarnedAbout) {
  const auto data = test::fresh_temp_dir("serve-perm");
  write(data / "token", "tok\n");
  ::chmod((data / "token").c_str(), 0644);
  // `timeout` stops the server once it has started (exit 124): what it printed is the test.
  auto r = test::run_cli("serve --listen 127.0.0.1:0 --data " + (data / "a").string() + " --token-file " +
                             (data / "token").string(),
                         "timeout 3");
  EXPECT_EQ(r.status, 124) << r.err;
  EXPECT_NE(r.err.find("warning: --token-file " + (data / "token").string() + " is readable by other users"),
            std::string::npos)
      << r.err;
  ::chmod((data / "token").c_str(), 0600);
  r = test::run_cli("serve --listen 127.0.0.1:0 --data " + (data / "b").string() + " --token-file " +
                        (data / "token").string(),
                    "timeout 3");
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  fs::remove_all(data);
}

// `semta serve --listen LISTEN --data DIR` (any address form), stopped with
// SIGTERM at the end; its first line says where it listens.
class ServeListening {
 public:
  ServeListening(const std::string& listen, const fs::path& data) {
    int fd[2];
    if (::pipe(fd) != 0) return;
    pid_ = ::fork();
    if (pid_ == 0) {
      ::dup2(fd[1], STDOUT_FILENO);
      ::dup2(fd[1], STDERR_FILENO);
      ::close(fd[0]);
      ::close(fd[1]);
      std::vector<std::string> args = {test::kSemtaBinary, "serve", "--listen", listen, "--data", data.string()};
      std::vector<char*> argv;
      for (auto& a : args) argv.push_back(a.data());
      argv.push_back(nullptr);
      ::execv(test::kSemtaBinary, argv.data());
      ::_exit(127);
    }
    ::close(fd[1]);
    FILE* f = ::fdopen(fd[0], "r");
    char line[512] = {0};
    if (f && std::fgets(line, sizeof line, f)) first_line_ = line;
    if (f) std::fclose(f);
  }
  ~ServeListening() {
    if (pid_ <= 0) return;
    ::kill(pid_, SIGTERM);
    int raw = 0;
    ::waitpid(pid_, &raw, 0);
  }
  ServeListening(const ServeListening&) = delete;
  ServeListening& operator=(const ServeListening&) = delete;
  const std::string& first_line() const { return first_line_; }

 private:
  pid_t pid_ = -1;
  std::string first_line_;
};

// [::1]:PORT binds (where the machine has IPv6 loopback) and answers there.
TEST(SystemServerHardening, IPv6LoopbackInBracketsBinds) {
  {
    const int probe = ::socket(AF_INET6, SOCK_STREAM, 0);
    sockaddr_in6 a{};
    a.sin6_family = AF_INET6;
    a.sin6_addr = in6addr_loopback;
    const bool has_v6 = probe >= 0 && ::bind(probe, reinterpret_cast<sockaddr*>(&a), sizeof a) == 0;
    if (probe >= 0) ::close(probe);
    if (!has_v6) GTEST_SKIP() << "no IPv6 loopback on this machine";
  }
  const auto data = test::fresh_temp_dir("serve-v6");
  ServeListening srv("[::1]:0", data / "db");
  const auto& line = srv.first_line();
  const auto at = line.find("http://[::1]:");
  ASSERT_NE(at, std::string::npos) << line;
  const int port = std::atoi(line.c_str() + at + 13);
  Socket c(port, true);
  ASSERT_TRUE(c.ok());
  c.send("GET /api/health HTTP/1.1\r\nHost: v6\r\nConnection: close\r\n\r\n");
  const auto answer = c.response();
  EXPECT_EQ(answer.rfind("HTTP/1.1 200", 0), 0u) << answer;
  // An IPv6 address without brackets is ambiguous with the port: named, exit 2.
  expect_one_line_exit_2(serve_refused("--listen ::1:0 --data " + (data / "other").string()),
                         {"--listen ::1:0", "brackets"});
  fs::remove_all(data);
}

}  // namespace
