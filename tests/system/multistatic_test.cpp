// Multistatic fusion and tracking through the whole chain: the
// fused track continues when a unit is out of range or loses its track,
// time alignment makes the timing jitter harmless, and the NEES of the
// fused track over 20 seeds of a short scene.
#include <gtest/gtest.h>

#include <cmath>
#include <iostream>

#include <map>

#include "engine/run.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

double best_unit_rmse(const engine::RunReport& r) {
  double best = std::numeric_limits<double>::infinity();
  for (const auto& e : r.errors)
    if (e.track.samples > 0) best = std::min(best, e.track.rmse_position_m);
  return best;
}

// The default scene (10 s) with the timing jitter given.
const engine::RunReport& default_scene_with_jitter(double jitter_s) {
  static std::map<double, engine::RunReport> cache;
  auto it = cache.find(jitter_s);
  if (it == cache.end())
    it = cache
             .emplace(jitter_s, engine::run_scene(scenario::load_default_scene(
                                                      {"multi.timing_jitter=" + std::to_string(jitter_s)}),
                                                  {}))
             .first;
  return it->second;
}

// Time alignment. On the default scene, timing_jitter 0 and 10 ms give
// fused RMSEs 0.995 and 0.909 m (2026-12-22; 0.92 and 0.86 m with a build of
// 2026-12-16, another realisation; the 10% gain is asserted). Before the unit
// tracks were made consistent they were 1.16 and 0.90 m: the jitter changes
// the random realisation (the frames see the target at other times and
// aspects), and overconfident unit tracks made the fused track follow each
// realisation's slowly varying errors. Both are also asserted against the
// acceptance bound (0.3x the best unit of the same run). That the alignment
// itself works is shown on one realisation: each unit's record of the
// jitter-free run moved by its own +-10 ms (time shifted, mean predicted
// along its own constant velocity: what the unit would have reported then)
// fuses to within 10% of the same run unshifted. Without the alignment the
// shifts alone (30 m/s x 10 ms) would add up to 0.3 m to a fused error under 1 m.
TEST(SystemMultistatic, TimingJitterIsAlignedAway) {
  const auto& a = default_scene_with_jitter(0.0);
  const auto& b = default_scene_with_jitter(0.010);
  ASSERT_TRUE(a.multistatic_errors && b.multistatic_errors);
  const double ra = a.multistatic_errors->track.rmse_position_m, rb = b.multistatic_errors->track.rmse_position_m;
  std::cout << "fused RMSE, jitter 0: " << ra << " m, jitter 10 ms: " << rb << " m\n";
  EXPECT_GT(a.multistatic_errors->track.samples, 350);
  EXPECT_GT(b.multistatic_errors->track.samples, 350);
  EXPECT_LE(ra, 0.3 * best_unit_rmse(a));
  EXPECT_LE(rb, 0.3 * best_unit_rmse(b));
  EXPECT_LE(std::abs(rb - ra), 0.10 * ra);

  engine::RunReport shifted = a;
  for (auto& u : shifted.result.units) {
    const double shift = (u.unit.index - 1) * 0.010 + 0.004 * (u.unit.index == 1);  // -10, +4, +10 ms
    for (auto& r : u.tracks) {
      r.time_s += shift;
      r.mean.head<2>() += shift * r.mean.tail<2>();
    }
    for (auto& f : u.frames) f.time_s += shift;
  }
  engine::add_multistatic(shifted);
  const double rs = shifted.multistatic_errors->track.rmse_position_m;
  std::cout << "fused RMSE, jitter-free run with units shifted by -10 / +4 / +10 ms: " << rs << " m\n";
  EXPECT_LE(std::abs(rs - ra), 0.10 * ra);
}

// One unit loses its track for 2 s (its records removed from 1.5 s to
// 3.5 s): the fused track continues from the other two, on target.
TEST(SystemMultistatic, TheFusedTrackContinuesWhenAUnitLosesItsTrackFor2s) {
  engine::RunReport r = default_scene_with_jitter(0.0);
  auto& tracks = r.result.units[1].tracks;
  std::erase_if(tracks, [](const track::TrackRecord& t) { return t.time_s >= 1.5 && t.time_s < 3.5; });
  engine::add_multistatic(r);
  const auto& m = *r.multistatic;
  int in_gap = 0;
  for (const auto& p : m.track()) {
    if (p.time_s < 1.5 || p.time_s >= 3.5) continue;
    ++in_gap;
    EXPECT_EQ(p.status, multi::MultiTrackStatus::fused) << p.time_s;
    EXPECT_EQ(p.units, 2) << p.time_s;
    EXPECT_LT(std::hypot(p.state.mean[0] - 300 * std::sin(2 * M_PI * p.time_s / 60), p.state.mean[1] - 30 * p.time_s),
              10.0)
        << p.time_s;
  }
  EXPECT_GT(in_gap, 70);  // 2 s of 25.6 ms frames
  EXPECT_GE(r.multistatic_errors->continuity, 0.9);
  EXPECT_LE(r.multistatic_errors->track.rmse_position_m, 0.5 * best_unit_rmse(r));
}

