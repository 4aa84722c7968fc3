#include "engine/truth_span.hpp"

#include <algorithm>

#include "core/constants.hpp"
#include "core/philox.hpp"
#include "engine/plan.hpp"
#include "sim/frame_clock.hpp"
#include "sim/geometry.hpp"
#include "sim/trajectory.hpp"
#include "sim/truth.hpp"

namespace semta::engine {

std::vector<UnitTruthSpan> truth_spans(const scenario::Scene& scene, const sim::RadarParameters& radar) {
  const auto key = philox_key(scene.simulation);
  const sim::FrameClock clock(radar, scene.multi.simulation_time, scene.multi.timing_jitter, key);
  std::vector<std::pair<sim::Trajectory, double>> targets;  // trajectory, average RCS (m^2)
  for (const auto& t : scenario::scene_targets(scene)) targets.emplace_back(sim::Trajectory(t.trajectory), db_to_power(t.rcs.ave_rcs_dbsm));
  std::vector<UnitTruthSpan> spans;
  for (const auto& unit : sim::make_units(scene.multi)) {
    UnitTruthSpan s;
    s.unit = unit.index;
    bool first = true;
    for (int f = 0; f < clock.frames(); ++f)
      for (const bool incoherent : {false, true}) {
        const double t = clock.measurement_time(unit.index, f, incoherent);
        for (const auto& [trajectory, rcs] : targets) {
          const auto row = sim::truth_at(unit, f, t, trajectory, radar, rcs);
          if (first) {
            s.snr_db = {row.snr_db, row.snr_db}, s.range_m = {row.range_m, row.range_m};
            first = false;
          }
          s.snr_db = {std::min(s.snr_db.lo, row.snr_db), std::max(s.snr_db.hi, row.snr_db)};
          s.range_m = {std::min(s.range_m.lo, row.range_m), std::max(s.range_m.hi, row.range_m)};
        }
      }
    spans.push_back(s);
  }
  return spans;
}

}  // namespace semta::engine
