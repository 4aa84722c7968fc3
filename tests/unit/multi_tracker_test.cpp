// The multistatic tracker over synthetic unit tracks (host/multi/multistatic):
// primary-track selection, time alignment, units that drop out, frames with
// no unit at all.
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <iostream>
#include <map>
#include <random>

#include "multi/multistatic.hpp"
#include "track/initiator.hpp"

namespace {
using namespace semta;

constexpr double kFrameS = 0.0256;

Eigen::Vector4d truth(double t) { return {10 + 5 * t, 100 + 30 * t, 5, 30}; }  // constant velocity

track::TrackRecord record(int unit, int track, int frame, double t, Eigen::Vector4d mean,
                          track::TrackStatus status = track::TrackStatus::confirmed) {
  track::TrackRecord r;
  r.unit = unit;
  r.track = track;
  r.frame = frame;
  r.time_s = t;
  r.mean = mean;
  r.covariance = Eigen::Vector4d(4, 9, 1, 1).asDiagonal();
  r.covariance(0, 1) = r.covariance(1, 0) = unit - 1.0;  // each unit's ellipse leans its own way
  r.status = status;
  r.associated = true;
  return r;
}

struct Synthetic {
  std::vector<std::vector<track::TrackRecord>> records;
  std::vector<std::vector<double>> times;
  std::vector<multi::UnitTracks> units() const {
    std::vector<multi::UnitTracks> u;
    for (std::size_t i = 0; i < records.size(); ++i) u.push_back({static_cast<int>(i), records[i], times[i]});
    return u;
  }
};

// Three units whose frame times differ by `offset_s` per unit; exact means
// (noise 0) unless noise_m > 0; `absent(unit, frame)` removes records.
template <class Absent>
Synthetic synthetic(int frames, double offset_s, double noise_m, Absent absent) {
  std::mt19937 rng(3);
  std::normal_distribution<double> n01;
  Synthetic s;
  s.records.resize(3);
  s.times.resize(3);
  for (int u = 0; u < 3; ++u)
    for (int f = 0; f < frames; ++f) {
      const double t = f * kFrameS + (u - 1) * offset_s;
      s.times[u].push_back(t);
      if (absent(u, f)) continue;
      Eigen::Vector4d m = truth(t);
      m[0] += noise_m * n01(rng);
      m[1] += noise_m * n01(rng);
      s.records[u].push_back(record(u, 0, f, t, m));
    }
  return s;
}

multi::MultistaticTracker tracker(multi::FusionMethod method = multi::FusionMethod::information, bool bidirectional = false,
                                  int miss_max = 5) {
  const track::ConstantVelocityPredictor predictor(2.0);
  multi::MultistaticConfig c;
  c.fusion = method;
  c.bidirectional = bidirectional;
  c.miss_max = miss_max;
  return multi::MultistaticTracker(predictor, track::BidirectionalSmoother(predictor, track::TentativeTrackInitiator(100)), c);
}

TEST(UnitMultiTracker, BringsEachUnitToTheCommonTime) {
  // Units 10 ms apart on a constant-velocity target with exact means: the
  // predictor moves each exactly, so the fused mean is the truth at the
  // common time (the mean of the units' times).
  const auto s = synthetic(20, 0.010, 0.0, [](int, int) { return false; });
  const auto result = tracker().run(s.units(), 20);
  ASSERT_EQ(result.fused.size(), 20u);
  for (const auto& p : result.fused) {
    ASSERT_TRUE(p.state);
    EXPECT_NEAR(p.time_s, p.frame * kFrameS, 1e-12);
    EXPECT_LT((p.state->mean - truth(p.time_s)).norm(), 1e-9) << "frame " << p.frame;
    EXPECT_EQ(p.units.size(), 3u);
  }
}

TEST(UnitMultiTracker, TheTrackContinuesFromTheOthersWhenAUnitDropsOut) {
  // Unit 2 has no track in frames 40-119 (2 s); unit 0 never has one.
  const auto s = synthetic(200, 1e-5, 0.5, [](int u, int f) { return u == 0 || (u == 2 && f >= 40 && f < 120); });
  for (bool bidirectional : {false, true}) {
    const auto result = tracker(multi::FusionMethod::information, bidirectional).run(s.units(), 200);
    EXPECT_EQ(result.frames_without_fused_point, 0);
    const auto& track = result.track();
    ASSERT_EQ(track.size(), 200u);
    for (const auto& p : track) {
      EXPECT_EQ(p.status, multi::MultiTrackStatus::fused);
      EXPECT_EQ(p.units, p.frame >= 40 && p.frame < 120 ? 1 : 2) << "frame " << p.frame;
      EXPECT_LT((p.state.mean.head<2>() - truth(p.time_s).head<2>()).norm(), 5.0) << "frame " << p.frame;
    }
    for (const auto& p : result.fused) EXPECT_EQ(p.without_track.front(), 0);
  }
}

TEST(UnitMultiTracker, NoUnitMeansNoFusedPointTheTrackCoastsThenStops) {
  const auto s = synthetic(100, 1e-5, 0.5, [](int, int f) { return f >= 50 && f < 61; });
  const auto result = tracker(multi::FusionMethod::information, false, 5).run(s.units(), 100);
  EXPECT_EQ(result.frames_without_fused_point, 11);
  int coasted = 0;
  for (const auto& p : result.forward) {
    EXPECT_TRUE(p.state.mean.allFinite());
    EXPECT_TRUE(p.state.covariance.allFinite());
    if (p.status == multi::MultiTrackStatus::coasted) {
      ++coasted;
      EXPECT_EQ(p.units, 0);
      EXPECT_GE(p.frame, 50);
      EXPECT_LT(p.frame, 55);
    }
  }
  EXPECT_EQ(coasted, 5);
  EXPECT_EQ(result.forward.size(), 100u - 6u);  // frames 55-60: dropped, no row
  for (const auto& p : result.fused)
    if (!p.state) EXPECT_EQ(p.without_track.size(), 3u);
}

TEST(UnitMultiTracker, FusesThePrimaryConfirmedTrackOnly) {
  // Unit 0: a confirmed track with more updates (track 0) and a newer
  // confirmed one far away (track 1); a tentative one elsewhere (track 2).
  std::vector<track::TrackRecord> r;
  for (int f = 0; f < 10; ++f) {
    const double t = f * kFrameS;
    r.push_back(record(0, 0, f, t, truth(t)));
    if (f >= 5) r.push_back(record(0, 1, f, t, truth(t) + Eigen::Vector4d(500, 0, 0, 0)));
    r.push_back(record(0, 2, f, t, truth(t) + Eigen::Vector4d(0, 900, 0, 0), track::TrackStatus::tentative));
  }
  const auto primary = multi::primary_records(r, 10);
  for (int f = 0; f < 10; ++f) {
    ASSERT_NE(primary[static_cast<std::size_t>(f)], nullptr);
    EXPECT_EQ(primary[static_cast<std::size_t>(f)]->track, 0);
  }
  r[0].status = track::TrackStatus::tentative;  // frame 0: only the tentative tracks
  r[1].status = track::TrackStatus::tentative;
  EXPECT_EQ(multi::primary_records(r, 10)[0], nullptr);
}

TEST(UnitMultiTracker, OneUnitIsThatUnit) {
  const auto s = synthetic(30, 1e-5, 1.0, [](int u, int) { return u != 1; });
  const auto result = tracker().run(s.units(), 30);
  for (std::size_t k = 0; k < result.fused.size(); ++k) {
    ASSERT_TRUE(result.fused[k].state);
    EXPECT_EQ(result.fused[k].state->mean, s.records[1][k].mean);
    EXPECT_EQ(result.fused[k].state->covariance, s.records[1][k].covariance);
  }
}

TEST(UnitMultiTracker, CovarianceIntersectionStaysConsistentWhereTheKalmanRuleDoesNot) {
  // Unit tracks whose errors are strongly correlated in time (a random
  // walk, as a filter's are): the Kalman rule counts each fused point again
  // and its NEES grows far above 4; covariance intersection stays near or
  // below it.
  std::mt19937 rng(5);
  std::normal_distribution<double> n01;
  Synthetic s;
  s.records.resize(3);
  s.times.resize(3);
  const int frames = 400;
  for (int u = 0; u < 3; ++u) {
    Eigen::Vector4d err = Eigen::Vector4d::Zero();
    for (int f = 0; f < frames; ++f) {
      const double t = f * kFrameS;
      s.times[u].push_back(t);
      // AR(1) error with stationary covariance diag(4, 9, 1, 1) (the record's).
      const double a = 0.98, b = std::sqrt(1 - a * a);
      const Eigen::Vector4d sd(2, 3, 1, 1);
      for (int i = 0; i < 4; ++i) err[i] = f == 0 ? sd[i] * n01(rng) : a * err[i] + b * sd[i] * n01(rng);
      auto rec = record(u, 0, f, t, truth(t) + err);
      rec.covariance = sd.cwiseAbs2().asDiagonal();
      s.records[u].push_back(rec);
    }
  }
  auto mean_nees = [&](multi::MultistaticUpdate rule) {
    const track::ConstantVelocityPredictor predictor(0.1);
    multi::MultistaticConfig c;
    c.update = rule;
    const multi::MultistaticTracker t(predictor, track::BidirectionalSmoother(predictor, track::TentativeTrackInitiator(100)), c);
    const auto r = t.run(s.units(), frames);
    double sum = 0;
    for (const auto& p : r.forward) {
      const Eigen::Vector4d e = p.state.mean - truth(p.time_s);
      sum += e.dot(p.state.covariance.llt().solve(e));
    }
    return sum / r.forward.size();
  };
  const double kalman = mean_nees(multi::MultistaticUpdate::kalman);
  const double ci = mean_nees(multi::MultistaticUpdate::covariance_intersection);
  EXPECT_GT(kalman, 3 * 4.0) << "the Kalman rule on correlated points";
  EXPECT_LT(ci, 4.0 * 1.5) << "covariance intersection";
}

// Consistency with consistent inputs: 20 seeds of 3 units, each a track
// whose error is an AR(1) sequence (correlated in time, as a filter's is)
// with exactly its stated covariance, a 0.7 m x 9 m ellipse across its own
// line of sight (26.6 deg apart) with position-velocity cross terms. The
// information fusion's NEES is then chi-square(4) per sample; the mean of
// the per-frame 20-run averages lies within the 95% bounds of
// chi-square(80) / 20 = [2.86, 5.33] (Wilson-Hilferty). Covariance
// intersection is conservative (below 4), never overconfident, and so is the
// multistatic tracker's CI update. (The diagonal average is printed: here it
// happens to land near 4 while being less accurate.)
TEST(UnitMultiTracker, FusedPointsAreConsistentWhenTheUnitsAre) {
  constexpr int kSeeds = 20, kFrames = 100;
  auto cov = [](double los) {
    Eigen::Matrix2d r;
    r << std::cos(los), -std::sin(los), std::sin(los), std::cos(los);
    Eigen::Matrix4d p = Eigen::Matrix4d::Identity() * 4.0;
    p.topLeftCorner<2, 2>() = r * Eigen::Vector2d(0.49, 81).asDiagonal() * r.transpose();
    p(0, 2) = p(2, 0) = 0.3;
    p(1, 3) = p(3, 1) = 0.9;
    return p;
  };
  std::map<multi::FusionMethod, double> sum;
  std::map<multi::FusionMethod, double> sum_track;
  for (int seed = 0; seed < kSeeds; ++seed) {
    std::mt19937 rng(100 + seed);
    std::normal_distribution<double> n01;
    Synthetic s;
    s.records.resize(3);
    s.times.resize(3);
    for (int u = 0; u < 3; ++u) {
      const Eigen::Matrix4d p = cov((u - 1) * 0.4636);
      const Eigen::Matrix4d l = p.llt().matrixL();
      Eigen::Vector4d w = Eigen::Vector4d::Zero();
      for (int f = 0; f < kFrames; ++f) {
        const double t = f * kFrameS;
        s.times[u].push_back(t);
        const double a = 0.95;
        Eigen::Vector4d z;
        for (int i = 0; i < 4; ++i) z[i] = n01(rng);
        w = f == 0 ? z : (a * w + std::sqrt(1 - a * a) * z).eval();  // stationary N(0, I)
        auto rec = record(u, 0, f, t, truth(t) + l * w);
        rec.covariance = p;
        s.records[u].push_back(rec);
      }
    }
    for (auto method : {multi::FusionMethod::information, multi::FusionMethod::diagonal,
                        multi::FusionMethod::covariance_intersection}) {
      const auto r = tracker(method).run(s.units(), kFrames);
      for (const auto& p : r.fused) {
        const Eigen::Vector4d e = p.state->mean - truth(p.time_s);
        sum[method] += e.dot(p.state->covariance.llt().solve(e));
      }
      for (const auto& p : r.forward) {
        const Eigen::Vector4d e = p.state.mean - truth(p.time_s);
        sum_track[method] += e.dot(p.state.covariance.llt().solve(e));
      }
    }
  }
  const double samples = kSeeds * kFrames;
  const double info = sum[multi::FusionMethod::information] / samples;
  EXPECT_GE(info, 2.86);
  EXPECT_LE(info, 5.33);
  EXPECT_LE(sum[multi::FusionMethod::covariance_intersection] / samples, 5.33);
  EXPECT_LE(sum_track[multi::FusionMethod::information] / samples, 5.33) << "the multistatic tracker (CI update)";
  std::cout << "fused-point NEES (4 dof): information " << info << ", diagonal "
            << sum[multi::FusionMethod::diagonal] / samples << ", CI "
            << sum[multi::FusionMethod::covariance_intersection] / samples
            << "; multistatic track (information + CI update) " << sum_track[multi::FusionMethod::information] / samples
            << "\n";
}

}  // namespace
