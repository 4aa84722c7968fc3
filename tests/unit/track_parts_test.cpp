// The tracker as a composition of parts: TrackManager run with fake parts
// (in the manner of Stone Soup's stonesoup/tracker/tests/conftest.py: a
// gater that admits everything or nothing, an initiator and a deleter that
// count and decide by rule, an associator that hands out weights), the scene
// words that choose the real parts, and the pieces a weighted association
// needs (the mixture reduction against the PDA filter's update).
#include <gtest/gtest.h>

#include <memory>
#include <vector>

#include "core/errors.hpp"
#include "track/mixture_reduction.hpp"
#include "track/track_manager.hpp"
#include "track/tracking_parts.hpp"
#include "unit/track_test_support.hpp"

namespace {

using namespace semta::track;
using semta::measure::Measurement;

constexpr double kAlt = 500;
constexpr double kDt = 0.1;

semta::sim::RadarUnit unit_west() { return checks::unit_west(1); }
TrackerConfig config() { return checks::position_tracker(kAlt, 1, 5); }

Measurement at(double x, double y, int frame, double t) {
  return checks::exact_measurement(unit_west(), {x, y, kAlt}, 4.0, 1e-6, frame, t);
}

// Every measurement is a hypothesis of every track, at distance 1 + its
// index: the lowest index is the nearest. The measurement prediction is the
// real filter's, so a real updater can use it.
class AdmitAllGater final : public Gater {
 public:
  explicit AdmitAllGater(const KalmanUpdater& filter) : filter_(filter) {}
  void gate(std::size_t track, const GaussianState&, const Prediction& prediction, const ConvertedMeasurementModel&,
            std::span<const ConvertedMeasurement> measurements, std::vector<Hypothesis>& out,
            double) const override {
    for (std::size_t i = 0; i < measurements.size(); ++i) {
      Hypothesis h;
      h.track = track;
      h.measurement = static_cast<int>(i);
      h.distance = 1.0 + static_cast<double>(i);
      h.measurement_prediction = filter_.predict_measurement(prediction, measurements[i].position.covariance);
      out.push_back(h);
    }
  }

 private:
  KalmanUpdater filter_;
};

// Claims a measurement the frame does not have.
class OutOfFrameGater final : public Gater {
 public:
  void gate(std::size_t track, const GaussianState&, const Prediction&, const ConvertedMeasurementModel&,
            std::span<const ConvertedMeasurement> measurements, std::vector<Hypothesis>& out, double) const override {
    Hypothesis h;
    h.track = track;
    h.measurement = static_cast<int>(measurements.size());
    out.push_back(h);
  }
};

class AdmitNoneGater final : public Gater {
 public:
  void gate(std::size_t, const GaussianState&, const Prediction&, const ConvertedMeasurementModel&,
            std::span<const ConvertedMeasurement>, std::vector<Hypothesis>&, double) const override {}
};

// Starts a track at the measurement with a fixed covariance and counts the
// calls (the count lives with the test: parts are immutable).
class CountingInitiator final : public Initiator {
 public:
  explicit CountingInitiator(int* calls) : calls_(calls) {}
  GaussianState initial_state(const PositionMeasurement& m) const override {
    GaussianState s;
    s.mean.head<2>() = m.value;
    s.covariance = Eigen::Vector4d(100, 100, 400, 400).asDiagonal();
    s.time_s = m.time_s;
    return s;
  }
  Track initiate(const ConvertedMeasurement& m, int id, int frame) const override {
    ++*calls_;
    Track t;
    t.id = id;
    t.state = initial_state(m.position);
    t.initiated_frame = frame;
    t.associated_this_frame = true;
    return t;
  }
  std::shared_ptr<const Initiator> clone() const override { return std::make_shared<const CountingInitiator>(*this); }

 private:
  int* calls_;
};

// Deletes a track at its first miss.
class FirstMissDeleter final : public Deleter {
 public:
  bool should_delete(const Track& t) const override { return t.consecutive_misses >= 1; }
};

// Hands out a fixed list of terms to every track (or a broken verdict).
class FixedAssociator final : public Associator {
 public:
  explicit FixedAssociator(std::vector<WeightedHypothesis> terms, int extra_tracks = 0)
      : terms_(std::move(terms)), extra_tracks_(extra_tracks) {}
  void associate(const FrameHypotheses& frame, Association& out) const override {
    out.clear();
    for (std::size_t k = 0; k < frame.track_count + static_cast<std::size_t>(extra_tracks_); ++k)
      out.add_weighted(terms_);
  }

