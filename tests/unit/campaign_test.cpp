// The campaign file, its points and tasks, shard slices, the record format
// and the summary statistics, without a device.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <set>

#include "campaign/campaign_file.hpp"
#include "campaign/runner.hpp"
#include "campaign/summary.hpp"
#include "campaign/trial_store.hpp"
#include "core/errors.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;
using namespace semta::campaign;

const char* kTwoAxes = R"(
[campaign]
trials = 3
seed = 9
set = ["multi.num_receivers=1"]
[[sweep]]
key = "target.rcs.ave_rcs"
values = [5.0, 10.0, 15.0]
[[sweep]]
key = "simulation.precision"
values = ["single", "double"]
[[fidelity]]
name = "a"
[[fidelity]]
name = "b"
set = ["target.rcs.n_sc=4"]
)";

TEST(UnitCampaign, PointsAreTheProductSweepMajorFidelityFastest) {
  const auto c = parse_campaign(kTwoAxes, "two.toml", ".");
  EXPECT_EQ(c.name, "two");
  const auto points = campaign_points(c);
  ASSERT_EQ(points.size(), 3u * 2 * 2);
  EXPECT_EQ(points[0].sweep_values, (std::vector<std::string>{"5.0", "\"single\""}));
  EXPECT_EQ(points[1].fidelity, "b");
  EXPECT_EQ(points[2].sweep_values, (std::vector<std::string>{"5.0", "\"double\""}));
  EXPECT_EQ(points[4].sweep_values[0], "10.0");
  EXPECT_EQ(points[11].sweep_values, (std::vector<std::string>{"15.0", "\"double\""}));
  EXPECT_EQ(points[11].fidelity, "b");
  // Base overrides first, then sweep values, then the fidelity's: the later wins.
  const auto& o = points[1].overrides;
  EXPECT_EQ(o[0], "multi.num_receivers=1");
  EXPECT_EQ(o[1], "target.rcs.ave_rcs=5.0");
  EXPECT_EQ(o[3], "target.rcs.n_sc=4");
  // Common random numbers: every point's trial t has the same seed and trial.
  const auto t0 = trial_overrides(c, points[0], 2), t7 = trial_overrides(c, points[7], 2);
  EXPECT_EQ(t0.back(), "simulation.trial=2");
  EXPECT_EQ(t7.back(), "simulation.trial=2");
  EXPECT_EQ(t0[t0.size() - 2], "simulation.seed=9");
  EXPECT_EQ(t7[t7.size() - 2], "simulation.seed=9");
}

TEST(UnitCampaign, ResolvedCampaignParsesBackToItself) {
  const auto c = parse_campaign(kTwoAxes, "two.toml", ".");
  const auto text = write_campaign_toml(c);
  const auto again = parse_campaign(text, "campaign.toml", ".");
  EXPECT_EQ(write_campaign_toml(again), text);
  EXPECT_EQ(campaign_points(again).size(), 12u);
}

TEST(UnitCampaign, BadCampaignFilesNameTheKey) {
  auto fails_with = [](const std::string& text, const std::string& expected) {
    try {
      parse_campaign(text, "bad.toml", ".");
      ADD_FAILURE() << "accepted: " << text;
    } catch (const ConfigError& e) {
      EXPECT_NE(std::string(e.what()).find(expected), std::string::npos) << e.what();
    }
  };
  fails_with("[campaign]\nseed = 1\n", "campaign.trials: required");
  fails_with("[campaign]\ntrials = 0\n", "campaign.trials: expected 1 to");
  fails_with("[campaign]\ntrials = 2\nsets = []\n", "campaign.sets: unknown key");
  fails_with("[campaign]\ntrials = 2\nset = [\"simulation.seed=3\"]\n", "belongs to the campaign");
  fails_with("[campaign]\ntrials = 2\n[[sweep]]\nkey = \"radar.prf\"\nvalues = []\n", "non-empty array");
  fails_with("[campaign]\ntrials = 2\n[[fidelity]]\nname = \"x\"\n[[fidelity]]\nname = \"x\"\n", "used twice");
  fails_with("[campaign]\ntrials = 2\nfft = \"fast\"\n", "campaign.fft");
  fails_with("[campaign]\ntrials = 2\nscene = \"no/such/file.toml\"\n", "no such scene file");
}

