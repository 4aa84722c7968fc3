#include "track/beam_scheduler.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace semta::track {

SearchSector search_sector(const scenario::RadarSetup& radar) {
  return {deg_to_rad(radar.search_sector_deg[0]), deg_to_rad(radar.search_sector_deg[1]),
          deg_to_rad(radar.beamwidth_deg)};
}

BeamScheduler::BeamScheduler(const SearchSector& s) {
  const double limit = 0.5 * kPi;
  if (!(s.min_rad > -limit && s.min_rad <= s.max_rad && s.max_rad < limit))
    throw ConfigError("track: radar.search_sector_deg must satisfy -90 < min <= max < 90");
  if (!(s.beamwidth_rad > 0 && s.beamwidth_rad < kPi))
    throw ConfigError("track: radar.beamwidth_deg must be in (0, 180)");
  u_min_ = std::sin(s.min_rad);
  const double width = std::sin(s.max_rad) - u_min_;
  const double beam = 2.0 * std::sin(0.5 * s.beamwidth_rad);
  // The relative slack keeps a sector of exactly k beamwidths at k cells
  // when the ratio rounds to just above k.
  positions_ = std::max(1, static_cast<int>(std::ceil(width / beam * (1.0 - 1e-12))));
  cell_ = width / positions_;
}

double BeamScheduler::search_angle(int position) const {
  if (position < 0 || position >= positions_) throw InternalError("track: search position out of range");
  return std::asin(u_min_ + (position + 0.5) * cell_);
}

double BeamScheduler::next_angle(RadarMode mode, std::optional<double> tracked_angle_rad) {
  if (mode == RadarMode::track) {
    if (!tracked_angle_rad) throw InternalError("track: track mode needs a tracked angle");
    return *tracked_angle_rad;
  }
  const double angle = search_angle(next_);
  next_ = (next_ + 1) % positions_;
  return angle;
}

BeamCommand next_beam_command(const TrackManager& tracks, const ModeController& modes, BeamScheduler& scheduler,
                              double next_frame_time_s) {
  BeamCommand c;
  c.mode = modes.select(tracks);
  std::optional<double> tracked;
  if (const Track* t = modes.steered_track(tracks)) tracked = tracks.predicted_angle(*t, next_frame_time_s);
  c.steer_angle_rad = scheduler.next_angle(c.mode, tracked);
  return c;
}

}  // namespace semta::track
