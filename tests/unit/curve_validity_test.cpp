// The curves' validity range (sim/curve_validity.hpp) and the truth span a
// scene is checked with (engine/truth_span.hpp): the span is the min / max of
// truth.csv's snr_db and range_m over every unit's frames, computed before
// the first frame from the geometry alone.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/errors.hpp"
#include "engine/no_simulation_run.hpp"
#include "engine/plan.hpp"
#include "engine/truth_span.hpp"
#include "scenario/loader.hpp"
#include "sim/curve_validity.hpp"
#include "sim/radar_parameters.hpp"

namespace semta {
namespace {

TEST(UnitCurveValidity, HeaderLinesRoundTrip) {
  sim::CurveValidity v;
  v.snr_db = {9, 45};
  v.range_m = {2000, 11500};
  v.steering_offset_beamwidths = {0, 0.35};
  v.integrations = {"search M-of-N", "track incoherent"};
  const auto parsed = sim::CurveValidity::parse("# a comment\n" + v.header() + "integration,snr_db\n0,1\n", "f.csv");
  ASSERT_TRUE(parsed);
  EXPECT_EQ(parsed->snr_db.lo, 9);
  EXPECT_EQ(parsed->snr_db.hi, 45);
  EXPECT_EQ(parsed->range_m.lo, 2000);
  EXPECT_EQ(parsed->range_m.hi, 11500);
  EXPECT_EQ(parsed->steering_offset_beamwidths.hi, 0.35);
  EXPECT_EQ(parsed->integrations, v.integrations);
  EXPECT_EQ(sim::interval_text(parsed->snr_db), "9.0-45.0");
}

TEST(UnitCurveValidity, FilesWithoutValidityLinesAndMalformedLines) {
  EXPECT_FALSE(sim::CurveValidity::parse("# radar_hash: 1\nintegration,snr_db\n", "f.csv"));
  try {
    (void)sim::CurveValidity::parse("# x\n# validity.snr_db = [45, 9]\n# validity.range_m = [1, 2]\n", "f.csv");
    FAIL() << "expected InputError";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("f.csv:2: validity.snr_db: expected an interval [LO, HI]"), std::string::npos)
        << e.what();
  }
  EXPECT_THROW((void)sim::CurveValidity::parse("# validity.snr_db = [1, 2]\n", "f.csv"), InputError);
}

// Against the run itself: every truth row lies in its unit's span, and the span's ends are the
// rows' extremes (within what one frame's two measurement times, search and track, differ by).
TEST(UnitCurveValidity, TruthSpanHoldsTheRunsTruthRows) {
  const auto scene = scenario::load_default_scene({"simulation.no_simulation=true", "multi.simulation_time=2.0"});
  const auto spans = engine::truth_spans(scene, sim::derive_radar(scene));
  const auto report = engine::run_no_simulation(scene, {});
  ASSERT_EQ(spans.size(), report.result.units.size());
  for (std::size_t u = 0; u < spans.size(); ++u) {
    const auto& truth = report.result.units[u].truth;
    ASSERT_FALSE(truth.empty());
    double snr_lo = truth[0].snr_db, snr_hi = snr_lo, r_lo = truth[0].range_m, r_hi = r_lo;
    for (const auto& row : truth) {
      EXPECT_GE(row.snr_db, spans[u].snr_db.lo - 1e-12);
      EXPECT_LE(row.snr_db, spans[u].snr_db.hi + 1e-12);
      EXPECT_GE(row.range_m, spans[u].range_m.lo - 1e-9);
      EXPECT_LE(row.range_m, spans[u].range_m.hi + 1e-9);
      snr_lo = std::min(snr_lo, row.snr_db), snr_hi = std::max(snr_hi, row.snr_db);
      r_lo = std::min(r_lo, row.range_m), r_hi = std::max(r_hi, row.range_m);
    }
    // 0.05 dB / 2 m: the target moves ~0.2 m and the SNR ~1e-3 dB between a frame's two measurement times.
    EXPECT_NEAR(spans[u].snr_db.lo, snr_lo, 0.05);
    EXPECT_NEAR(spans[u].snr_db.hi, snr_hi, 0.05);
    EXPECT_NEAR(spans[u].range_m.lo, r_lo, 2.0);
    EXPECT_NEAR(spans[u].range_m.hi, r_hi, 2.0);
  }
}

// The default scene is inside the built-in curves' validity; units 13 km out are not.
TEST(UnitCurveValidity, PlanRefusesAScenePastTheBuiltInCurvesUnlessAllowed) {
  const auto inside = engine::make_plan(scenario::load_default_scene({"simulation.no_simulation=true"}));
  EXPECT_TRUE(inside.outside_curves_warning.empty());
  const std::vector<std::string> far = {"simulation.no_simulation=true", "multi.dist_from_center=13000.0",
                                        "multi.simulation_time=0.5"};
  EXPECT_THROW((void)engine::make_plan(scenario::load_default_scene(far)), ConfigError);
  auto warn = far;
  warn.push_back("simulation.outside_curves=warn");
  const auto warned = engine::make_plan(scenario::load_default_scene(warn));
  EXPECT_NE(warned.outside_curves_warning.find("no_simulation: unit 0's truth SNR"), std::string::npos);
  auto allow = far;
  allow.push_back("simulation.outside_curves=allow");
  const auto allowed = engine::make_plan(scenario::load_default_scene(allow));
  EXPECT_TRUE(allowed.outside_curves_warning.empty());
  EXPECT_FALSE(allowed.warnings.empty());
}

}  // namespace
}  // namespace semta
