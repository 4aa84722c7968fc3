#include "engine/run.hpp"

#include "cl/context.hpp"
#include "cl/fft/backend_choice.hpp"
#include "core/constants.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/run_setup.hpp"
#include "engine/unit_runner.hpp"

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

dsp::ChainConfig chain_config(const RunSetup& s, cl::fft::FftBackend fft) {
  auto c = chain_config(s.plan, s.radar, s.scene);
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
  const auto precision = setup.plan.precision;
  dsp::require_precision(precision, ctx.device());
  if (options.progress)
    ctx.programs().set_build_notice(
        [&](std::string_view) { options.progress->setup_step("compiling kernels for this device, once"); });
  Stopwatch fft_watch;
  cl::fft::BackendSelectionOptions fft_options;
  if (options.progress)
    fft_options.before_measuring = [&] {
      options.progress->setup_step("measuring the FFT backends for this FFT shape, once (--fft fftw skips it)");
    };
  const auto layouts = dsp::RangeDopplerProcessor::fft_layouts(setup.radar, precision);
  const auto choice = cl::fft::choose_backend(ctx, layouts, options.fft.value_or(""), fft_options);
  const auto backend = choice.backend;
  result.fft_measured = choice.reason == cl::fft::BackendChoiceReason::measured;
  result.fft_choice = std::string(cl::fft::describe(choice.reason));
  result.fft_backend = std::string(cl::fft::backend_name(backend));
  result.setup_fft_choice_s = fft_watch.seconds();

  dsp::DeviceChain chain(ctx, chain_config(setup, backend));
  result.setup_s = wall.seconds();
  result.programs_built = ctx.programs().stats().builds;
  result.programs_from_disk = ctx.programs().stats().disk_hits;
  for (const auto& unit : setup.units) {
    const auto before = chain.timer().seconds();
    UnitRunner runner(setup, chain, unit);
    const bool saved_unit = unit.index == scene.simulation.saved_unit && setup.plan.write_h5;
    auto u = runner.run(options, saved_unit ? &result.saved : nullptr);
    u.device_seconds = difference(chain.timer().seconds(), before);
    result.units.push_back(std::move(u));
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
    for (const auto& f : u.frames) simulated.push_back(f.integration != FrameIntegration::skipped);
    report.errors.push_back(metrics::unit_errors({u.unit, u.truth, u.measurements, u.tracks, u.smoothed, simulated},
                                                 scene, setup.radar));
  }
  result.wall_s = wall.seconds();
  return report;
}

}  // namespace semta::engine
