// Several targets from the command line, on the shipped scenes:
// scenarios/two_targets_crossing.toml (angles cross, ranges ~130 bins apart)
// and scenarios/formation.toml (one cell, then plateaus 2, 3, 4, 8 and 12
// range bins apart, clusters split at their peaks, CFAR trained on Doppler
// neighbours). truth.csv carries both targets; each target has an on-target
// measurement in at least 95% of the frames where its SNR exceeds 15 dB and
// the beam is on it; the formation's shared cell gives merged measurements,
// and from 3 bins apart frames have a measurement on each target. The scenes
// are fixed (seed 1): the bounds are the acceptance figures, below what a run
// measures (see the numbers each failure prints).
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>

#include "support/cli.hpp"
#include "support/http.hpp"
#include "support/server_process.hpp"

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
  const double velocity_bin = metrics["radar"]["velocity_bin_mps"].get<double>();
  std::map<int, std::map<std::string, std::pair<double, double>>> at;  // frame -> target -> (range, radial velocity)
  for (std::size_t i = 0; i < truth.rows.size(); ++i)
    at[static_cast<int>(truth.num(i, "frame"))][truth.text(i, "target")] = {truth.num(i, "range_m"),
                                                                           truth.num(i, "radial_velocity_mps")};
  // Per frame, the targets the on-target measurements are scored against.
  std::map<int, std::multiset<std::string>> scored;
  for (std::size_t i = 0; i < errors.rows.size(); ++i)
    if (errors.text(i, "source") == "measurement" && errors.text(i, "on_target") == "1")
      scored[static_cast<int>(errors.num(i, "frame"))].insert(errors.text(i, "target"));
  // The plateaus at the same Doppler (less than half a bin apart), by their range gap in bins.
  std::map<long, std::pair<int, int>> plateau;  // gap -> (frames, frames with a measurement on each target)
  int shared = 0, one_in_shared = 0;
  for (const auto& [f, t] : at) {
    const double gap = std::abs(t.at("wing").first - t.at("lead").first) / range_bin;
    if (std::abs(t.at("wing").second - t.at("lead").second) >= 0.5 * velocity_bin) continue;
    auto& p = plateau[std::lround(gap)];
    ++p.first;
    p.second += scored[f].count("lead") >= 1 && scored[f].count("wing") >= 1;
    if (gap < 1.0) ++shared, one_in_shared += scored[f].size() == 1;
  }
  const auto& targets = metrics["units"][0]["errors"]["targets"];
  const int merged = targets[0]["detection"]["merged_measurements"].get<int>();
  std::cout << "[ formation ] sharing a cell: one measurement in " << one_in_shared << " of " << shared << " frames, "
            << merged << " merged measurements\n";
  for (const auto& [gap, p] : plateau)
    std::cout << "[ formation ] " << gap << " range bins apart: a measurement on each target in " << p.second << " of "
              << p.first << " frames\n";
  ASSERT_GT(shared, 100);
  EXPECT_GE(one_in_shared, 0.9 * shared);
  EXPECT_GE(merged, 0.9 * shared);
  EXPECT_EQ(merged, targets[1]["detection"]["merged_measurements"].get<int>());
  // Each target alone is measured in about 0.85 of the frames (fluctuating RCS,
  // 28 dB SNR), so a frame with both has about 0.7 when nothing else is lost:
  // 8 and 12 bins apart (measured 0.75, 0.69). Nearer, the Hamming range
  // window's mainlobe (1.3 resolution cells wide, two bins per cell) leaves a
  // dip between the two peaks only for some relative phases of the echoes:
  // 2 bins apart (1 cell) almost never (measured 0.09), 3 bins in about a
  // third of the frames (measured 0.34; a model of two Rayleigh targets gives
  // 0.35), 4 bins in most (measured 0.66).
  for (long gap : {2L, 3L, 4L, 8L, 12L}) ASSERT_GT(plateau[gap].first, 50) << gap;
  EXPECT_LE(plateau[2].second, 0.2 * plateau[2].first);
  EXPECT_GE(plateau[3].second, 0.25 * plateau[3].first);
  EXPECT_GE(plateau[4].second, 0.55 * plateau[4].first);
  EXPECT_GE(plateau[8].second, 0.6 * plateau[8].first);
  EXPECT_GE(plateau[12].second, 0.6 * plateau[12].first);
}

// Nothing the fixed-point chain, `semta process`, campaigns or the server do
// is specific to one target: each runs the crossing scene (one second of it).
const std::string kCrossing = std::string(" ") + test::kSourceDir + "/scenarios/two_targets_crossing.toml";
const std::string kShort = " --set multi.simulation_time=1.0 --set simulation.timestampfile=false";

