// `semta serve` with `semta run --post` and `semta post`, as a user runs
// them, on 127.0.0.1: post-processing with the engine's code, the spool, the
// dashboard in a real browser, bad requests, and a SIGKILL during uploads.
#include <gtest/gtest.h>

#include <atomic>
#include <fstream>
#include <mutex>
#include <set>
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

// `semta run --post` to a server that is down leaves every unit in the
// spool; `semta post` sends them later; a second `semta post` sends nothing
// (nothing twice); the result is what `semta run` itself computed.
TEST(SystemServer, SpoolThenPostGivesTheRunsOwnTracks) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  EXPECT_NE(s.cli.err.find("not delivered"), std::string::npos) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-spool");
  // A copy, so the shared spooled run stays as it was for the other tests.
  const auto copy = data / "copy" / "spooled";
  fs::create_directories(copy.parent_path());
  fs::copy(s.run_dir, copy, fs::copy_options::recursive);
  test::ServerProcess srv(data / "db");
  const auto sent = test::run_cli("post " + copy.string() + " " + srv.url());
  ASSERT_EQ(sent.status, 0) << sent.err;
  EXPECT_NE(sent.out.find("3 delivered, 0 kept"), std::string::npos) << sent.out;
  EXPECT_TRUE(server::Spool(copy).pending().empty());
  EXPECT_EQ(test::run_cli("post " + copy.string() + " " + srv.url()).out.find("nothing to send") != std::string::npos,
            true);

  httplib::Client cli(srv.url());
  const auto run = test::wait_for_status(cli, s.run, "processed");
  ASSERT_EQ(run["status"], "processed") << run.dump();
  EXPECT_EQ(run["times_processed"], 1);
  // The server's forward pass and bidirectional pass equal semta run's, byte for byte.
  auto tracks = cli.Get("/api/runs/" + s.run + "/results/tracks.csv");
  ASSERT_TRUE(tracks && tracks->status == 200);
  EXPECT_EQ(tracks->body, test::read_text(s.run_dir / "tracks.csv"));
  auto smoothed = cli.Get("/api/runs/" + s.run + "/results/tracks_smoothed.csv");
  ASSERT_TRUE(smoothed && smoothed->status == 200);
  EXPECT_EQ(smoothed->body, test::read_text(s.run_dir / "tracks_smoothed.csv"));
  // Its errors are semta run's errors (metrics/ on the same inputs).
  const auto m = json::parse(cli.Get("/api/runs/" + s.run + "/results/metrics.json")->body);
  const auto local = json::parse(test::read_text(s.run_dir / "metrics.json"));
  ASSERT_EQ(m["units"].size(), 3u);
  for (int u = 0; u < 3; ++u) {
    EXPECT_TRUE(m["units"][u]["reproduces_unit_tracks"].get<bool>());
    EXPECT_EQ(m["units"][u]["errors"]["track"], local["units"][u]["errors"]["track"]);
    EXPECT_EQ(m["units"][u]["errors"]["track_smoothed"], local["units"][u]["errors"]["track_smoothed"]);
  }
  // The multistatic fusion and tracking of the server equal semta run's.
  auto multi = cli.Get("/api/runs/" + s.run + "/results/tracks_multi.csv");
  ASSERT_TRUE(multi && multi->status == 200);
  ASSERT_TRUE(fs::exists(s.run_dir / "tracks_multi.csv"));
  EXPECT_EQ(multi->body, test::read_text(s.run_dir / "tracks_multi.csv"));
  ASSERT_TRUE(m["multistatic"].is_object()) << m.dump();
  EXPECT_EQ(m["multistatic"], local["multistatic"]);
  auto errors = cli.Get("/api/runs/" + s.run + "/results/errors.csv");
  ASSERT_TRUE(errors && errors->status == 200);
  EXPECT_EQ(errors->body.rfind("series,unit,frame,time_s,position_error_m\n", 0), 0u);
  EXPECT_NE(errors->body.find("\nmultistatic,-1,"), std::string::npos);
  fs::remove_all(data);
}

