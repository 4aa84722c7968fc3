#pragma once
// What single-unit tracking takes from a scene.
#include "scenario/scene.hpp"
#include "sim/radar_parameters.hpp"
#include "track/updater.hpp"

namespace semta::track {

struct TrackerConfig {
  // The target altitude is known (trajectory.alt), not estimated: the state
  // is the ground-plane position and velocity, and the altitude turns a
  // (range, cone angle) measurement into a ground position.
  double target_altitude_m = 0;
  double sigma_v = 0;       // radar.sigma_v, q = sigma_v^2 (m^2/s^3)
  double max_vel_mps = 0;   // radar.max_vel: coarse gate and initial velocity variance
  double dist_thresh = 0;   // radar.dist_thresh: fine gate, Mahalanobis distance
  int miss_max = 1;         // radar.miss_max: consecutive misses before deletion
  int confirm_hits = 0;     // radar.confirm_hits: updates before confirmation
  double coarse_gate_sigmas = 3.0;  // range-noise margin of the coarse gate, in sigmas
  // false: a measurement inside some track's fine gate that lost the
  // association to a nearer pairing does not start a track (it is most
  // likely a second return of a tracked target, e.g. a split cluster);
  // true: every measurement that updated no track starts one.
  bool initiate_from_gated = false;
  // The parts the tracker is composed of (track/tracking_parts.hpp), one
  // scene word each.
  scenario::MotionModel motion_model = scenario::MotionModel::constant_velocity;
  scenario::GatingMethod gating = scenario::GatingMethod::range_mahalanobis;
  scenario::AssociationMethod association = scenario::AssociationMethod::nearest;
  // position_radial_velocity: the measured radial velocity as a second update
  // after the position (RadialVelocityUpdater); its Doppler axis is
  // unambiguous to +-lambda prf / 4.
  scenario::UpdateMethod update = scenario::UpdateMethod::position_radial_velocity;
  scenario::InitiationMethod initiation = scenario::InitiationMethod::single_point;
  scenario::DeletionMethod deletion = scenario::DeletionMethod::miss_count;
  double unambiguous_velocity_mps = 0;  // sim::RadarParameters::unambiguous_velocity_mps
  // Range glint correlation (track/glint_correlation.hpp): the target's
  // cross-range extent L (target.rcs.dim for the scatterer-ensemble model,
  // 0 for a constant-RCS point target) and the wavelength.
  double target_extent_m = 0;
  double wavelength_m = 0;
  KalmanUpdaterOptions updater;  // the numerical options of every Kalman update
};

// From the scene's keys and the radar derived from it (sim::derive_radar).
TrackerConfig tracker_config(const scenario::Scene& scene, const sim::RadarParameters& radar);

// Throws ConfigError naming the key that is out of range.
void validate(const TrackerConfig& config);

}  // namespace semta::track
