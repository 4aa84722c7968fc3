#pragma once
// Where the beam points next frame (the seed's BeamSteeringUpdate). In track
// mode: at the followed track's predicted cone angle at the next frame's
// time. In search mode: the next of a fixed set of beam positions across the
// search sector, one per frame, wrapping around.
//
// Search positions are laid out in sine space (u = sin(angle)), where the
// beam pattern of a uniform line array shifts without changing its width
// when it is steered (Van Trees 2002, "Optimum Array Processing", ch. 2),
// while in angle it widens as 1 / cos(angle): the sector
// [sin(min), sin(max)] is split into n = ceil(width / (2 sin(bw / 2)))
// equal cells, each at most one beamwidth wide, and the beam points at
// their centres in turn. The scan continues where it left off when the unit
// returns to search. Phase quantisation of the weights is done elsewhere:
// this returns the requested angle.
#include <optional>

#include "scenario/scene.hpp"
#include "track/mode_control.hpp"

namespace semta::track {

struct SearchSector {
  double min_rad = 0;
  double max_rad = 0;
  double beamwidth_rad = 0;
};

// radar.search_sector_deg and radar.beamwidth_deg, in radians.
SearchSector search_sector(const scenario::RadarSetup& radar);

class BeamScheduler {
 public:
  // Throws ConfigError unless -90 < min <= max < 90 deg and beamwidth > 0.
  explicit BeamScheduler(const SearchSector& sector);

  int search_positions() const { return positions_; }
  double search_angle(int position) const;
  int next_search_position() const { return next_; }

  // Track mode takes the tracked angle (InternalError without one);
  // search mode returns the next search position and advances the scan.
  double next_angle(RadarMode mode, std::optional<double> tracked_angle_rad);

 private:
  double u_min_;
  double cell_;
  int positions_;
  int next_ = 0;
};

// The feedback of one frame to the next: the mode and the steering angle.
struct BeamCommand {
  RadarMode mode = RadarMode::search;
  double steer_angle_rad = 0;
};

BeamCommand next_beam_command(const TrackManager& tracks, const ModeController& modes, BeamScheduler& scheduler,
                              double next_frame_time_s);

}  // namespace semta::track