// Live: each unit is sent when it finishes, with the token; the earlier
// run's spool under the same --out goes first; the dashboard of the processed
// run, loaded in headless Chromium, has every plotted element.
TEST(SystemServer, RunPostLiveAndTheDashboardInABrowser) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-live");
  write(data / "token", "s3cret-token\n");
  test::ServerProcess srv(data / "db", {"--token-file", (data / "token").string()});
  const auto out = data / "runs";
  fs::create_directories(out);
  fs::copy(s.run_dir, out / "earlier", fs::copy_options::recursive);  // left unsent by an earlier run
  const auto r = test::run_cli("run --out " + out.string() +
                                   " --set multi.simulation_time=1 --set simulation.timestampfile=false"
                                   " --set simulation.filename=live --seed 4 --post " + srv.url(),
                               "SEMTA_POST_TOKEN=s3cret-token");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(server::Spool(out / "live").pending().empty()) << r.err;
  EXPECT_TRUE(server::Spool(out / "earlier").pending().empty()) << r.err;
  EXPECT_EQ(r.err.find("kept"), std::string::npos) << r.err;

  httplib::Client cli(srv.url());
  const auto runs = test::get_json(cli, "/api/runs")["runs"];
  ASSERT_EQ(runs.size(), 2u);
  std::string live;
  for (const auto& j : runs)
    if (j["name"].get<std::string>().rfind("live-", 0) == 0) live = j["name"];
  ASSERT_FALSE(live.empty());
  ASSERT_EQ(test::wait_for_status(cli, live, "processed")["status"], "processed");
  ASSERT_EQ(test::wait_for_status(cli, s.run, "processed")["status"], "processed");

  if (std::system("command -v chromium >/dev/null 2>&1") != 0) GTEST_SKIP() << "chromium missing (scripts/setup.sh)";
  const auto dom = data / "dom.html";
  const std::string page = srv.url() + "/#run=" + live;
  const std::string chromium = "chromium --headless --no-sandbox --disable-gpu --hide-scrollbars --window-size=1600,1500 "
                               "--virtual-time-budget=10000 ";
  ASSERT_EQ(std::system((chromium + "--dump-dom '" + page + "' >" + dom.string() + " 2>/dev/null").c_str()), 0);
  const auto html = test::read_text(dom);
  EXPECT_NE(html.find("data-rendered=\"" + live + ":processed\""), std::string::npos) << html.substr(0, 2000);
  // What Chart.js drew, per data set: the truth, the three units, and each unit's tracks.
  const auto points = [&](const std::string& id) {
    const auto at = html.find("id=\"" + id + "\"");
    const auto open = html.find("data-points=\"", at);
    if (at == std::string::npos || open == std::string::npos) return json(nullptr);
    const auto close = html.find('"', open + 13);
    std::string s = html.substr(open + 13, close - open - 13);
    for (std::size_t p; (p = s.find("&quot;")) != std::string::npos;) s.replace(p, 6, "\"");
    return json::parse(s);
  };
  const auto map = points("map"), tracks = points("tracks"), errors = points("errors");
  ASSERT_TRUE(map.is_object()) << html.substr(0, 3000);
  EXPECT_EQ(map["units"], 3);
  EXPECT_GT(map["truth"].get<int>(), 10);
  ASSERT_TRUE(tracks.is_object());
  ASSERT_TRUE(errors.is_object());
  for (int u = 0; u < 3; ++u) {
    const auto name = "unit " + std::to_string(u);
    EXPECT_GT(tracks[name + " track"].get<int>(), 0) << tracks.dump();
    EXPECT_GT(tracks[name + " bidirectional"].get<int>(), 0) << tracks.dump();
    EXPECT_GT(errors[name].get<int>(), 0) << errors.dump();
  }
  EXPECT_GT(tracks["multistatic"].get<int>(), 10) << tracks.dump();
  EXPECT_GT(errors["multistatic"].get<int>(), 0) << errors.dump();
  // The metrics table: a forward and a bidirectional row per unit, and the multistatic row.
  EXPECT_NE(html.find("<td class=\"l\">multistatic ("), std::string::npos);
  std::size_t rows = 0;
  for (std::size_t p = html.find("id=\"metrics\""); (p = html.find("<td class=\"l\">unit ", p + 1)) != std::string::npos;)
    ++rows;
  EXPECT_EQ(rows, 6u);
  const fs::path shot = fs::path(test::kSourceDir) / "build" / "dashboard.png";
  fs::create_directories(shot.parent_path());
  EXPECT_EQ(std::system((chromium + "--screenshot=" + shot.string() + " '" + page + "' >/dev/null 2>&1").c_str()), 0);
  EXPECT_GT(fs::file_size(shot), 10000u);
  fs::remove_all(data);
}

