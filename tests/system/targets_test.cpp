// Several targets from the command line, on the shipped scenes:
// scenarios/two_targets_crossing.toml (angles cross, ranges ~130 bins apart)
// and scenarios/formation.toml (one cell, then four range bins apart).
// truth.csv carries both targets; each target has an on-target measurement
// in at least 95% of the frames where its SNR exceeds 15 dB and the beam is
// on it; the formation's shared cell gives merged measurements and its
// resolved phase two measurements. The scenes are fixed (seed 1): the bounds
// are the acceptance figures, and a run meets them by a wide margin (see
// the numbers each failure prints).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

// A CSV file as columns of text.
struct Csv {
  std::vector<std::string> header;
  std::vector<std::vector<std::string>> rows;
  std::size_t col(const std::string& name) const {
    for (std::size_t i = 0; i < header.size(); ++i)
      if (header[i] == name) return i;
    throw std::runtime_error("no column " + name);
  }
  double num(std::size_t row, const std::string& name) const { return std::stod(rows[row][col(name)]); }
  const std::string& text(std::size_t row, const std::string& name) const { return rows[row][col(name)]; }
};

Csv read_csv(const fs::path& p) {
  Csv c;
  std::ifstream in(p);
  std::string line;
  bool first = true;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::stringstream ss(line);
    for (std::string cell; std::getline(ss, cell, ',');) cells.push_back(cell);
    if (first) c.header = cells, first = false;
    else c.rows.push_back(cells);
  }
  return c;
}

fs::path run_scene(const std::string& scene, const std::string& name, const std::string& extra = "") {
  const auto out = test::fresh_temp_dir("targets");
  const auto r = test::run_cli("run " + std::string(test::kSourceDir) + "/scenarios/" + scene + " --out " + out.string() +
                               " --set simulation.timestampfile=false --set simulation.filename=" + name + " " + extra);
  EXPECT_EQ(r.status, 0) << r.err;
  return out / name;
}

TEST(SystemTargets, CrossingSceneDetectsEachTargetInItsBeam) {
  const auto dir = run_scene("two_targets_crossing.toml", "crossing");
  const auto truth = read_csv(dir / "truth.csv");
  const auto errors = read_csv(dir / "errors.csv");
  const auto metrics = nlohmann::json::parse(test::read_text(dir / "metrics.json"));
  const double half_beam_deg = 12.8 / 2;  // [radar] beamwidth of the default radar; the beam is fixed at 0 deg
  std::set<std::string> names;
  std::map<std::string, std::set<int>> eligible;  // target -> frames with SNR > 15 dB and the beam on it
  double min_range_gap = 1e300;
  std::map<int, double> range_of_near;
  for (std::size_t i = 0; i < truth.rows.size(); ++i) {
    const auto& name = truth.text(i, "target");
    names.insert(name);
    const int frame = static_cast<int>(truth.num(i, "frame"));
    if (truth.num(i, "snr_db") > 15.0 && std::abs(truth.num(i, "angle_deg")) < half_beam_deg) eligible[name].insert(frame);
    if (name == "near") range_of_near[frame] = truth.num(i, "range_m");
    else min_range_gap = std::min(min_range_gap, std::abs(truth.num(i, "range_m") - range_of_near.at(frame)));
  }
  const int frames = metrics["frames_per_unit"].get<int>();
  ASSERT_EQ(names, (std::set<std::string>{"near", "far"}));
  ASSERT_EQ(truth.rows.size(), 2u * frames);
  const double range_bin = metrics["radar"]["range_bin_m"].get<double>();
  EXPECT_GT(min_range_gap, 10 * range_bin) << "the scene keeps the ranges more than 10 bins apart";
  // The angles cross: near goes from below far's angle to above it.
  std::map<std::string, std::vector<double>> angle;
  for (std::size_t i = 0; i < truth.rows.size(); ++i) angle[truth.text(i, "target")].push_back(truth.num(i, "angle_deg"));
  EXPECT_LT(angle["near"].front(), angle["far"].front());
  EXPECT_GT(angle["near"].back(), angle["far"].back());

  std::map<std::string, std::set<int>> detected;
  for (std::size_t i = 0; i < errors.rows.size(); ++i)
    if (errors.text(i, "source") == "measurement" && errors.text(i, "on_target") == "1")
      detected[errors.text(i, "target")].insert(static_cast<int>(errors.num(i, "frame")));
  for (const auto& name : names) {
    ASSERT_GT(eligible[name].size(), 0.9 * frames) << name;
    int hit = 0;
    for (int f : eligible[name]) hit += detected[name].count(f) ? 1 : 0;
    const double rate = static_cast<double>(hit) / eligible[name].size();
    EXPECT_GE(rate, 0.95) << name << ": " << hit << " of " << eligible[name].size() << " frames";
    std::cout << "[ crossing ] " << name << ": on-target measurement in " << hit << " of " << eligible[name].size()
              << " frames with SNR > 15 dB and the beam on it (" << 100 * rate << "%)\n";
  }
  // metrics.json reports both targets.
  const auto& targets = metrics["units"][0]["errors"]["targets"];
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0]["target"], "near");
  EXPECT_EQ(targets[1]["target"], "far");
  EXPECT_EQ(targets[0]["detection"]["merged_measurements"].get<int>(), 0);
}

