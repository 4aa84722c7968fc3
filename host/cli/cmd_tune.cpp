// semta tune: measure the FFT backends for a scene's FFT shapes on a device
// and cache the fastest, so that later `semta run`s of scenes with those
// shapes use it without measuring (cl/fft/backend_choice.hpp); then measure
// each kernel family's work-group sizes for the scene's chain with that
// backend and cache the best (the tuning database, engine/launch_tuner.hpp),
// which `semta run`, `campaign` and `process` load for that device, driver
// and shape.
#include <unistd.h>

#include <iomanip>
#include <iostream>
#include <map>

#include "cl/context.hpp"
#include "cl/device.hpp"
#include "cl/fft/backend_choice.hpp"
#include "cli/commands.hpp"
#include "cli/scene_input.hpp"
#include "core/timing.hpp"
#include "dsp/precision.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/plan.hpp"
#include "engine/run_setup.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::cli {

namespace {

std::string group_name(std::size_t g) { return g == 0 ? "driver" : std::to_string(g); }

void print_launch_tuning(cl::ClContext& ctx, const scenario::Scene& scene, cl::fft::FftBackend fft) {
  Stopwatch watch;
  const engine::RunSetup setup(scene);
  engine::LaunchTuneOptions options;
  if (::isatty(STDERR_FILENO)) options.progress = [](std::string_view line) { std::cerr << "semta: kernels, " << line << "\n"; };
  const auto tuned = engine::tune_launches(ctx, setup, fft, options);
  std::cout << "work-group sizes (\"driver\": the driver chooses), median device ms per frame of the scene ("
            << options.repeats << " rounds, " << cl::group_size_candidates(ctx.device().max_work_group_size).size()
            << " sizes each):\n";
  std::map<std::string_view, std::pair<double, double>> family;  // default, tuned seconds
  for (const auto& t : tuned.record.timings) {
    const auto& info = cl::tuned_kernel_info(t.kernel);
    auto& f = family[info.family];
    f.first += t.default_s;
    f.second += t.best_s;
    std::cout << "  " << std::left << std::setw(20) << info.family << std::setw(24) << info.function << std::right
              << "default " << std::setw(6) << group_name(t.default_group) << std::fixed << std::setprecision(3)
              << std::setw(9) << t.default_s * 1e3 << " ms   tuned " << std::setw(6) << group_name(t.best_group)
              << std::setw(9) << t.best_s * 1e3 << " ms" << (t.best_group == t.default_group ? "  (= default)" : "")
              << "\n";
  }
  std::cout << "per family, default -> tuned:\n";
  for (const auto name : cl::tuned_families()) {
    const auto it = family.find(name);
    if (it == family.end()) continue;
    std::cout << "  " << std::left << std::setw(20) << name << std::right << std::fixed << std::setprecision(3)
              << std::setw(9) << it->second.first * 1e3 << " ms -> " << std::setw(9) << it->second.second * 1e3
              << " ms\n";
  }
  std::cout << "kernels measured in " << std::setprecision(1) << watch.seconds() << " s; ";
  if (tuned.cache_file.empty()) std::cout << "no cache directory, so later runs will not use it\n";
  else if (!tuned.written) std::cout << "could not write " << tuned.cache_file.string() << ", so later runs will not use it\n";
  else
    std::cout << "cached in " << tuned.cache_file.string()
              << ": `semta run`, `campaign` and `process` of a scene of this shape use it\n";
}

}  // namespace

int run_tune(const SceneOptions& opts, const std::string& device) {
  const auto scene = load_scene(opts);
  const auto radar = sim::derive_radar(scene);
  const auto plan = engine::make_plan(scene);
  const auto precision = plan.precision;
  Stopwatch watch;
  cl::ClContext ctx(cl::select_device(device));
  dsp::require_precision(precision, ctx.device());
  const auto layouts = engine::chain_fft_layouts(plan, radar);
  cl::fft::BackendSelectionOptions options;
  options.remeasure = true;
  if (::isatty(STDERR_FILENO))
    options.before_measuring = [] {
      std::cerr << "semta: planning and timing every FFT backend (VkFFT and clFFT compile their plans) ...\n";
    };
  const auto choice = cl::fft::choose_backend(ctx, layouts, "auto", options);
  std::cout << "semta tune: " << scene.source << " on " << ctx.device().name << " (" << ctx.device().platform_name
            << ")\nFFT layouts:";
  for (const auto& l : layouts) std::cout << "\n  " << l.describe();
  std::cout << "\nforward + inverse, median, summed over the layouts:\n";
  for (const auto& t : choice.selection.timings) {
    std::cout << "  " << std::left << std::setw(6) << cl::fft::backend_name(t.backend) << std::right;
    if (t.available)
      std::cout << std::fixed << std::setprecision(3) << std::setw(10) << t.seconds * 1e3 << " ms\n";
    else
      std::cout << "  not available: " << t.reason << "\n";
  }
  std::cout << "fastest: " << cl::fft::backend_name(choice.backend) << " (measured in " << std::fixed
            << std::setprecision(1) << watch.seconds() << " s); ";
  if (choice.selection.cache_file.empty())
    std::cout << "no cache directory, so later runs will not use it\n";
  else
    std::cout << "cached in " << choice.selection.cache_file.string()
              << ": `semta run` of a scene with these FFT shapes uses it\n";
  print_launch_tuning(ctx, scene, choice.backend);
  return 0;
}

}  // namespace semta::cli