// A unit that has not arrived: the dashboard shows the units that did while
// the run is receiving; processing on request fuses those; the late unit,
// when it comes, makes the run complete and it is processed again with all.
TEST(SystemServer, PartialRunProcessesOnRequestAndAgainWhenTheLastUnitArrives) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-partial");
  test::ServerProcess srv(data / "db");
  httplib::Client cli(srv.url());
  for (int u : {0, 2}) ASSERT_EQ(test::upload(cli, "partial", u, s.units.at(u))->status, 201);
  auto run = test::get_json(cli, "/api/runs/partial");
  EXPECT_EQ(run["status"], "receiving");
  const auto live = test::get_json(cli, "/api/runs/partial/dashboard");
  ASSERT_EQ(live["units"].size(), 2u) << live.dump().substr(0, 500);
  EXPECT_EQ(live["units"][1]["unit"], 2);
  EXPECT_GT(live["units"][1]["tracks_sent"].size(), 0u);
  EXPECT_GT(live["truth"].size(), 0u);
  EXPECT_TRUE(live["metrics"].is_null());

  EXPECT_EQ(cli.Post("/api/runs/partial/process")->status, 202);
  run = test::wait_for_status(cli, "partial", "processed");
  ASSERT_EQ(run["status"], "processed") << run.dump();
  EXPECT_EQ(run["units_processed"], 2);
  auto m = json::parse(cli.Get("/api/runs/partial/results/metrics.json")->body);
  EXPECT_EQ(m["units_processed"], 2);
  ASSERT_TRUE(m["multistatic"].is_object());
  EXPECT_GT(m["multistatic"]["track"]["samples"].get<int>(), 0);

  ASSERT_EQ(test::upload(cli, "partial", 1, s.units.at(1))->status, 201);
  for (int i = 0; i < 1200; ++i) {  // hang guard
    run = test::get_json(cli, "/api/runs/partial");
    if (run["status"] == "processed" && run["units_processed"] == 3) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  EXPECT_EQ(run["units_processed"], 3) << run.dump();
  EXPECT_EQ(run["times_processed"], 2);
  m = json::parse(cli.Get("/api/runs/partial/results/metrics.json")->body);
  const auto local = json::parse(test::read_text(s.run_dir / "metrics.json"));
  EXPECT_EQ(m["multistatic"], local["multistatic"]);
  fs::remove_all(data);
}

