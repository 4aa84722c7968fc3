#include "engine/run.hpp"

#include <algorithm>
#include <thread>
#include <utility>

#include "cl/fft/backend_choice.hpp"
#include "core/constants.hpp"
#include "engine/run_setup.hpp"
#include "engine/recording.hpp"
#include "engine/no_simulation_run.hpp"
#include "engine/session.hpp"
#include "engine/stage_seconds.hpp"
#include "engine/concurrent_units.hpp"
#include "engine/unit_runner.hpp"
#include "multi/multistatic_setup.hpp"

namespace semta::engine {

int concurrent_lanes(const RunSetup& setup) { return setup.plan.unit_lanes; }

void add_multistatic(RunReport& report) {
  const auto& r = report.result;
  std::vector<std::vector<double>> times(r.units.size());
  std::vector<multi::UnitTracks> units;
  for (std::size_t i = 0; i < r.units.size(); ++i) {
    for (const auto& f : r.units[i].frames) times[i].push_back(f.time_s);
    units.push_back({r.units[i].unit.index, r.units[i].tracks, times[i]});
  }
  const auto tracker = multi::multistatic_tracker(r.scene, r.radar);
  report.multistatic = tracker.run(units, r.plan.frames);
  report.multistatic_errors = metrics::multistatic_errors(*report.multistatic, units, r.scene);
}

void add_tracking_metrics(RunReport& report) {
  const auto& r = report.result;
  const double c = r.scene.metrics.gospa_cutoff_m;
  report.tracking.clear();
  for (const auto& u : r.units)
    report.tracking.push_back(
        metrics::tracking_metrics(u.unit.index, metrics::unit_time_steps(u.truth, u.more_truth, u.tracks), c));
  report.multistatic_tracking.reset();
  if (report.multistatic)
    report.multistatic_tracking = metrics::tracking_metrics(
        metrics::kMultistaticTrackingUnit, metrics::multistatic_time_steps(*report.multistatic, r.scene), c);
}

void finish_report(RunReport& report, const RunSetup& setup) {
  RunResult& result = report.result;
  if (setup.plan.write_h5 || setup.plan.figures) {
    result.rcs_tables = setup.rcs.tabulate(setup.scene.rcs);
    for (int f = 0; f < setup.clock.frames(); ++f) {
      const double t = setup.clock.measurement_time(0, f, false);
      const auto s = setup.trajectory.at(t);
      result.trajectory_time_s.push_back(t);
      result.trajectory.push_back(
          {s.position.x(), s.position.y(), s.position.z(), s.velocity.x(), s.velocity.y(), s.velocity.z()});
    }
  }
  for (const auto& u : result.units) {
    std::vector<char> simulated;
    for (const auto& f : u.frames) simulated.push_back(f.integration != FrameIntegration::skipped);
    report.errors.push_back(metrics::unit_errors({u.unit, u.truth, u.measurements, u.tracks, u.smoothed, simulated, u.more_truth},
                                                 setup.radar, setup.tracker.target_altitude_m));
  }
  if (setup.plan.multistatic) add_multistatic(report);
  add_tracking_metrics(report);
}

dsp::ChainConfig chain_config(const RunSetup& s, cl::fft::FftBackend fft) {
  auto c = chain_config(s.plan, s.radar);
  c.fft = fft;
  return c;
}

RunReport run_scene(const scenario::Scene& scene, const RunOptions& options) {
  if (chain_variant(scene.simulation) == ChainVariant::no_simulation)
    return run_no_simulation(scene, options);  // no device session
  Session session(options.device, options.fft);
  return session.run(scene, options);
}

void Session::begin_report(RunResult& result, const RunSetup& setup, ShapeChain& shape, double setup_s) {
  auto& ctx = context();
  result.scene = setup.scene;
  result.plan = setup.plan;
  result.radar = setup.radar;
  result.device = ctx.device().name + " (" + ctx.device().platform_name + ")";
  result.target_altitude_m = setup.tracker.target_altitude_m;
  result.setup_s = setup_s + std::exchange(pending_setup_s_, 0.0);  // the session's own start, charged once
  result.fft_backend = std::string(cl::fft::backend_name(shape.backend));
  result.fft_measured = std::exchange(shape.fft_measured, false);
  result.fft_choice = shape.fft_choice;
  result.launch_tuning = shape.tuning_choice;
  result.setup_fft_choice_s = std::exchange(shape.fft_choice_s, 0.0);
  result.programs_built = static_cast<int>(ctx.programs().stats().builds - programs_built_reported_);
  result.programs_from_disk = static_cast<int>(ctx.programs().stats().disk_hits - programs_from_disk_reported_);
  programs_built_reported_ = ctx.programs().stats().builds;
  programs_from_disk_reported_ = ctx.programs().stats().disk_hits;
}

RunReport Session::run(const scenario::Scene& scene, const RunOptions& options) {
  if (chain_variant(scene.simulation) == ChainVariant::no_simulation)
    return run_no_simulation(scene, options);  // never touches the device
  (void)context();  // before the wall clock: its creation is charged below, once
  Stopwatch wall;
  const RunSetup setup(scene);
  RunReport report;
  RunResult& result = report.result;

  Stopwatch setup_watch;
  auto& shape = chain_for(setup, options);
  const int lanes = concurrent_lanes(setup);
  const auto chains = lane_chains(shape, setup, lanes);  // lanes past the first are made on first use
  const double context_s = pending_setup_s_;
  begin_report(result, setup, shape, setup_watch.seconds());
  auto run_unit = [&](dsp::DeviceChain& chain, const sim::RadarUnit& unit, const RunOptions& opts) {
    const auto before = chain.timer().seconds();
    const auto saturated_before = chain.saturations();
    UnitRunner runner(setup, chain, unit);
    const bool saved_unit = unit.index == scene.simulation.saved_unit && setup.plan.write_h5;
    std::unique_ptr<UnitRecorder> recorder;
    if (opts.recorder && setup.plan.sigmf)
      recorder = opts.recorder(unit, {setup.scene, setup.radar, setup.plan, result.fft_backend});
    auto u = runner.run(opts, saved_unit ? &result.saved : nullptr, recorder.get());
    u.device_seconds = stage_seconds_since(chain.timer().seconds(), before);
    for (int i = 0; i < dsp::kFxpStages; ++i) u.saturations[i] = chain.saturations()[i] - saturated_before[i];
    return u;
  };
  if (lanes == 1) {
    for (const auto& unit : setup.units) {
      result.units.push_back(run_unit(*chains[0], unit, options));
      if (options.unit_finished) options.unit_finished(result.units.back());
    }
  } else {
    result.units = run_units_concurrently(setup.units, chains, options, run_unit);
  }

  finish_report(report, setup);
  result.wall_s = wall.seconds() + context_s;
  return report;
}

}  // namespace semta::engine