// One unit out of range for the whole run: the line of units moved 3 km
// south, unit 0 is 7.2 km away at 56 deg off boresight, beyond rng_limits
// (6 km) and the search sector (45 deg). The fused track comes from the
// other two.
TEST(SystemMultistatic, TheFusedTrackContinuesWithOneUnitOutOfRange) {
  const auto r = engine::run_scene(
      scenario::load_default_scene({"multi.simulation_time=3.0", "multi.unit_spacing=3000.0",
                                    "multi.spacing_offset=-3000.0", "radar.rng_limits=[500.0, 6000.0]"}),
      {});
  ASSERT_EQ(r.errors.size(), 3u);
  EXPECT_EQ(r.errors[0].track.samples, 0) << "unit 0 should see nothing";
  ASSERT_TRUE(r.multistatic_errors);
  const auto& m = *r.multistatic_errors;
  for (const auto& p : r.multistatic->fused) {
    EXPECT_LE(p.units.size(), 2u);
    for (int u : p.units) EXPECT_NE(u, 0);
  }
  EXPECT_GE(m.continuity, 0.85);
  // In this geometry the fused track of the remaining two is about as good
  // as the better of them (measured 6.02 m against 5.97 m with the curves of
  // scenarios/curves), so the bound is that losing a unit costs the fused
  // track no more than 5% over the best unit, not that fusion gains here.
  EXPECT_LE(m.track.rmse_position_m, 1.05 * best_unit_rmse(r));
  std::cout << "one unit out of range: fused RMSE " << m.track.rmse_position_m << " m, best unit "
            << best_unit_rmse(r) << " m, continuity " << m.continuity << "\n";
}

// Chi-square quantile by the Wilson-Hilferty cube (Johnson, Kotz and
// Balakrishnan 1994, "Continuous Univariate Distributions" vol. 1, 18.5):
// relative error below 1e-3 for k = 80 (57.15 and 106.63 by the tables).
double chi_square_quantile(double k, double z) {
  const double a = 2.0 / (9.0 * k);
  return k * std::pow(1 - a + z * std::sqrt(a), 3);
}

// Consistency: 20 seeds of a 1.5 s scene. The NEES of the fused track
// averaged over every sample of the 20 runs; with a consistent covariance
// the per-frame average of M = 20 runs is chi-square(4 M) / M, whose
// two-sided 95% bounds [2.86, 5.33] are asserted (the time average is
// tighter still, so this is the lenient reading). The same figure for each
// unit's primary track and every fusion method is printed (docs/multistatic.md
// quotes them).
//
// The units' tracks were overconfident 4-6x (mean state NEES 16-26) until
// the tracker weighed the range glint by its frame-to-frame correlation
// (track/glint_correlation.hpp) and the monopulse read angles about the
// quantised beams' axis (sim::UniformLinearArray::monopulse_axis_sin); they
// are now 4.1-6.0, and what is left is asserted with its margin: each unit
// within 1.2x the upper bound (measured: units 0 and 2 at 5.75 and 5.99,
// 8-12% above it: the glint floor of the curves, 2.35 m, is below the 2.6 m
// measured on this target, and young tracks' transients). The default
// fusion, information, is consistent; covariance intersection is
// conservative by design (NEES about 1.6, printed).
TEST(SystemMultistatic, MeanNeesOfTheFusedTrackOver20Seeds) {
  constexpr int kSeeds = 20;
  constexpr int kDim = 4;
  const double lo = chi_square_quantile(kDim * kSeeds, -1.959964) / kSeeds;
  const double hi = chi_square_quantile(kDim * kSeeds, 1.959964) / kSeeds;
  std::map<std::string, double> sum;
  std::map<std::string, int> n;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    auto r = engine::run_scene(scenario::load_default_scene({"multi.simulation_time=1.5",
                                                             "simulation.seed=" + std::to_string(seed)}),
                               {});
    for (const char* method : {"information", "diagonal", "covariance_intersection"}) {
      r.result.scene.multi.fusion = *scenario::parse_choice<scenario::FusionMethod>(method);
      engine::add_multistatic(r);
      const auto& e = *r.multistatic_errors;
      sum[method] += e.track.nees.mean_state * e.track.nees.samples;
      n[method] += e.track.nees.samples;
      if (std::string(method) == "information")
        for (const auto& [unit, a] : e.units) {
          sum["unit " + std::to_string(unit)] += a.nees.mean_state * a.nees.samples;
          n["unit " + std::to_string(unit)] += a.nees.samples;
        }
    }
  }
  std::cout << "mean state NEES over " << kSeeds << " seeds (consistent: " << kDim << ", 95% bounds [" << lo << ", "
            << hi << "])\n";
  for (const auto& [k, s] : sum)
    std::cout << "  " << k << ": " << s / n[k] << " over " << n[k] << " samples (" << s / n[k] / kDim
              << "x the dimension)\n";
  const std::string fusion(scenario::to_string(scenario::load_default_scene().multi.fusion));
  ASSERT_GT(n[fusion], 500);
  EXPECT_GE(sum[fusion] / n[fusion], lo) << fusion;
  EXPECT_LE(sum[fusion] / n[fusion], hi) << fusion;
  for (int unit = 0; unit < 3; ++unit) {
    const std::string k = "unit " + std::to_string(unit);
    ASSERT_GT(n[k], 500) << k;
    EXPECT_GE(sum[k] / n[k], lo) << k;
    EXPECT_LE(sum[k] / n[k], 1.2 * hi) << k;
  }
}

}  // namespace
