// 50 concurrent clients x 20 uploads each against one `semta serve` on
// 127.0.0.1: every upload stored once, every run processed once, no error
// response. Prints the request rate (a figure, not a pass/fail bound).
#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <iostream>
#include <thread>

#include "support/cli.hpp"
#include "support/http.hpp"
#include "support/server_process.hpp"
#include "support/server_uploads.hpp"

namespace {
using namespace semta;

TEST(SystemServerLoad, FiftyClientsTwentyUploadsEach) {
  const auto& s = test::spooled_run();
  ASSERT_EQ(s.units.size(), 3u) << s.cli.err;
  const auto data = test::fresh_temp_dir("serve-load");
  test::ServerProcess srv(data / "db");
  constexpr int kClients = 50, kRunsPerClient = 6;  // 6 runs x 3 units + 2 repeated uploads = 20 per client
  std::atomic<int> created{0}, repeated{0}, failed{0};
  std::vector<std::string> failures(kClients);
  const auto start = std::chrono::steady_clock::now();
  std::vector<std::thread> clients;
  for (int c = 0; c < kClients; ++c)
    clients.emplace_back([&, c] {
      httplib::Client cli(srv.url());
      cli.set_read_timeout(60);
      const auto send = [&](const std::string& run, int u) {
        auto r = test::upload(cli, run, u, s.units.at(u));
        if (r && r->status == 201) ++created;
        else if (r && r->status == 200) ++repeated;
        else {
          ++failed;
          failures[static_cast<std::size_t>(c)] = r ? std::to_string(r->status) + " " + r->body : "no answer: " + httplib::to_string(r.error()) + " (" + run + " unit " + std::to_string(u) + ")";
        }
      };
      for (int k = 0; k < kRunsPerClient; ++k)
        for (int u = 0; u < 3; ++u) send("load-" + std::to_string(c) + "-" + std::to_string(k), u);
      send("load-" + std::to_string(c) + "-0", 0);  // the same upload again: stored once
      send("load-" + std::to_string(c) + "-1", 2);
    });
  for (auto& t : clients) t.join();
  const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const int requests = kClients * (kRunsPerClient * 3 + 2);
  std::cout << "[ load     ] " << requests << " uploads of ~" << s.units.at(0).at("measurements.csv").size() / 1024
            << " KiB measurements from " << kClients << " clients in " << seconds << " s: " << requests / seconds
            << " requests/s\n";
  RecordProperty("requests_per_second", std::to_string(requests / seconds));
  EXPECT_EQ(failed.load(), 0);
  for (const auto& f : failures) EXPECT_TRUE(f.empty()) << f;
  EXPECT_EQ(created.load(), kClients * kRunsPerClient * 3);
  EXPECT_EQ(repeated.load(), kClients * 2);

  httplib::Client cli(srv.url());
  nlohmann::json runs;
  for (int i = 0; i < 1200; ++i) {  // hang guard, 120 s
    runs = test::get_json(cli, "/api/runs")["runs"];
    int done = 0;
    for (const auto& r : runs) done += r["status"] == "processed";
    if (done == kClients * kRunsPerClient) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(100));
  }
  ASSERT_EQ(runs.size(), static_cast<std::size_t>(kClients * kRunsPerClient));
  for (const auto& r : runs) {
    EXPECT_EQ(r["status"], "processed") << r.dump();
    EXPECT_EQ(r["times_processed"], 1) << r["name"];
    ASSERT_EQ(r["units"].size(), 3u) << r["name"];
    for (const auto& u : r["units"]) EXPECT_EQ(u["digest"], server::upload_digest(s.units.at(u["unit"].get<int>())));
  }
  // Identical content is one file: the 3 uploads' 6 parts, the results the
  // runs share (5 files), and one dashboard.json per run (it names the run).
  const auto health = test::get_json(cli, "/api/health");
  EXPECT_LE(health["blobs"].get<int>(), 3 * 6 + 5 + kClients * kRunsPerClient) << health.dump();
  std::filesystem::remove_all(data);
}

}  // namespace