// The targets an on-target measurement of errors.csv was scored against.
std::set<std::string> detected_targets(const fs::path& dir) {
  const auto errors = read_csv(dir / "errors.csv");
  std::set<std::string> out;
  for (std::size_t i = 0; i < errors.rows.size(); ++i)
    if (errors.text(i, "source") == "measurement" && errors.text(i, "on_target") == "1") out.insert(errors.text(i, "target"));
  return out;
}

TEST(SystemTargets, FixedPointChainMeasuresBothTargets) {
  const auto out = test::fresh_temp_dir("targets-fxp");
  const auto r = test::run_cli("run" + kCrossing + " --out " + out.string() + kShort +
                               " --set simulation.filename=fxp --set simulation.fixed_point=true");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(detected_targets(out / "fxp"), (std::set<std::string>{"near", "far"}));
  fs::remove_all(out);
}

TEST(SystemTargets, ProcessOfARecordingGivesTheRunsOutputs) {
  const auto out = test::fresh_temp_dir("targets-sigmf");
  const auto run = test::run_cli("run" + kCrossing + " --out " + (out / "run").string() + kShort +
                                 " --set simulation.filename=rec --set simulation.save_sigmf=true");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rd = out / "run" / "rec";
  const auto proc = test::run_cli("process " + (rd / "rec_unit0.sigmf-meta").string() + " --out " + (out / "proc").string());
  ASSERT_EQ(proc.status, 0) << proc.err;
  const auto pd = out / "proc" / "rec_process";
  EXPECT_EQ(detected_targets(rd), (std::set<std::string>{"near", "far"}));
  for (const char* f : {"detections.csv", "tracks.csv", "truth.csv", "errors.csv"})
    EXPECT_TRUE(test::read_text(rd / f) == test::read_text(pd / f)) << f << " differs between the run and semta process";
  const auto mr = nlohmann::json::parse(test::read_text(rd / "metrics.json"));
  const auto mp = nlohmann::json::parse(test::read_text(pd / "metrics.json"));
  EXPECT_EQ(mr["units"][0]["errors"]["targets"], mp["units"][0]["errors"]["targets"]);
  fs::remove_all(out);
}

TEST(SystemTargets, CampaignRowsCarryEachTarget) {
  const auto out = test::fresh_temp_dir("targets-campaign");
  std::ofstream(out / "c.toml") << "[campaign]\nname = \"c\"\nscene = \"" << test::kSourceDir
                                << "/scenarios/two_targets_crossing.toml\"\ntrials = 2\nseed = 5\nfft = \"fftw\"\n"
                                   "set = [\"multi.simulation_time=0.5\"]\n"
                                   "[[fidelity]]\nname = \"waveform\"\nset = []\n"
                                   "[[fidelity]]\nname = \"no_simulation\"\nset = [\"simulation.no_simulation=true\"]\n";
  const auto r = test::run_cli("campaign " + (out / "c.toml").string() + " --out " + (out / "dir").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto trials = read_csv(out / "dir" / "trials.csv");
  ASSERT_EQ(trials.rows.size(), 4u);
  for (std::size_t i = 0; i < trials.rows.size(); ++i)
    for (const char* t : {"t0_", "t1_"}) {
      EXPECT_GT(trials.num(i, std::string(t) + "meas_samples"), 0) << t << " row " << i;
      EXPECT_GT(trials.num(i, std::string(t) + "detection_rate_high_snr"), 0.5) << t << " row " << i;
    }
  fs::remove_all(out);
}

TEST(SystemTargets, ServerReproducesTheRunsTracks) {
  const auto out = test::fresh_temp_dir("targets-server");
  const auto run = test::run_cli("run" + kCrossing + " --out " + out.string() + kShort +
                                 " --set simulation.filename=posted --post http://127.0.0.1:1");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto dir = out / "posted";
  std::string run_id;  // the spool entries name the run
  for (const auto& e : fs::directory_iterator(dir / "spool"))
    if (e.path().extension() == ".json")
      run_id = nlohmann::json::parse(test::read_text(e.path())).at("run").get<std::string>();
  ASSERT_FALSE(run_id.empty());
  test::ServerProcess srv(out / "db");
  const auto sent = test::run_cli("post " + dir.string() + " " + srv.url());
  ASSERT_EQ(sent.status, 0) << sent.err;
  httplib::Client cli(srv.url());
  const auto status = test::wait_for_status(cli, run_id, "processed");
  ASSERT_EQ(status["status"], "processed") << status.dump();
  const auto tracks = cli.Get("/api/runs/" + run_id + "/results/tracks.csv");
  ASSERT_TRUE(tracks && tracks->status == 200);
  EXPECT_EQ(tracks->body, test::read_text(dir / "tracks.csv"));
  EXPECT_EQ(detected_targets(dir), (std::set<std::string>{"near", "far"}));
  fs::remove_all(out);
}

}  // namespace
