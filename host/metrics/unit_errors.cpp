#include "metrics/unit_errors.hpp"

#include <cmath>
#include <map>

#include "core/constants.hpp"
#include "sim/geometry.hpp"
#include "track/measurement_model.hpp"

namespace semta::metrics {
namespace {

struct TrackGeometry {
  double range_m, radial_velocity_mps, angle_rad;
};

TrackGeometry geometry_of(const sim::RadarUnit& unit, double x, double y, double vx, double vy, double alt) {
  const auto los = sim::line_of_sight(unit, {x, y, alt}, {vx, vy, 0.0});
  return {los.range_m, los.range_rate_mps, los.angle_rad};
}

// Velocity difference on the Doppler axis, which wraps every n_p bins.
double velocity_difference(double a, double b, const sim::RadarParameters& radar) {
  const double span = radar.n_p * radar.velocity_bin_mps;
  double d = std::fmod(a - b, span);
  if (d > span / 2) d -= span;
  if (d < -span / 2) d += span;
  return d;
}

// The truth of every target of a unit: target 0 in `truth`, the others per frame in `more_truth`.
class TargetTruth {
 public:
  explicit TargetTruth(const UnitOutcome& u)
      : u_(u), per_frame_(u.truth.empty() ? 0 : u.more_truth.size() / u.truth.size()) {}
  int targets() const { return 1 + static_cast<int>(per_frame_); }
  const sim::TruthRow& at(std::size_t frame, int target) const {
    if (target == 0) return u_.truth[frame];
    return u_.more_truth[frame * per_frame_ + static_cast<std::size_t>(target - 1)];
  }