TEST(SystemTargets, FormationMergesInOneCellAndResolvesInRange) {
  const auto dir = run_scene("formation.toml", "formation");
  const auto truth = read_csv(dir / "truth.csv");
  const auto errors = read_csv(dir / "errors.csv");
  const auto metrics = nlohmann::json::parse(test::read_text(dir / "metrics.json"));
  const double range_bin = metrics["radar"]["range_bin_m"].get<double>();
  std::map<int, std::map<std::string, double>> range;  // frame -> target -> range
  for (std::size_t i = 0; i < truth.rows.size(); ++i)
    range[static_cast<int>(truth.num(i, "frame"))][truth.text(i, "target")] = truth.num(i, "range_m");
  std::set<int> shared, apart;
  for (const auto& [f, r] : range) {
    const double gap = std::abs(r.at("wing") - r.at("lead"));
    if (gap < 1.0 * range_bin) shared.insert(f);
    if (gap >= 3.0 * range_bin) apart.insert(f);
  }
  ASSERT_GT(shared.size(), 20u);
  ASSERT_GT(apart.size(), 20u);
  // Per frame, the targets the on-target measurements are scored against.
  std::map<int, std::multiset<std::string>> scored;
  for (std::size_t i = 0; i < errors.rows.size(); ++i)
    if (errors.text(i, "source") == "measurement" && errors.text(i, "on_target") == "1")
      scored[static_cast<int>(errors.num(i, "frame"))].insert(errors.text(i, "target"));
  int one_in_shared = 0, two_apart = 0;
  for (int f : shared) one_in_shared += scored[f].size() == 1;
  for (int f : apart) two_apart += scored[f].count("lead") >= 1 && scored[f].count("wing") >= 1;
  const auto& targets = metrics["units"][0]["errors"]["targets"];
  const int merged = targets[0]["detection"]["merged_measurements"].get<int>();
  std::cout << "[ formation ] one measurement in " << one_in_shared << " of " << shared.size()
            << " frames sharing a cell; " << merged << " merged measurements; a measurement on each target in "
            << two_apart << " of " << apart.size() << " frames 3 or more range bins apart\n";
  EXPECT_GE(one_in_shared, 0.9 * shared.size());
  EXPECT_GE(merged, 0.9 * shared.size());
  EXPECT_EQ(merged, targets[1]["detection"]["merged_measurements"].get<int>());
  EXPECT_GE(two_apart, 0.9 * apart.size());
}

}  // namespace
