#pragma once
// The immutable pieces of a run that every unit shares: the scene, its
// radar, the tracker's configuration, the plan, the target models and the
// frame clock. Held in place (the echo model points into `targets`).
#include "core/philox.hpp"
#include "engine/plan.hpp"
#include "scenario/scene.hpp"
#include "sim/frame_clock.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/rcs_model.hpp"
#include "sim/scene_target.hpp"
#include "sim/trajectory.hpp"
#include "track/tracker_config.hpp"

namespace semta::engine {

struct RunSetup {
  explicit RunSetup(const scenario::Scene& s)
      : scene(s),
        radar(sim::derive_radar(s)),
        tracker(track::tracker_config(s, radar)),
        plan(make_plan(s)),
        key(philox_key(s.simulation)),
        trajectory(s.trajectory),
        rcs(s.rcs, key),
        targets(sim::make_targets(s, key)),
        units(sim::make_units(s.multi)),
        clock(radar, s.multi.simulation_time, s.multi.timing_jitter, key) {}
  RunSetup(const RunSetup&) = delete;
  RunSetup& operator=(const RunSetup&) = delete;

  scenario::Scene scene;
  sim::RadarParameters radar;
  track::TrackerConfig tracker;  // every unit's tracker; its target altitude is the one metrics use
  Plan plan;
  PhiloxKey key;
  sim::Trajectory trajectory;    // the first target's (the one of a one-target scene)
  sim::TargetRcsModel rcs;       // the first target's
  std::vector<sim::SceneTarget> targets;  // every target, the first first: what the echo and truth see
  std::vector<sim::RadarUnit> units;
  sim::FrameClock clock;
};

}  // namespace semta::engine