 private:
  std::vector<WeightedHypothesis> terms_;
  int extra_tracks_;
};

TrackingParts default_parts_with(auto change) {
  TrackingParts p = make_tracking_parts(unit_west(), config());
  change(p);
  return p;
}

// Frame 0 starts a track from its one measurement (the initiator's state);
// in frame 1 the admit-all gater offers both measurements, the nearest
// associator takes the first (distance 1), the other lies in a gate and so
// starts nothing; in frame 2 the track misses and the fake deleter drops it.
TEST(UnitTrackParts, ComposesTheGivenParts) {
  int initiated = 0;
  const KalmanUpdater filter = position_filter(config());
  TrackManager tm(unit_west(), config(), default_parts_with([&](TrackingParts& p) {
                    p.gater = std::make_shared<const AdmitAllGater>(filter);
                    p.initiator = std::make_shared<const CountingInitiator>(&initiated);
                    p.deleter = std::make_shared<const FirstMissDeleter>();
                  }));
  const Measurement m0 = at(0, 0, 0, 0);
  tm.step(0, 0, std::span(&m0, 1));
  EXPECT_EQ(initiated, 1);
  ASSERT_EQ(tm.active_tracks().size(), 1u);
  EXPECT_EQ(tm.active_tracks()[0].state.covariance(2, 2), 400);  // the fake's state, not max_vel^2 / 3

  const std::vector<Measurement> two = {at(3, 1, 1, kDt), at(50, -40, 1, kDt)};
  tm.step(1, kDt, two);
  EXPECT_EQ(initiated, 1);  // the second measurement was inside a gate
  ASSERT_EQ(tm.active_tracks().size(), 1u);
  const TrackRecord& r1 = tm.history().back();
  EXPECT_TRUE(r1.associated);
  EXPECT_EQ(r1.measurement_index, 0);
  EXPECT_EQ(r1.distance, 1.0);
  EXPECT_EQ(r1.status, TrackStatus::confirmed);  // confirm_hits = 1

  tm.step(2, 2 * kDt, {});
  EXPECT_TRUE(tm.active_tracks().empty());
  EXPECT_EQ(tm.history().back().status, TrackStatus::deleted);
  EXPECT_EQ(tm.history().size(), 3u);
}

// A gater that admits nothing leaves every measurement unclaimed: each frame
// starts one track per measurement and every older track misses.
TEST(UnitTrackParts, GaterAdmittingNothingStartsATrackPerMeasurement) {
  int initiated = 0;
  TrackManager tm(unit_west(), config(), default_parts_with([&](TrackingParts& p) {
                    p.gater = std::make_shared<const AdmitNoneGater>();
                    p.initiator = std::make_shared<const CountingInitiator>(&initiated);
                  }));
  for (int f = 0; f < 3; ++f) {
    const std::vector<Measurement> two = {at(0, 0, f, f * kDt), at(0, 500, f, f * kDt)};
    tm.step(f, f * kDt, two);
  }
  EXPECT_EQ(initiated, 6);
  ASSERT_EQ(tm.active_tracks().size(), 6u);
  EXPECT_EQ(tm.active_tracks()[0].consecutive_misses, 2);
  EXPECT_EQ(tm.active_tracks()[0].updates, 0);
}

// A weighted association (two measurements and the missed detection) sets
// the track to the moment-matched mixture of the three posteriors, records
// the heaviest measurement, and claims both measurements.
TEST(UnitTrackParts, WeightedAssociationUpdatesWithTheReducedMixture) {
  const TrackerConfig c = config();
  const KalmanUpdater filter = position_filter(c);
  const std::vector<WeightedHypothesis> terms = {{0, 0.3}, {1, 0.5}, {WeightedHypothesis::kMissedDetection, 0.2}};
  int initiated = 0;
  TrackManager tm(unit_west(), c, default_parts_with([&](TrackingParts& p) {
                    p.gater = std::make_shared<const AdmitAllGater>(filter);
                    p.initiator = std::make_shared<const CountingInitiator>(&initiated);
                    p.associator = std::make_shared<const FixedAssociator>(terms);
                  }));
  const Measurement m0 = at(0, 0, 0, 0);
  tm.step(0, 0, std::span(&m0, 1));  // no track yet: the associator has nobody to give terms to
  const GaussianState before = tm.active_tracks()[0].state;
  const std::vector<Measurement> two = {at(3, 1, 1, kDt), at(-5, 12, 1, kDt)};
  tm.step(1, kDt, two);
  EXPECT_EQ(initiated, 1);  // frame 1's measurements were both used

  const ConvertedMeasurementModel model(unit_west(), kAlt);
  const Prediction p = ConstantVelocityPredictor(c.sigma_v).predict(before, kDt);
  std::vector<GaussianState> parts;
  for (int i = 0; i < 2; ++i) {
    const ConvertedMeasurement cm = model.convert(two[i], i);
    parts.push_back(filter.update(p, cm.position));
  }
  parts.push_back(p);
  const GaussianState expected = reduce_mixture(parts, std::vector<double>{0.3, 0.5, 0.2});
  ASSERT_EQ(tm.active_tracks().size(), 1u);
  const Track& t = tm.active_tracks()[0];
  EXPECT_LT((t.state.mean - expected.mean).cwiseAbs().maxCoeff(), 1e-9);
  EXPECT_LT((t.state.covariance - expected.covariance).cwiseAbs().maxCoeff(), 1e-9 * expected.covariance.norm());
  EXPECT_EQ(t.updates, 1);
  EXPECT_EQ(tm.history().back().measurement_index, 1);  // the heaviest term
}

// Only the missed detection in the terms: the track coasts.
TEST(UnitTrackParts, WeightedAssociationOfTheMissedDetectionAloneCoasts) {
  const KalmanUpdater filter = position_filter(config());
  TrackManager tm(unit_west(), config(), default_parts_with([&](TrackingParts& p) {
                    p.gater = std::make_shared<const AdmitAllGater>(filter);
                    p.associator = std::make_shared<const FixedAssociator>(
                        std::vector<WeightedHypothesis>{{WeightedHypothesis::kMissedDetection, 1.0}});
                  }));
  const Measurement m0 = at(0, 0, 0, 0);
  tm.step(0, 0, std::span(&m0, 1));
  const Measurement m1 = at(3, 1, 1, kDt);
  tm.step(1, kDt, std::span(&m1, 1));
  ASSERT_EQ(tm.active_tracks().size(), 1u);  // the measurement was gated, so it started nothing
  EXPECT_EQ(tm.active_tracks()[0].consecutive_misses, 1);
  EXPECT_FALSE(tm.history().back().associated);
}

// An associator that breaks its contract is an internal error, not a track.
TEST(UnitTrackParts, BrokenAssociationIsAnInternalError) {
  const KalmanUpdater filter = position_filter(config());
  auto run_with = [&](std::shared_ptr<const Associator> associator) {
    TrackManager tm(unit_west(), config(), default_parts_with([&](TrackingParts& p) {
                      p.gater = std::make_shared<const AdmitAllGater>(filter);
                      p.associator = associator;
                    }));
    const Measurement m0 = at(0, 0, 0, 0);
    tm.step(0, 0, std::span(&m0, 1));
    const Measurement m1 = at(3, 1, 1, kDt);
    tm.step(1, kDt, std::span(&m1, 1));
  };
  EXPECT_NO_THROW(run_with(std::make_shared<const FixedAssociator>(std::vector<WeightedHypothesis>{{0, 1.0}})));
  EXPECT_THROW(run_with(std::make_shared<const FixedAssociator>(std::vector<WeightedHypothesis>{{0, 1.0}}, 1)),
               semta::InternalError);  // one entry too many
  EXPECT_THROW(run_with(std::make_shared<const FixedAssociator>(std::vector<WeightedHypothesis>{{1, 1.0}})),
               semta::InternalError);  // no hypothesis 1 this frame
  EXPECT_THROW(run_with(std::make_shared<const FixedAssociator>(
                   std::vector<WeightedHypothesis>{{0, -0.5}, {WeightedHypothesis::kMissedDetection, 1.0}})),
               semta::InternalError);
}

TEST(UnitTrackParts, HypothesisOutsideTheFrameIsAnInternalError) {
  TrackManager tm(unit_west(), config(),
                  default_parts_with([](TrackingParts& p) { p.gater = std::make_shared<const OutOfFrameGater>(); }));
  const Measurement m0 = at(0, 0, 0, 0);
  tm.step(0, 0, std::span(&m0, 1));
  EXPECT_THROW(tm.step(1, kDt, std::span(&m0, 1)), semta::InternalError);
}

TEST(UnitTrackParts, MissingPartIsAnInternalError) {
  EXPECT_THROW(TrackManager(unit_west(), config(), default_parts_with([](TrackingParts& p) { p.gater.reset(); })),
               semta::InternalError);
  EXPECT_THROW(TrackManager(unit_west(), config(), default_parts_with([](TrackingParts& p) { p.deleter.reset(); })),
               semta::InternalError);
}

// Each scene word makes its part; the default words make the parts the
// tracker has always had.
TEST(UnitTrackParts, SceneWordsChooseTheParts) {
  semta::scenario::Scene scene;
  const auto radar = semta::sim::derive_radar(scene);
  TrackerConfig c = tracker_config(scene, radar);
  TrackingParts p = make_tracking_parts(unit_west(), c);
  EXPECT_NE(dynamic_cast<const ConstantVelocityPredictor*>(p.predictor.get()), nullptr);
  EXPECT_NE(dynamic_cast<const RangeMahalanobisGater*>(p.gater.get()), nullptr);
  EXPECT_NE(dynamic_cast<const NearestNeighbourAssociator*>(p.associator.get()), nullptr);
  EXPECT_NE(dynamic_cast<const PositionRadialVelocityUpdater*>(p.updater.get()), nullptr);
  EXPECT_NE(dynamic_cast<const TentativeTrackInitiator*>(p.initiator.get()), nullptr);
  EXPECT_NE(dynamic_cast<const MissCountDeleter*>(p.deleter.get()), nullptr);
  EXPECT_EQ(dynamic_cast<const MissCountDeleter&>(*p.deleter).miss_max(), scene.radar.miss_max);

  scene.radar.gating = semta::scenario::GatingMethod::mahalanobis;
  scene.radar.update = semta::scenario::UpdateMethod::position;
  c = tracker_config(scene, radar);
  p = make_tracking_parts(unit_west(), c);
  EXPECT_NE(dynamic_cast<const MahalanobisGater*>(p.gater.get()), nullptr);
  EXPECT_NE(dynamic_cast<const PositionUpdater*>(p.updater.get()), nullptr);
}

// radar.update: "position" is the converted-position update alone;
// "position_radial_velocity" adds the radial-velocity row when the
// measurement has one, and is the position update when it has none.
TEST(UnitTrackParts, UpdateWordsDifferOnlyByTheRadialVelocityRow) {
  TrackerConfig c = config();
  c.unambiguous_velocity_mps = 75;
  const KalmanUpdater filter = position_filter(c);
  const RadialVelocityUpdater radial(unit_west(), kAlt, c.unambiguous_velocity_mps, c.updater);
  const PositionUpdater position_only(filter);
  const PositionRadialVelocityUpdater with_radial(filter, radial);

  GaussianState s;
  s.mean << 10, -20, 5, 30;
  s.covariance = Eigen::Vector4d(400, 900, 100, 100).asDiagonal();
  const Prediction p = ConstantVelocityPredictor(2).predict(s, kDt);
  Measurement raw = at(12, -16, 1, kDt);
  raw.radial_velocity_mps = 4;
  raw.radial_velocity_var = 0.25;
  const ConvertedMeasurement cm = ConvertedMeasurementModel(unit_west(), kAlt).convert(raw, 0);
  const MeasurementPrediction mp = filter.predict_measurement(p, cm.position.covariance);

  const Update after_position = filter.update(p, mp, cm.position);
  const Update a = position_only.update(p, mp, cm.position, raw);
  EXPECT_EQ(a.mean, after_position.mean);
  EXPECT_EQ(a.covariance, after_position.covariance);
  const Update b = with_radial.update(p, mp, cm.position, raw);
  const Update expected = radial.update(after_position, 4, 0.25);
  EXPECT_EQ(b.mean, expected.mean);
  EXPECT_EQ(b.covariance, expected.covariance);
  EXPECT_GT((b.mean - a.mean).norm(), 1e-3);

  raw.radial_velocity_var = 0;  // no Doppler measured
  const Update c0 = with_radial.update(p, mp, cm.position, raw);
  EXPECT_EQ(c0.mean, after_position.mean);
}

// Worked by hand: weights 1 and 3 (normalised 1/4, 3/4), means 0 and 2 on x,
// covariances I and 2 I. Mean x = 1.5; var x = 1/4 (1 + 1.5^2) + 3/4 (2 +
// 0.5^2) = 2.5; the other variances 1/4 + 3/4 2 = 1.75.
TEST(UnitTrackMixtureReduction, MomentsOfTwoComponentsByHand) {
  GaussianState a, b;
  a.covariance = Eigen::Matrix4d::Identity();
  b.mean[0] = 2;
  b.covariance = 2 * Eigen::Matrix4d::Identity();
  a.time_s = b.time_s = 3;
  const std::vector<GaussianState> parts = {a, b};
  const GaussianState m = reduce_mixture(parts, std::vector<double>{1, 3});
  EXPECT_NEAR(m.mean[0], 1.5, 1e-15);
  EXPECT_EQ(m.mean.tail<3>(), Eigen::Vector3d::Zero());
  EXPECT_NEAR(m.covariance(0, 0), 2.5, 1e-14);
  for (int i = 1; i < 4; ++i) EXPECT_NEAR(m.covariance(i, i), 1.75, 1e-14);
  EXPECT_EQ(m.covariance(0, 1), 0);
  EXPECT_EQ(m.time_s, 3);
}

// Against the PDA filter's own form (Bar-Shalom, Daum and Huang 2009):
// with the innovations nu_i of a common S, the combined innovation
// nu = sum w_i nu_i (i >= 1) and the missed-detection weight w_0,
//   x = x- + K nu,
//   P = w_0 P- + (1 - w_0) P_c + K (sum w_i nu_i nu_i^T - nu nu^T) K^T,
// P_c the covariance of a single update.
TEST(UnitTrackMixtureReduction, EqualsThePdaFilterUpdate) {
  const KalmanUpdater filter(ConvertedMeasurementModel::measurement_matrix());
  GaussianState s;
  s.mean << 100, 200, -3, 7;
  s.covariance << 50, 5, 2, 0, 5, 80, 0, 3, 2, 0, 9, 1, 0, 3, 1, 16;
  const Prediction p(s);
  const Eigen::Matrix2d r = Eigen::Vector2d(20, 35).asDiagonal();
  const std::vector<Eigen::Vector2d> zs = {{104, 196}, {97, 209}, {101, 201}};
  const std::vector<double> w = {0.1, 0.5, 0.15, 0.25};  // w_0 (missed), then one per measurement
  std::vector<GaussianState> parts = {p};
  for (const auto& z : zs) {
    PositionMeasurement m;
    m.value = z;
    m.covariance = r;
    parts.push_back(filter.update(p, m));
  }
  const GaussianState reduced = reduce_mixture(parts, w);

  const MeasurementPrediction mp = filter.predict_measurement(p, r);
  const Eigen::Matrix<double, 4, 2> k = filter.gain(mp);
  Eigen::Vector2d nu = Eigen::Vector2d::Zero();
  Eigen::Matrix2d spread = Eigen::Matrix2d::Zero();
  for (std::size_t i = 0; i < zs.size(); ++i) {
    const Eigen::Vector2d nu_i = zs[i] - mp.mean;
    nu += w[i + 1] * nu_i;
    spread += w[i + 1] * nu_i * nu_i.transpose();
  }
  spread -= nu * nu.transpose();
  const Eigen::Matrix4d pc = parts[1].covariance;
  const Eigen::Vector4d x = p.mean + k * nu;
  const Eigen::Matrix4d pp = w[0] * p.covariance + (1 - w[0]) * pc + k * spread * k.transpose();
  EXPECT_LT((reduced.mean - x).cwiseAbs().maxCoeff(), 1e-10 * x.cwiseAbs().maxCoeff());
  EXPECT_LT((reduced.covariance - pp).cwiseAbs().maxCoeff(), 1e-10 * pp.cwiseAbs().maxCoeff());
}

TEST(UnitTrackMixtureReduction, BadWeightsAreInternalErrors) {
  const std::vector<GaussianState> one(1);
  EXPECT_THROW(reduce_mixture(one, std::vector<double>{0.0}), semta::InternalError);
  EXPECT_THROW(reduce_mixture(one, std::vector<double>{-1.0}), semta::InternalError);
  EXPECT_THROW(reduce_mixture(one, std::vector<double>{}), semta::InternalError);
  EXPECT_THROW(reduce_mixture({}, std::vector<double>{}), semta::InternalError);
}

}  // namespace
