// The global-nearest-neighbour associator and the JPDA marginals on cases
// worked by hand; Stone Soup's JPDA checks the marginals on random frames
// (tests/unit/jpda_vs_stonesoup.py).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "core/errors.hpp"
#include "track/associator.hpp"
#include "track/global_nearest_neighbour.hpp"
#include "track/jpda.hpp"

namespace {

using namespace semta::track;

Hypothesis pair(std::size_t track, int measurement, double distance) {
  Hypothesis h;
  h.track = track;
  h.measurement = measurement;
  h.distance = distance;
  return h;
}

std::vector<int> hard(const Association& a) {
  std::vector<int> out;
  for (std::size_t t = 0; t < a.track_count(); ++t) out.push_back(a.hard(t));
  return out;
}

TEST(UnitTrackGnn, PairsGloballyWhereNearestIsGreedy) {
  // Track 0: m0 at d = 1, m1 at 2; track 1: m0 at 1.5 (m1 outside its gate).
  // Nearest takes (0, m0) first and leaves track 1 without a measurement:
  // d^2 = 1 + 16 (the gate's cost, dist_thresh 4); the global pairing
  // (0, m1), (1, m0) costs 4 + 2.25.
  const std::vector<Hypothesis> hs = {pair(0, 0, 1), pair(0, 1, 2), pair(1, 0, 1.5)};
  const FrameHypotheses frame{hs, 2, 2};
  Association nearest, gnn;
  NearestNeighbourAssociator().associate(frame, nearest);
  GlobalNearestNeighbourAssociator(4).associate(frame, gnn);
  EXPECT_EQ(hard(nearest), (std::vector<int>{0, WeightedHypothesis::kMissedDetection}));
  EXPECT_EQ(hard(gnn), (std::vector<int>{1, 2}));
}

TEST(UnitTrackGnn, OneTrackTakesItsNearestMeasurementAndNoneLeavesItMissed) {
  const std::vector<Hypothesis> hs = {pair(0, 0, 3), pair(0, 1, 0.5), pair(0, 2, 2)};
  Association a;
  GlobalNearestNeighbourAssociator gnn(4);
  gnn.associate(FrameHypotheses{hs, 1, 3}, a);
  EXPECT_EQ(hard(a), std::vector<int>{1});
  gnn.associate(FrameHypotheses{{}, 2, 3}, a);
  EXPECT_EQ(hard(a), (std::vector<int>{-1, -1}));
  gnn.associate(FrameHypotheses{{}, 0, 0}, a);
  EXPECT_EQ(a.track_count(), 0u);
}

TEST(UnitTrackJpda, TwoTracksContendingForOneMeasurement) {
  // Per track: missed weight w0 = 1 - P_D P_G, detection w_t = P_D N_t / lambda.
  // Events: (miss, miss) w0^2, (t0 -> m, miss) w_0 w0, (miss, t1 -> m) w0 w_1;
  // so beta_0m = w_0 / (w0 + w_0 + w_1), beta_00 = w0 / (w0 + w_0 + w_1) + ... by symmetry.
  JpdaParameters p;
  p.detection_probability = 0.9;
  p.gate_probability = 0.99;
  p.clutter_density = 1e-3;
  const double l0 = std::log(2e-3), l1 = std::log(5e-4);
  const std::vector<JpdaPair> pairs = {{0, 0, l0}, {1, 0, l1}};
  const auto m = jpda_marginals(pairs, 2, p);
  const double w0 = 1 - 0.9 * 0.99, wa = 0.9 * 2e-3 / 1e-3, wb = 0.9 * 5e-4 / 1e-3;
  const double total = w0 * w0 + wa * w0 + w0 * wb;
  EXPECT_NEAR(m.pair_probability[0], wa * w0 / total, 1e-14);
  EXPECT_NEAR(m.pair_probability[1], w0 * wb / total, 1e-14);
  EXPECT_NEAR(m.missed_probability[0], (w0 * w0 + w0 * wb) / total, 1e-14);
  EXPECT_NEAR(m.missed_probability[1], (w0 * w0 + wa * w0) / total, 1e-14);
}

TEST(UnitTrackJpda, SeparateClustersAndTracksWithoutMeasurements) {
  JpdaParameters p;
  // Track 0 alone with measurement 0; track 1 with nothing; track 2 alone
  // with measurement 1: each is a PDA of its own.
  const std::vector<JpdaPair> pairs = {{0, 0, -3.0}, {2, 1, -50.0}};
  const auto m = jpda_marginals(pairs, 3, p);
  const double w0 = 1 - p.detection_probability * p.gate_probability;
  const double wa = p.detection_probability * std::exp(-3.0) / p.clutter_density;
  EXPECT_NEAR(m.pair_probability[0], wa / (w0 + wa), 1e-14);
  EXPECT_EQ(m.missed_probability[1], 1);
  EXPECT_NEAR(m.pair_probability[1] + m.missed_probability[2], 1, 1e-15);
  p.detection_probability = 1.5;
  EXPECT_THROW(jpda_marginals(pairs, 3, p), semta::ConfigError);
}

}  // namespace
