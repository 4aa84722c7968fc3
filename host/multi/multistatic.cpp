#include "multi/multistatic.hpp"

#include <algorithm>
#include <map>

#include "core/errors.hpp"

namespace semta::multi {
namespace {

track::GaussianState state_of(const track::TrackRecord& r) {
  track::GaussianState s;
  s.mean = r.mean;
  s.covariance = r.covariance;
  s.time_s = r.time_s;
  return s;
}

// The tracker's fuse (one per frame and pass, and one per combination) is
// a 4x4 Kalman update: the updater's fixed-size factor, same equations.
track::KalmanUpdaterOptions fixed_size_factor(track::KalmanUpdaterOptions options) {
  options.fixed_size_factor = true;
  return options;
}

}  // namespace

std::string_view to_string(MultiTrackStatus status) {
  return status == MultiTrackStatus::fused ? "fused" : "coasted";
}

std::vector<const track::TrackRecord*> primary_records(std::span<const track::TrackRecord> records, int frames) {
  std::vector<const track::TrackRecord*> out(static_cast<std::size_t>(std::max(frames, 0)), nullptr);
  // track -> measurements used so far (the initiating one included). Track
  // ids are small non-negative integers (TrackManager counts them up from
  // 0), so a vector indexed by id; a map holds any other id.
  std::vector<int> associated_by_id;
  std::map<int, int> associated_other;
  auto associated = [&](int id) -> int& {
    constexpr int kIndexedIds = 1 << 16;
    if (id < 0 || id >= kIndexedIds) return associated_other[id];
    if (static_cast<std::size_t>(id) >= associated_by_id.size()) associated_by_id.resize(static_cast<std::size_t>(id) + 1, 0);
    return associated_by_id[static_cast<std::size_t>(id)];
  };
  std::vector<int> best_updates(out.size(), -1);
  for (const auto& r : records) {
    if (r.associated) ++associated(r.track);
    if (r.status != track::TrackStatus::confirmed || r.frame < 0 || r.frame >= frames) continue;
    const int updates = associated(r.track) - 1;  // Track::updates: after the initiating measurement
    auto& best = out[static_cast<std::size_t>(r.frame)];
    int& best_u = best_updates[static_cast<std::size_t>(r.frame)];
    if (!best || updates > best_u || (updates == best_u && r.track < best->track)) {
      best = &r;
      best_u = updates;
    }
  }
  return out;
}

MultistaticTracker::MultistaticTracker(const track::Predictor& predictor,
                                       const track::BidirectionalSmoother& two_filter, MultistaticConfig config)
    : predictor_(predictor.clone()),
      two_filter_(two_filter.with_fusion_options(fixed_size_factor(two_filter.fusion_options()))),
      fuser_(config.fusion, two_filter),
      config_(config) {
  if (config_.miss_max < 0) throw ConfigError("multi: miss_max must be >= 0");
}

std::vector<FusedPoint> MultistaticTracker::fuse_frames(std::span<const UnitTracks> units, int frames) const {
  std::vector<std::vector<const track::TrackRecord*>> primary;
  for (const auto& u : units) primary.push_back(primary_records(u.records, frames));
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
        p.refused.push_back({units[i].unit, TrackFuser::unusable(s).value_or("state is not finite")});
        continue;
      }
      estimates.push_back({units[i].unit, predictor_->predict(s, p.time_s)});
    }
    auto fused = fuser_.fuse(estimates);
    p.state = fused.state;
    p.units = std::move(fused.units);
    p.refused.insert(p.refused.end(), fused.refused.begin(), fused.refused.end());
    out.push_back(std::move(p));
  }
  return out;
}

track::GaussianState MultistaticTracker::update(const track::GaussianState& prediction,
                                                const track::GaussianState& fused) const {
  try {
    return config_.update == MultistaticUpdate::kalman ? two_filter_.fuse(prediction, fused)
                                                       : intersect(prediction, fused, two_filter_);
  } catch (const NumericalError&) {
    return fused;  // prediction and point cannot be combined: the point alone restarts the track
  }
}

std::vector<MultiTrackPoint> MultistaticTracker::filter(std::span<const FusedPoint> fused, bool backward) const {
  std::vector<MultiTrackPoint> out;
  out.reserve(fused.size());
  std::optional<track::GaussianState> state;
  int misses = 0;
  const std::size_t n = fused.size();
  for (std::size_t k = 0; k < n; ++k) {
    const FusedPoint& p = fused[backward ? n - 1 - k : k];
    if (p.state) {
      state = state ? update(predictor_->predict(*state, p.time_s), *p.state) : *p.state;
      misses = 0;
      out.push_back({p.frame, p.time_s, *state, static_cast<int>(p.units.size()), MultiTrackStatus::fused});
    } else if (state && misses < config_.miss_max) {
      state = track::GaussianState(predictor_->predict(*state, p.time_s));
      ++misses;
      out.push_back({p.frame, p.time_s, *state, 0, MultiTrackStatus::coasted});
    } else {
      state.reset();
    }
  }
  if (backward) std::reverse(out.begin(), out.end());
  return out;
}

std::vector<MultiTrackPoint> MultistaticTracker::combine(std::span<const MultiTrackPoint> forward,
                                                         std::span<const MultiTrackPoint> backward) const {
  // Both passes are in frame order with at most one point per frame
  // (filter's output, frames numbered from 0 by fuse_frames): index them by
  // frame, no map.
  int frames = 0;
  for (const auto& p : forward) frames = std::max(frames, p.frame + 1);
  for (const auto& p : backward) frames = std::max(frames, p.frame + 1);
  std::vector<const MultiTrackPoint*> fwd(static_cast<std::size_t>(frames), nullptr),
      bwd(static_cast<std::size_t>(frames), nullptr);
  for (const auto& p : forward) {
    if (p.frame < 0) throw InternalError("multi: combining points of a negative frame");
    fwd[static_cast<std::size_t>(p.frame)] = &p;
  }
  for (const auto& p : backward) {
    if (p.frame < 0) throw InternalError("multi: combining points of a negative frame");
    bwd[static_cast<std::size_t>(p.frame)] = &p;
  }
  std::vector<MultiTrackPoint> v;
  v.reserve(static_cast<std::size_t>(frames));
  for (int frame = 0; frame < frames; ++frame) {
    const MultiTrackPoint* f = fwd[static_cast<std::size_t>(frame)];
    if (!f) {
      if (const MultiTrackPoint* b = bwd[static_cast<std::size_t>(frame)]) v.push_back(*b);
      continue;
    }
    MultiTrackPoint c = *f;
    // The backward filter from the later frames only (as the unit smoother
    // takes it), so the point of this frame enters once with the Kalman rule.
    if (frame + 1 < frames) {
      if (const MultiTrackPoint* later = bwd[static_cast<std::size_t>(frame + 1)]) {
        const track::GaussianState b = predictor_->predict(later->state, f->time_s);
        c.state = update(f->state, b);
      }
    }
    v.push_back(c);
  }
  return v;
}

MultistaticResult MultistaticTracker::run(std::span<const UnitTracks> units, int frames) const {
  MultistaticResult r;
  r.fusion = config_.fusion;
  r.bidirectional = config_.bidirectional;
  r.fused = fuse_frames(units, frames);
  for (const auto& p : r.fused) r.frames_without_fused_point += p.state ? 0 : 1;
  r.forward = filter(r.fused, false);
  if (config_.bidirectional) r.smoothed = combine(r.forward, filter(r.fused, true));
  return r;
}

}  // namespace semta::multi
