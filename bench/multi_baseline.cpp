// The multistatic fusion and tracker as they were before the information-form
// rewrite (commit a5d8998, host/multi/fusion.cpp and multistatic.cpp): kept,
// logic unchanged, only so that bench/multi_bench.cpp can measure the old
// path in the same run as the new one. Not part of the library.
#include "multi_baseline.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <cmath>
#include <map>
#include <stdexcept>

#include "core/errors.hpp"
#include "track/updater.hpp"

namespace semta::bench_baseline {
namespace {

using track::GaussianState;
using track::MatrixN;
using track::kStateSize;
using namespace semta::multi;

double position_trace(const GaussianState& s) { return s.covariance(0, 0) + s.covariance(1, 1); }

GaussianState scaled(const GaussianState& s, double weight) {
  GaussianState out = s;
  out.covariance /= weight;
  return out;
}

track::GaussianState state_of(const track::TrackRecord& r) {
  track::GaussianState s;
  s.mean = r.mean;
  s.covariance = r.covariance;
  s.time_s = r.time_s;
  return s;
}

}  // namespace

ChainFuser::ChainFuser(FusionMethod method, const track::BidirectionalSmoother& two_filter)
    : method_(method), two_filter_(two_filter) {}

std::optional<std::string> ChainFuser::unusable(const GaussianState& s) {
  if (!s.mean.allFinite()) return "state mean is not finite";
  if (!s.covariance.allFinite()) return "covariance is not finite (an infinite variance carries no information)";
  const MatrixN<kStateSize> p = 0.5 * (s.covariance + s.covariance.transpose());
  if (!(p.diagonal().array() > 0).all()) return "covariance has a variance <= 0 (singular)";
  // Judged on the correlation form D^-1/2 P D^-1/2, free of units, as the
  // updater judges S (track/updater.hpp): variances of 1e-12 and 1e12 in one
  // covariance are fine, a rank-deficient one is not.
  const auto scale = p.diagonal().cwiseSqrt().cwiseInverse().eval();
  const MatrixN<kStateSize> c = scale.asDiagonal() * p * scale.asDiagonal();
  const Eigen::LLT<MatrixN<kStateSize>> llt(c);
  if (llt.info() != Eigen::Success) return "covariance is singular or indefinite (not positive definite)";
  const double rcond = llt.rcond();
  if (!(rcond >= track::kMinInnovationRcond))
    return "covariance is singular (reciprocal condition " + std::to_string(rcond) + ")";
  return std::nullopt;
}

FusedEstimate ChainFuser::fuse(std::span<const UnitEstimate> estimates) const {
  for (const auto& e : estimates)
    if (e.state.time_s != estimates.front().state.time_s)
      throw std::invalid_argument("multi: fusing estimates of different times");
  if (method_ == FusionMethod::diagonal) return fuse_diagonal(estimates);
  std::vector<UnitEstimate> usable;
  FusedEstimate refused_only;
  for (const auto& e : estimates) {
    if (auto why = unusable(e.state)) refused_only.refused.push_back({e.unit, *why});
    else usable.push_back(e);
  }
  // A unit the chain refuses (a combination too ill-conditioned to solve)
  // is dropped and the chain rerun, so the CI weights of the units used
  // always sum to one.
  for (;;) {
    std::vector<double> weights(usable.size(), 1.0);
    if (method_ == FusionMethod::covariance_intersection) {
      double total = 0;
      for (const auto& e : usable) total += 1.0 / position_trace(e.state);
      for (std::size_t i = 0; i < usable.size(); ++i) weights[i] = (1.0 / position_trace(usable[i].state)) / total;
    }
    FusedEstimate f = fuse_chain(usable, weights);
    if (f.refused.empty()) {
      f.refused = refused_only.refused;
      return f;
    }
    for (const auto& r : f.refused) {
      refused_only.refused.push_back(r);
      std::erase_if(usable, [&](const UnitEstimate& e) { return e.unit == r.unit; });
    }
  }
}

FusedEstimate ChainFuser::fuse_chain(std::span<const UnitEstimate> estimates, std::span<const double> weights) const {
  FusedEstimate f;
  if (estimates.empty()) return f;
  if (estimates.size() == 1) {  // one unit is that unit, bit for bit
    f.state = estimates.front().state;
    f.units.push_back(estimates.front().unit);
    return f;
  }
  GaussianState acc = scaled(estimates.front().state, weights.front());
  f.units.push_back(estimates.front().unit);
  for (std::size_t i = 1; i < estimates.size(); ++i) {
    try {
      acc = two_filter_.fuse(acc, scaled(estimates[i].state, weights[i]));
      f.units.push_back(estimates[i].unit);
    } catch (const NumericalError& e) {
      f.refused.push_back({estimates[i].unit, std::string("fusion with the other units is ill-conditioned: ") + e.what()});
    }
  }
  f.state = acc;
  return f;
}

FusedEstimate ChainFuser::fuse_diagonal(std::span<const UnitEstimate> estimates) const {
  FusedEstimate f;
  std::vector<const UnitEstimate*> usable;
  for (const auto& e : estimates) {
    const auto d = e.state.covariance.diagonal();
    if (!e.state.mean.allFinite()) f.refused.push_back({e.unit, "state mean is not finite"});
    else if (!d.allFinite()) f.refused.push_back({e.unit, "a variance is not finite (it carries no information)"});
    else if (!(d.array() > 0).all()) f.refused.push_back({e.unit, "a variance is <= 0"});
    else usable.push_back(&e);
  }
  if (usable.empty()) return f;
  if (usable.size() == 1) {
    f.state = usable.front()->state;
    f.units.push_back(usable.front()->unit);
    return f;
  }
  track::VectorN<kStateSize> information = track::VectorN<kStateSize>::Zero(), weighted = information;
  for (const auto* e : usable) {
    const auto w = e->state.covariance.diagonal().cwiseInverse().eval();
    information += w;
    weighted += w.cwiseProduct(e->state.mean);
    f.units.push_back(e->unit);
  }
  GaussianState s;
  s.time_s = usable.front()->state.time_s;
  s.covariance = information.cwiseInverse().asDiagonal();
  s.mean = weighted.cwiseQuotient(information);
  f.state = s;
  return f;
}

GaussianState intersect_v1(const GaussianState& a, const GaussianState& b, const track::BidirectionalSmoother& two_filter) {
  const double ta = position_trace(a), tb = position_trace(b);
  const double w = tb / (ta + tb);
  // A weight that rounds to 0 or 1 leaves the other estimate alone (and
  // keeps the scaled covariances finite).
  if (!(w > 1e-12)) return b;
  if (!(w < 1 - 1e-12)) return a;
  return two_filter.fuse(scaled(a, w), scaled(b, 1.0 - w));
}

std::vector<const track::TrackRecord*> primary_records_v1(std::span<const track::TrackRecord> records, int frames) {
  std::vector<const track::TrackRecord*> out(static_cast<std::size_t>(std::max(frames, 0)), nullptr);
  std::map<int, int> associated;  // track -> measurements used so far (the initiating one included)
  std::vector<int> best_updates(out.size(), -1);
  for (const auto& r : records) {
    if (r.associated) ++associated[r.track];
    if (r.status != track::TrackStatus::confirmed || r.frame < 0 || r.frame >= frames) continue;
    const int updates = associated[r.track] - 1;  // Track::updates: after the initiating measurement
    auto& best = out[static_cast<std::size_t>(r.frame)];
    int& best_u = best_updates[static_cast<std::size_t>(r.frame)];
    if (!best || updates > best_u || (updates == best_u && r.track < best->track)) {
      best = &r;
      best_u = updates;
    }
  }
  return out;
}

MultistaticTrackerV1::MultistaticTrackerV1(const track::ConstantVelocityPredictor& predictor,
                                       const track::BidirectionalSmoother& two_filter, MultistaticConfig config)
    : predictor_(predictor), two_filter_(two_filter), fuser_(config.fusion, two_filter), config_(config) {
  if (config_.miss_max < 0) throw ConfigError("multi: miss_max must be >= 0");
}

std::vector<FusedPoint> MultistaticTrackerV1::fuse_frames(std::span<const UnitTracks> units, int frames) const {
  std::vector<std::vector<const track::TrackRecord*>> primary;
  for (const auto& u : units) primary.push_back(primary_records_v1(u.records, frames));
  std::vector<FusedPoint> out;
  out.reserve(static_cast<std::size_t>(frames));
  std::vector<UnitEstimate> estimates;
  for (int f = 0; f < frames; ++f) {
    FusedPoint p;
    p.frame = f;
    double sum_t = 0, sum_all_t = 0;
    int n = 0, n_all = 0;
    for (std::size_t i = 0; i < units.size(); ++i) {
      const auto* r = primary[i][static_cast<std::size_t>(f)];
      if (r) {
        sum_t += r->time_s;
        ++n;
      } else {
        p.without_track.push_back(units[i].unit);
      }
      if (static_cast<std::size_t>(f) < units[i].frame_time_s.size()) {
        sum_all_t += units[i].frame_time_s[static_cast<std::size_t>(f)];
        ++n_all;
      }
    }
    p.time_s = n > 0 ? sum_t / n : (n_all > 0 ? sum_all_t / n_all : 0.0);
    estimates.clear();
    for (std::size_t i = 0; i < units.size(); ++i) {
      const auto* r = primary[i][static_cast<std::size_t>(f)];
      if (!r) continue;
      const auto s = state_of(*r);
      if (!s.mean.allFinite() || !s.covariance.allFinite()) {  // the prediction would turn it into NaN
        p.refused.push_back({units[i].unit, ChainFuser::unusable(s).value_or("state is not finite")});
        continue;
      }
      estimates.push_back({units[i].unit, predictor_.predict(s, p.time_s)});
    }
    auto fused = fuser_.fuse(estimates);
    p.state = fused.state;
    p.units = std::move(fused.units);
    p.refused.insert(p.refused.end(), fused.refused.begin(), fused.refused.end());
    out.push_back(std::move(p));
  }
  return out;
}

track::GaussianState MultistaticTrackerV1::update(const track::GaussianState& prediction,
                                                const track::GaussianState& fused) const {
  try {
    return config_.update == MultistaticUpdate::kalman ? two_filter_.fuse(prediction, fused)
                                                       : intersect_v1(prediction, fused, two_filter_);
  } catch (const NumericalError&) {
    return fused;  // prediction and point cannot be combined: the point alone restarts the track
  }
}

std::vector<MultiTrackPoint> MultistaticTrackerV1::filter(std::span<const FusedPoint> fused, bool backward) const {
  std::vector<MultiTrackPoint> out;
  std::optional<track::GaussianState> state;
  int misses = 0;
  const std::size_t n = fused.size();
  for (std::size_t k = 0; k < n; ++k) {
    const FusedPoint& p = fused[backward ? n - 1 - k : k];
    if (p.state) {
      state = state ? update(predictor_.predict(*state, p.time_s), *p.state) : *p.state;
      misses = 0;
      out.push_back({p.frame, p.time_s, *state, static_cast<int>(p.units.size()), MultiTrackStatus::fused});
    } else if (state && misses < config_.miss_max) {
      state = track::GaussianState(predictor_.predict(*state, p.time_s));
      ++misses;
      out.push_back({p.frame, p.time_s, *state, 0, MultiTrackStatus::coasted});
    } else {
      state.reset();
    }
  }
  if (backward) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<MultiTrackPoint> MultistaticTrackerV1::combine(std::span<const MultiTrackPoint> forward,
                                                         std::span<const MultiTrackPoint> backward) const {
  std::map<int, const MultiTrackPoint*> fwd, bwd;
  for (const auto& p : forward) fwd[p.frame] = &p;
  for (const auto& p : backward) bwd[p.frame] = &p;
  std::map<int, MultiTrackPoint> out;
  for (const auto& [frame, f] : fwd) {
    MultiTrackPoint c = *f;
    // The backward filter from the later frames only (as the unit smoother
    // takes it), so the point of this frame enters once with the Kalman rule.
    auto later = bwd.find(frame + 1);
    if (later != bwd.end()) {
      const track::GaussianState b = predictor_.predict(later->second->state, f->time_s);
      c.state = update(f->state, b);
    }
    out[frame] = c;
  }
  for (const auto& [frame, b] : bwd)
    if (!out.count(frame)) out[frame] = *b;
  std::vector<MultiTrackPoint> v;
  v.reserve(out.size());
  for (auto& [frame, p] : out) v.push_back(p);
  return v;
}

MultistaticResult MultistaticTrackerV1::run(std::span<const UnitTracks> units, int frames) const {
  MultistaticResult r;
  r.fusion = config_.fusion;
  r.bidirectional = config_.bidirectional;
  r.fused = fuse_frames(units, frames);
  for (const auto& p : r.fused) r.frames_without_fused_point += p.state ? 0 : 1;
  r.forward = filter(r.fused, false);
  if (config_.bidirectional) r.smoothed = combine(r.forward, filter(r.fused, true));
  return r;
}

}  // namespace semta::bench_baseline