// Every kind of bad request gets its status and a message, and the server
// goes on serving.
TEST(SystemServer, BadRequestsGetTheirStatusAndTheServerKeepsServing) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-bad");
  write(data / "token", "tok\n");
  test::ServerProcess srv(data / "db", {"--token-file", (data / "token").string(), "--max-body-mb", "1"});
  httplib::Client cli(srv.url());
  const auto& files = s.units.at(0);
  const auto status = [](const httplib::Result& r) { return r ? r->status : -1; };

  EXPECT_EQ(status(test::upload(cli, "bad", 0, files)), 401);           // no token
  EXPECT_EQ(status(test::upload(cli, "bad", 0, files, "tok2")), 401);   // wrong token
  EXPECT_EQ(status(cli.Get("/api/runs/bad/units/0")), 405);
  EXPECT_EQ(status(cli.Put("/api/runs", "{}", "application/json")), 405);
  EXPECT_EQ(status(cli.Delete("/")), 405);
  EXPECT_EQ(status(cli.Get("/api/nothing")), 404);

  httplib::Headers auth{{"Authorization", "Bearer tok"}};
  // Over the 1 MiB limit.
  EXPECT_EQ(status(cli.Post("/api/runs", auth, std::string(2 << 20, ' '), "application/json")), 413);
  // Truncated JSON, invalid UTF-8, a ../ name, a wrong count.
  auto r = cli.Post("/api/runs", auth, "{\"name\": \"x\", \"expected_", "application/json");
  EXPECT_EQ(status(r), 400);
  EXPECT_NE(r->body.find("not JSON"), std::string::npos) << r->body;
  EXPECT_EQ(status(cli.Post("/api/runs", auth, "{\"name\": \"\xff\xfe\", \"expected_units\": 3}", "application/json")),
            400);
  r = cli.Post("/api/runs", auth, R"({"name": "../../etc", "expected_units": 3})", "application/json");
  EXPECT_EQ(status(r), 400);
  EXPECT_NE(r->body.find("run name"), std::string::npos);
  EXPECT_EQ(status(cli.Post("/api/runs", auth, R"({"name": "ok", "expected_units": 0})", "application/json")), 400);
  // ../ in the URL and in a result name reaches no file.
  EXPECT_EQ(status(test::upload(cli, "..", 0, files, "tok")), 400);
  EXPECT_EQ(status(cli.Get("/api/runs/..%2F..%2Fetc/results/passwd")), 404);  // decoded, it matches no route
  EXPECT_EQ(status(cli.Get("/api/runs/ok/results/..%2Fsemta.db")), 404);
  // A multipart body cut off before its closing boundary, and not multipart at all.
  const std::string cut = "--XyZ\r\nContent-Disposition: form-data; name=\"truth.csv\"\r\n\r\nunit,frame\r\n0,";
  EXPECT_EQ(status(cli.Post("/api/runs/cut/units/0", auth, cut, "multipart/form-data; boundary=XyZ")), 400);
  r = cli.Post("/api/runs/cut/units/0", auth, "unit,frame\n", "text/csv");
  EXPECT_EQ(status(r), 400);
  EXPECT_NE(r->body.find("multipart/form-data"), std::string::npos);
  // A part missing, a part named ../x, a part that is not UTF-8: 400 naming it.
  auto missing = files;
  missing.erase("tracks.csv");
  r = test::upload(cli, "bad", 0, missing, "tok");
  EXPECT_EQ(status(r), 400);
  EXPECT_NE(r->body.find("tracks.csv is missing"), std::string::npos) << r->body;
  auto traversal = files;
  traversal["../x"] = "1";
  r = test::upload(cli, "bad", 0, traversal, "tok");
  EXPECT_EQ(status(r), 400);
  EXPECT_NE(r->body.find("unexpected part"), std::string::npos) << r->body;
  auto latin1 = files;
  latin1["frames.csv"] += "caf\xe9";
  r = test::upload(cli, "bad", 0, latin1, "tok");
  EXPECT_EQ(status(r), 400);
  EXPECT_NE(r->body.find("not valid UTF-8"), std::string::npos) << r->body;
  EXPECT_EQ(status(test::upload(cli, "bad", 7, files, "tok")), 400);  // unit not in the scene
  // A client that sends half a body and hangs up.
  {
    test::RawConnection raw(srv.port());
    ASSERT_TRUE(raw.ok());
    raw.send("POST /api/runs/half/units/0 HTTP/1.1\r\nHost: x\r\nAuthorization: Bearer tok\r\n"
             "Content-Type: multipart/form-data; boundary=B\r\nContent-Length: 100000\r\n\r\n--B\r\n");
  }
  // Still serving: a good upload is stored, once.
  EXPECT_EQ(status(test::upload(cli, s.run, 0, files, "tok")), 201);
  EXPECT_EQ(status(test::upload(cli, s.run, 0, files, "tok")), 200);
  auto other = files;
  other["truth.csv"] += "# sent again, changed\n";
  EXPECT_EQ(status(test::upload(cli, s.run, 0, other, "tok")), 409);  // other content for the same unit
  const auto runs = test::get_json(cli, "/api/runs")["runs"];
  ASSERT_EQ(runs.size(), 1u) << runs.dump();  // nothing of the bad requests was stored
  EXPECT_EQ(runs[0]["received_units"], 1);
  EXPECT_EQ(status(cli.Get("/api/health")), 200);
  fs::remove_all(data);
}

