#include "engine/run.hpp"

#include "cl/context.hpp"
#include "cl/fft/fastest_backend.hpp"
#include "core/constants.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/run_setup.hpp"
#include "engine/unit_runner.hpp"
#include "multi/multistatic_setup.hpp"

namespace semta::engine {
namespace {

std::map<std::string, double> difference(const std::map<std::string, double>& after,
                                         const std::map<std::string, double>& before) {
  std::map<std::string, double> d;
  for (const auto& [k, v] : after) {
    auto it = before.find(k);
    d[k] = v - (it == before.end() ? 0.0 : it->second);
  }
  return d;
}

}  // namespace

void add_multistatic(RunReport& report) {
  const auto& r = report.result;
  std::vector<std::vector<double>> times(r.units.size());
  std::vector<multi::UnitTracks> units;
  for (std::size_t i = 0; i < r.units.size(); ++i) {
    for (const auto& f : r.units[i].frames) times[i].push_back(f.time_s);
    units.push_back({r.units[i].unit.index, r.units[i].tracks, times[i]});
  }
  const auto tracker = multi::multistatic_tracker(r.scene);
  report.multistatic = tracker.run(units, r.plan.frames);
  report.multistatic_errors = metrics::multistatic_errors(*report.multistatic, units, r.scene);
}

dsp::ChainConfig chain_config(const RunSetup& s, cl::fft::FftBackend fft) {
  dsp::ChainConfig c;
  c.radar = s.radar;
  c.setup = s.scene.radar;
  c.tables = s.plan.per_element_synthesis ? s.radar.n_ant : 1;
  c.scatterers = s.plan.scatterers;
  c.per_element = s.plan.per_element_synthesis;
  c.element_cube = s.plan.element_cube;
  c.cfar = s.plan.cfar;
  c.binary = s.plan.binary_integration;
  c.incoherent = s.plan.incoherent_integration;
  c.precision = s.plan.sample_is_double ? dsp::Precision::fp64 : dsp::Precision::single;
  c.fft = fft;
  return c;
}

RunReport run_scene(const scenario::Scene& scene, const RunOptions& options) {
  Stopwatch wall;
  const RunSetup setup(scene);
  RunReport report;
  RunResult& result = report.result;
  result.scene = scene;
  result.plan = setup.plan;
  result.radar = setup.radar;

  cl::ClContext ctx(cl::select_device(options.device));
  result.device = ctx.device().name + " (" + ctx.device().platform_name + ")";
  const auto precision = setup.plan.sample_is_double ? dsp::Precision::fp64 : dsp::Precision::single;
  dsp::require_precision(precision, ctx.device());
  cl::fft::FftBackend backend;
  if (options.fft) {
    backend = cl::fft::parse_backend(*options.fft);
  } else {
    const auto layouts = dsp::RangeDopplerProcessor::fft_layouts(setup.radar, precision);
    const auto choice = cl::fft::select_fastest_backend(ctx, layouts);
    backend = choice.backend;
    result.fft_measured = choice.measured;
  }
  result.fft_backend = std::string(cl::fft::backend_name(backend));

  dsp::DeviceChain chain(ctx, chain_config(setup, backend));
  for (const auto& unit : setup.units) {
    const auto before = chain.timer().seconds();
    UnitRunner runner(setup, chain, unit);
    const bool saved_unit = unit.index == scene.simulation.saved_unit && setup.plan.write_h5;
    auto u = runner.run(options, saved_unit ? &result.saved : nullptr);
    u.device_seconds = difference(chain.timer().seconds(), before);
    result.units.push_back(std::move(u));
    if (options.unit_finished) options.unit_finished(result.units.back());
  }

  if (setup.plan.write_h5 || setup.plan.figures) {
    result.rcs_tables = setup.rcs.tabulate(scene.rcs);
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
    for (const auto& f : u.frames) simulated.push_back(f.integration != "skipped");
    report.errors.push_back(metrics::unit_errors({u.unit, u.truth, u.measurements, u.tracks, u.smoothed, simulated},
                                                 scene, setup.radar));
  }
  if (setup.plan.multistatic) add_multistatic(report);
  result.wall_s = wall.seconds();
  return report;
}

}  // namespace semta::engine