TEST(UnitCampaign, ShardsPartitionTheTasks) {
  for (int n : {1, 2, 3, 7}) {
    std::multiset<long long> all;
    for (int k = 1; k <= n; ++k)
      for (auto t : shard_tasks(20, Shard{k, n})) all.insert(t);
    ASSERT_EQ(all.size(), 20u) << n;
    long long expect = 0;
    for (auto t : all) EXPECT_EQ(t, expect++);
  }
  EXPECT_EQ(shard_tasks(10, Shard{2, 3}), (std::vector<long long>{1, 4, 7}));
  EXPECT_EQ(parse_shard("2/5").index, 2);
  EXPECT_THROW(parse_shard("0/3"), InputError);
  EXPECT_THROW(parse_shard("4/3"), InputError);
  EXPECT_THROW(parse_shard("1/3x"), InputError);
  EXPECT_THROW(parse_shard("3"), InputError);
}

TEST(UnitCampaign, CsvFieldsRoundTrip) {
  const std::vector<std::string> fields = {"plain", "", "with,comma", "with \"quote\"", "1.5e-07"};
  EXPECT_EQ(parse_csv_line(csv_line(fields)), fields);
}

TEST(UnitCampaign, StudentTQuantiles) {
  // Tabulated t_{0.975}: df 1 12.706, 10 2.228, 30 2.042; 60 2.000, 120 1.980 (Cornish-Fisher branch).
  EXPECT_NEAR(student_t_975(1), 12.706, 1e-3);
  EXPECT_NEAR(student_t_975(10), 2.228, 1e-3);
  EXPECT_NEAR(student_t_975(30), 2.042, 1e-3);
  EXPECT_NEAR(student_t_975(60), 2.000, 1e-3);
  EXPECT_NEAR(student_t_975(120), 1.980, 1e-3);
  EXPECT_NEAR(student_t_975(100000), 1.960, 1e-3);
}

TEST(UnitCampaign, SummaryHasMeanAndConfidenceIntervalPerPoint) {
  const auto dir = test::fresh_temp_dir("campaign-summary");
  const auto c = parse_campaign("[campaign]\ntrials = 4\n[[fidelity]]\nname = \"x\"\n[[fidelity]]\nname = \"y\"\n",
                                "s.toml", ".");
  const auto points = campaign_points(c);
  const TrialStore store(dir);
  store.create();
  // Point 0: errors 1, 2, 3, 4 -> mean 2.5, s = 1.2910, CI = 3.1824 * s / 2 = 2.0542.
  for (int t = 0; t < 8; ++t)
    store.write(t, {{"point", std::to_string(t / 4)}, {"fidelity", t < 4 ? "x" : "y"}, {"trial", std::to_string(t % 4)},
                    {"seed", "1"}, {"wall_s", std::to_string(0.5 * (t + 1))}, {"err_m", std::to_string(t % 4 + 1)},
                    {"gap", t == 5 ? "" : "1"}});
  EXPECT_EQ(store.done().size(), 8u);
  write_tables(dir, c, points, store, shard_tasks(8, Shard{}));
  std::ifstream in(dir / "summary.csv");
  std::string header, row0;
  std::getline(in, header);
  std::getline(in, row0);
  const auto h = parse_csv_line(header), r = parse_csv_line(row0);
  auto at = [&](const std::string& name) -> double {
    for (std::size_t i = 0; i < h.size(); ++i)
      if (h[i] == name) return std::stod(r[i]);
    ADD_FAILURE() << "no column " << name;
    return NAN;
  };
  EXPECT_DOUBLE_EQ(at("err_m_mean"), 2.5);
  EXPECT_NEAR(at("err_m_ci95"), 3.1824 * std::sqrt(5.0 / 3.0) / 2.0, 1e-4);
  EXPECT_DOUBLE_EQ(at("wall_s_median"), 1.25);  // of 0.5, 1.0, 1.5, 2.0
  EXPECT_DOUBLE_EQ(at("trials"), 4);
  std::string row1;
  std::getline(in, row1);
  const auto r1 = parse_csv_line(row1);
  for (std::size_t i = 0; i < h.size(); ++i)
    if (h[i] == "gap_n") EXPECT_EQ(r1[i], "3");  // the empty field is not a value
  std::filesystem::remove_all(dir);
}

}  // namespace
