#include "sim/truth.hpp"

#include "core/constants.hpp"
#include "sim/radar_equation.hpp"
#include "sim/rcs_model.hpp"

namespace semta::sim {

TruthRow truth_at(const RadarUnit& unit, int frame, double t, const Trajectory& trajectory,
                  const RadarParameters& radar, double ave_rcs_m2) {
  const auto s = trajectory.at(t);
  const auto los = line_of_sight(unit, s.position, s.velocity);
  TruthRow row;
  row.unit = unit.index;
  row.frame = frame;
  row.time_s = t;
  row.x_m = s.position.x();
  row.y_m = s.position.y();
  row.z_m = s.position.z();
  row.vx_mps = s.velocity.x();
  row.vy_mps = s.velocity.y();
  row.range_m = los.range_m;
  row.radial_velocity_mps = los.range_rate_mps;
  row.angle_rad = los.angle_rad;
  row.aspect_rad = TargetRcsModel::aspect_rad(s.velocity, unit.position - s.position);
  row.snr_db = power_to_db(radar_equation_snr(radar, ave_rcs_m2, los.range_m));
  return row;
}

}  // namespace semta::sim