// SIGKILL while 8 clients upload: after a restart every upload that got a
// 2xx is there with its digest, a half-sent one is not, no temporary file is
// left, and the runs that were complete get processed.
TEST(SystemServer, KillDuringUploadsLosesNothingAcknowledged) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-kill");
  auto srv = std::make_unique<test::ServerProcess>(data / "db");
  const std::string url = srv->url();

  std::mutex mutex;
  std::map<std::string, std::set<int>> acknowledged;  // run -> units answered 2xx
  std::atomic<int> acks{0};
  std::atomic<bool> stop{false};
  std::vector<std::thread> clients;
  for (int c = 0; c < 8; ++c)
    clients.emplace_back([&, c] {
      httplib::Client cli(url);
      for (int k = 0; k < 200 && !stop; ++k) {
        const std::string run = "kill-" + std::to_string(c) + "-" + std::to_string(k);
        for (int u = 0; u < 3 && !stop; ++u) {
          auto r = test::upload(cli, run, u, s.units.at(u));
          if (r && r->status / 100 == 2) {
            std::lock_guard lock(mutex);
            acknowledged[run].insert(u);
            ++acks;
          }
        }
      }
    });
  {
    test::RawConnection half(srv->port());
    half.send("POST /api/runs/half/units/0 HTTP/1.1\r\nHost: x\r\nContent-Type: multipart/form-data; boundary=B\r\n"
              "Content-Length: 100000\r\n\r\n--B\r\nContent-Disposition: form-data; name=\"truth.csv\"\r\n\r\n1,2");
    while (acks < 60) std::this_thread::sleep_for(std::chrono::milliseconds(5));
    EXPECT_EQ(srv->stop(SIGKILL), 128 + SIGKILL);
  }
  stop = true;
  for (auto& t : clients) t.join();

  srv = std::make_unique<test::ServerProcess>(data / "db");
  httplib::Client cli(srv->url());
  EXPECT_TRUE(fs::is_empty(data / "db" / "blobs" / "tmp"));
  EXPECT_EQ(test::get_json(cli, "/api/runs/half"), nullptr);  // the half-sent upload is not there
  int complete = 0;
  for (const auto& [run, units] : acknowledged) {
    const auto j = test::get_json(cli, "/api/runs/" + run);
    ASSERT_TRUE(j.is_object()) << run;
    std::set<int> stored;
    for (const auto& u : j["units"]) {
      stored.insert(u["unit"].get<int>());
      EXPECT_EQ(u["digest"], server::upload_digest(s.units.at(u["unit"].get<int>())));
    }
    for (int u : units) EXPECT_TRUE(stored.count(u)) << run << " unit " << u << " was acknowledged but is gone";
    if (stored.size() == 3) {
      ++complete;
      const auto done = test::wait_for_status(cli, run, "processed");
      EXPECT_EQ(done["status"], "processed") << done.dump();
      EXPECT_EQ(done["times_processed"], 1) << done.dump();
    }
  }
  EXPECT_GE(acks.load(), 60);
  EXPECT_GE(complete, 10);
  fs::remove_all(data);
}

}  // namespace