 private:
  const UnitOutcome& u_;
  std::size_t per_frame_;
};

// Per frame and target, the confirmed track nearest to the target; rows in
// frame, then target, order.
void add_track_errors(std::span<const track::TrackRecord> records, ErrorSource source, const UnitOutcome& unit,
                      const TargetTruth& truth, double alt, RmseAccumulator& acc, std::vector<RmseAccumulator>* per_target,
                      std::vector<std::vector<char>>* on_target, std::vector<ErrorRow>& rows) {
  std::map<std::pair<int, int>, const track::TrackRecord*> best;  // (frame, target) -> nearest confirmed track
  std::map<std::pair<int, int>, double> best_d;
  for (const auto& r : records) {
    if (r.status != track::TrackStatus::confirmed) continue;
    if (r.frame < 0 || r.frame >= static_cast<int>(unit.truth.size())) continue;
    for (int j = 0; j < truth.targets(); ++j) {
      const auto& t = truth.at(static_cast<std::size_t>(r.frame), j);
      const double d = std::hypot(r.mean[0] - t.x_m, r.mean[1] - t.y_m);
      const std::pair<int, int> at{r.frame, j};
      if (!best.count(at) || d < best_d[at]) {
        best[at] = &r;
        best_d[at] = d;
      }
    }
  }
  for (const auto& [at, r] : best) {
    const auto [frame, j] = at;
    const auto& t = truth.at(static_cast<std::size_t>(frame), j);
    const auto g = geometry_of(unit.unit, r->mean[0], r->mean[1], r->mean[2], r->mean[3], alt);
    const bool on = best_d[at] <= kOnTargetDistanceM;
    const double dr = g.range_m - t.range_m, dv = g.radial_velocity_mps - t.radial_velocity_mps;
    const double da = g.angle_rad - t.angle_rad;
    rows.push_back({unit.unit.index, frame, t.time_s, source, r->track, on, dr, dv, da, best_d[at], on ? j : kNoTarget});
    if (!on) continue;
    acc.add(dr, dv, da, best_d[at]);
    if (per_target) (*per_target)[static_cast<std::size_t>(j)].add(dr, dv, da, best_d[at]);
    if (on_target) (*on_target)[static_cast<std::size_t>(j)][static_cast<std::size_t>(frame)] = 1;
  }
}

}  // namespace

std::string_view to_string(ErrorSource source) {
  switch (source) {
    case ErrorSource::measurement: return "measurement";
    case ErrorSource::track: return "track";
    case ErrorSource::track_smoothed: return "track_smoothed";
  }
  return "?";
}

void RmseAccumulator::add(double dr, double dv, double da, double dp) {
  ++n_;
  r_ += dr * dr;
  v_ += dv * dv;
  a_ += da * da;
  p_ += dp * dp;
}

ErrorSummary RmseAccumulator::summary() const {
  ErrorSummary s;
  s.samples = n_;
  if (n_ == 0) return s;
  s.rmse_range_m = std::sqrt(r_ / n_);
  s.rmse_radial_velocity_mps = std::sqrt(v_ / n_);
  s.rmse_angle_deg = rad_to_deg(std::sqrt(a_ / n_));
  s.rmse_position_m = std::sqrt(p_ / n_);
  return s;
}

UnitErrors unit_errors(const UnitOutcome& unit, const sim::RadarParameters& radar, double target_altitude_m) {
  UnitErrors e;
  e.unit = unit.unit.index;
  e.frames = static_cast<int>(unit.truth.size());
  const double alt = target_altitude_m;
  const track::ConvertedMeasurementModel model(unit.unit, alt);
  const TargetTruth truth(unit);
  const int n_targets = truth.targets();
  e.targets.resize(static_cast<std::size_t>(n_targets));
  for (int j = 0; j < n_targets; ++j) e.targets[static_cast<std::size_t>(j)].target = j;

  // Measurements against truth: each against the nearest target inside its
  // on-target window (distance in bins), or, when none is inside, the
  // nearest target as a false measurement.
  RmseAccumulator meas;
  std::vector<RmseAccumulator> meas_per_target(static_cast<std::size_t>(n_targets));
  std::vector<char> detected(unit.truth.size(), 0);
  std::vector<std::vector<char>> detected_target(static_cast<std::size_t>(n_targets),
                                                 std::vector<char>(unit.truth.size(), 0));
  for (std::size_t i = 0; i < unit.measurements.size(); ++i) {
    const auto& m = unit.measurements[i];
    const auto frame = static_cast<std::size_t>(m.frame);
    int scored = 0, inside = 0;
    bool scored_inside = false;
    double scored_bins = 0;
    for (int j = 0; j < n_targets; ++j) {
      const auto& t = truth.at(frame, j);
      const double r_bins = (m.range_m - t.range_m) / radar.range_bin_m;
      const double v_bins = velocity_difference(m.radial_velocity_mps, t.radial_velocity_mps, radar) / radar.velocity_bin_mps;
      const bool in = std::abs(m.range_m - t.range_m) <= kMeasurementRangeBins * radar.range_bin_m &&
                      std::abs(velocity_difference(m.radial_velocity_mps, t.radial_velocity_mps, radar)) <=
                          kMeasurementDopplerBins * radar.velocity_bin_mps;
      const double bins = r_bins * r_bins + v_bins * v_bins;
      if (in) {
        ++inside;
        detected_target[static_cast<std::size_t>(j)][frame] = 1;
      }
      if (j == 0 || (in && !scored_inside) || (in == scored_inside && bins < scored_bins)) {
        scored = j;
        scored_inside = in;
        scored_bins = bins;
      }
    }
    const auto& t = truth.at(frame, scored);
    const double dr = m.range_m - t.range_m;
    const double dv = velocity_difference(m.radial_velocity_mps, t.radial_velocity_mps, radar);
    const bool on = scored_inside;
    double da = std::nan(""), dp = std::nan("");
    if (m.angle_valid) {
      const auto p = model.position(m.range_m, m.angle_rad);
      da = m.angle_rad - t.angle_rad;
      dp = std::hypot(p[0] - t.x_m, p[1] - t.y_m);
    }
    e.rows.push_back({e.unit, m.frame, m.time_s, ErrorSource::measurement, static_cast<int>(i), on, dr, dv, da, dp,
                      on ? scored : kNoTarget});
    if (!on) {
      ++e.false_measurements;
      continue;
    }
    ++e.on_target_measurements;
    auto& te = e.targets[static_cast<std::size_t>(scored)];
    ++te.on_target_measurements;
    if (inside > 1)
      for (int j = 0; j < n_targets; ++j) {
        const auto& tj = truth.at(frame, j);
        const bool in = std::abs(m.range_m - tj.range_m) <= kMeasurementRangeBins * radar.range_bin_m &&
                        std::abs(velocity_difference(m.radial_velocity_mps, tj.radial_velocity_mps, radar)) <=
                            kMeasurementDopplerBins * radar.velocity_bin_mps;
        if (in) ++e.targets[static_cast<std::size_t>(j)].merged_measurements;
      }
    detected[frame] = 1;
    if (m.angle_valid) {
      meas.add(dr, dv, da, dp);
      meas_per_target[static_cast<std::size_t>(scored)].add(dr, dv, da, dp);
    }
  }
  e.measurement = meas.summary();
  for (std::size_t f = 0; f < unit.truth.size(); ++f) {
    const bool simulated = f < unit.frame_simulated.size() && unit.frame_simulated[f] != 0;
    e.frames_simulated += simulated;
    e.frames_detected += simulated && detected[f];
    if (simulated && unit.truth[f].snr_db > kHighSnrDb) {
      ++e.frames_high_snr;
      e.frames_high_snr_detected += detected[f];
    }
    for (int j = 0; j < n_targets; ++j) {
      auto& te = e.targets[static_cast<std::size_t>(j)];
      const char hit = detected_target[static_cast<std::size_t>(j)][f];
      te.frames_detected += simulated && hit;
      if (simulated && truth.at(f, j).snr_db > kHighSnrDb) {
        ++te.frames_high_snr;
        te.frames_high_snr_detected += hit;
      }
    }
  }
  for (int j = 0; j < n_targets; ++j)
    e.targets[static_cast<std::size_t>(j)].measurement = meas_per_target[static_cast<std::size_t>(j)].summary();
  e.false_per_100_frames = e.frames > 0 ? 100.0 * e.false_measurements / e.frames : 0;

  // Tracks against truth.
  RmseAccumulator trk, smooth;
  std::vector<RmseAccumulator> trk_per_target(static_cast<std::size_t>(n_targets));
  std::vector<std::vector<char>> on_target_of(static_cast<std::size_t>(n_targets),
                                              std::vector<char>(unit.truth.size(), 0));
  add_track_errors(unit.tracks, ErrorSource::track, unit, truth, alt, trk, &trk_per_target, &on_target_of, e.rows);
  e.track = trk.summary();
  if (!unit.smoothed.empty()) {
    add_track_errors(unit.smoothed, ErrorSource::track_smoothed, unit, truth, alt, smooth, nullptr, nullptr, e.rows);
    e.track_smoothed = smooth.summary();
  }
  std::vector<char> on_target(unit.truth.size(), 0);
  for (int j = 0; j < n_targets; ++j) {
    auto& te = e.targets[static_cast<std::size_t>(j)];
    te.track = trk_per_target[static_cast<std::size_t>(j)].summary();
    for (std::size_t f = 0; f < on_target.size(); ++f) {
      te.frames_with_track_on_target += on_target_of[static_cast<std::size_t>(j)][f];
      on_target[f] = on_target[f] || on_target_of[static_cast<std::size_t>(j)][f];
    }
  }
  int first = -1;
  for (std::size_t f = 0; f < on_target.size(); ++f) {
    e.frames_with_track_on_target += on_target[f];
    if (first < 0 && on_target[f]) first = static_cast<int>(f);
  }
  e.continuity = e.frames > 0 ? static_cast<double>(e.frames_with_track_on_target) / e.frames : 0;
  if (first >= 0) {
    e.first_track_on_target_s = unit.truth[static_cast<std::size_t>(first)].time_s;
    e.continuity_after_first = static_cast<double>(e.frames_with_track_on_target) / (e.frames - first);
  }
  return e;
}

}  // namespace semta::metrics
