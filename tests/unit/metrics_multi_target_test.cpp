// GOSPA, OSPA, the track-to-truth association and SIAP on cases worked by
// hand; Stone Soup's generators check them on random scenes
// (tests/unit/metrics_vs_stonesoup.py).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "metrics/gospa.hpp"
#include "metrics/ospa.hpp"
#include "metrics/siap.hpp"
#include "metrics/track_to_truth.hpp"

namespace {

using namespace semta::metrics;

ObjectState at(int id, double x, double y, double vx = 0, double vy = 0) {
  ObjectState s;
  s.id = id;
  s.position_m = {x, y, 0};
  s.velocity_mps = {vx, vy, 0};
  return s;
}

TEST(UnitMetricsGospa, SplitsIntoLocalisationMissedAndFalse) {
  semta::track::LinearAssignmentSolver solver;
  const GospaParameters p{2, 10};
  // Empty against empty.
  const Gospa none = gospa({}, {}, p, solver);
  EXPECT_EQ(none.distance, 0);
  // Two truths, no track: each missed at c^2 / 2 = 50.
  const Gospa missed = gospa({}, {at(1, 0, 0), at(2, 100, 0)}, p, solver);
  EXPECT_EQ(missed.missed, 100);
  EXPECT_EQ(missed.false_tracks, 0);
  EXPECT_DOUBLE_EQ(missed.distance, 10);
  // One track 3 m from its truth, one false track, one truth far from every track.
  const Gospa mixed = gospa({at(7, 3, 0), at(8, 500, 500)}, {at(1, 0, 0), at(2, -400, 0)}, p, solver);
  EXPECT_DOUBLE_EQ(mixed.localisation, 9);
  // The far truth and the false track are assigned at the cut-off: one missed, one false.
  EXPECT_DOUBLE_EQ(mixed.missed, 50);
  EXPECT_DOUBLE_EQ(mixed.false_tracks, 50);
  EXPECT_DOUBLE_EQ(mixed.distance, std::sqrt(109.0));
  EXPECT_THROW(gospa({}, {}, GospaParameters{2, 0}, solver), semta::ConfigError);
  EXPECT_THROW(gospa({}, {}, GospaParameters{0.5, 10}, solver), semta::ConfigError);
}

TEST(UnitMetricsOspa, PadsTheSmallerSetAtTheCutOff) {
  semta::track::LinearAssignmentSolver solver;
  const OspaParameters p{2, 10};
  EXPECT_EQ(ospa({}, {}, p, solver), 0);
  EXPECT_DOUBLE_EQ(ospa({at(7, 3, 4)}, {at(1, 0, 0)}, p, solver), 5);
  // Two tracks, one truth 3 m from the first: ((9 + 100) / 2)^(1/2).
  EXPECT_DOUBLE_EQ(ospa({at(7, 3, 0), at(8, 50, 0)}, {at(1, 0, 0)}, p, solver), std::sqrt(109.0 / 2));
  // p = inf: the worst assigned distance, or c when the sizes differ.
  const OspaParameters inf{INFINITY, 10};
  EXPECT_DOUBLE_EQ(ospa({at(7, 3, 0), at(8, 0, 7)}, {at(1, 0, 0), at(2, 0, 5)}, inf, solver), 3);
  EXPECT_EQ(ospa({at(7, 3, 0)}, {}, inf, solver), 10);
}

TEST(UnitMetricsOspa, TheTwoAssignmentsDifferWhereSumsOfDistancesAndOfSquaresDisagree) {
  // Tracks T1 (0, 0), T2 (-1, 0.45); truths U1 (1, 0), U2 (2, 0.45): the
  // mirror image across x = 0.5 maps T1 <-> U1 and T2 <-> U2, so
  // |T1 U1| = 1, |T2 U2| = 3, |T1 U2| = |T2 U1| = 2.05. Pairs (1, 3) have the
  // smaller sum of distances (4 < 4.1), pairs (2.05, 2.05) the smaller sum
  // of squares (8.405 < 10).
  semta::track::LinearAssignmentSolver solver;
  const std::vector<ObjectState> tracks = {at(1, 0, 0), at(2, -1, 0.45)};
  const std::vector<ObjectState> truths = {at(10, 1, 0), at(11, 2, 0.45)};
  OspaParameters p{2, 10};
  EXPECT_NEAR(ospa(tracks, truths, p, solver), std::sqrt(10.0 / 2), 1e-12);
  p.assignment = OspaAssignment::sum_of_powers;
  EXPECT_NEAR(ospa(tracks, truths, p, solver), std::sqrt(8.405 / 2), 1e-12);
}

// Ten steps 1 s apart; truth A moves along y = 0, truth B along y = 1000;
// the track sits on A for steps 0-4 and on B for steps 5-9.
std::vector<TimeStepStates> handover() {
  std::vector<TimeStepStates> steps;
  for (int k = 0; k < 10; ++k) {
    TimeStepStates s;
    s.time_s = k;
    s.truths = {at(1, 10.0 * k, 0, 10, 0), at(2, 10.0 * k, 1000, 10, 0)};
    s.tracks = {k < 5 ? at(5, 10.0 * k + 3, 0, 10, 0) : at(5, 10.0 * k + 3, 1000, 10, 0)};
    steps.push_back(s);
  }
  return steps;
}

TEST(UnitMetricsTrackToTruth, ConfirmsAfterThreePairsAndEndsAfterTwoMisses) {
  const auto associations = associate_tracks_to_truths(handover(), TrackToTruthParameters{50, 3, 2});
  // A from step 0 (confirmed at step 2) to its last match, step 4. Steps 5
  // and 6 miss A (B's run starts at 5); at step 6 A ends, B has 2 < 3 pairs;
  // at step 7 B has 3 and starts from step 5, running to the end.
  ASSERT_EQ(associations.size(), 2u);
  EXPECT_EQ(associations[0].truth, 1);
  ASSERT_EQ(associations[0].intervals.size(), 1u);
  EXPECT_EQ(associations[0].intervals[0].start_s, 0);
  EXPECT_EQ(associations[0].intervals[0].end_s, 4);
  EXPECT_EQ(associations[1].truth, 2);
  EXPECT_EQ(associations[1].intervals[0].start_s, 5);
  EXPECT_EQ(associations[1].intervals[0].end_s, 9);
  EXPECT_THROW(associate_tracks_to_truths({}, TrackToTruthParameters{0, 3, 2}), semta::ConfigError);
}

TEST(UnitMetricsSiap, PerfectTrackingScoresTheTargets) {
  std::vector<TimeStepStates> steps;
  for (int k = 0; k < 5; ++k) steps.push_back({0.5 * k, {at(1, 10.0 * k, 0, 20, 0)}, {at(9, 10.0 * k, 0, 20, 0)}});
  const Siap s = siap(steps, TrackToTruthParameters{50, 3, 2});
  EXPECT_EQ(s.completeness, 1);
  EXPECT_EQ(s.ambiguity, 1);
  EXPECT_EQ(s.spuriousness, 0);
  EXPECT_EQ(s.position_accuracy_m, 0);
  EXPECT_EQ(s.track_number_change_rate_per_s, 0);
  EXPECT_EQ(s.longest_track_segment, 1);
  ASSERT_EQ(s.at_times.size(), 5u);
}

TEST(UnitMetricsSiap, AHandoverBetweenTruthsCountsOnEach) {
  // Truth A: associated on [0, 4] of its life [0, 9] (TL = 4, T = 9); B on
  // [5, 9]. Each needs one track: no track-number change. Position error 3 m
  // wherever associated; steps 5..9 have A unassociated.
  const Siap s = siap(handover(), TrackToTruthParameters{50, 3, 2});
  EXPECT_DOUBLE_EQ(s.completeness, 10.0 / 20);  // one of two truths associated at each step
  EXPECT_DOUBLE_EQ(s.ambiguity, 1);
  EXPECT_DOUBLE_EQ(s.spuriousness, 0);
  EXPECT_DOUBLE_EQ(s.position_accuracy_m, 3);
  EXPECT_DOUBLE_EQ(s.velocity_accuracy_mps, 0);
  EXPECT_DOUBLE_EQ(s.track_number_change_rate_per_s, 0);
  EXPECT_DOUBLE_EQ(s.longest_track_segment, 8.0 / 18);
}

}  // namespace
