#pragma once
// Ground truth of a frame for one unit (truth.csv).
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/trajectory.hpp"

namespace semta::sim {

// truth.csv: a true target seen from one unit at a frame's measurement time.
struct TruthRow {
  int unit = 0, frame = 0;
  int target = 0;  // index of the target in the scene (truth.csv `target` writes its name)
  double time_s = 0;
  double x_m = 0, y_m = 0, z_m = 0, vx_mps = 0, vy_mps = 0;
  double range_m = 0, radial_velocity_mps = 0, angle_rad = 0;
  double aspect_rad = 0;  // of the line of sight to the unit, TargetRcsModel::aspect_rad (run.h5 only)
  double snr_db = 0;  // radar-equation SNR of one CPI for ave_rcs, beam on target (CalculateSNR)
};

TruthRow truth_at(const RadarUnit& unit, int frame, double time_s, const Trajectory& trajectory,
                  const RadarParameters& radar, double ave_rcs_m2);

}  // namespace semta::sim
