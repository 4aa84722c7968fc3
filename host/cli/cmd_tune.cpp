// semta tune: measure the FFT backends for a scene's FFT shapes on a device
// and cache the fastest, so that later `semta run`s of scenes with those
// shapes use it without measuring (cl/fft/backend_choice.hpp).
#include <unistd.h>

#include <iomanip>
#include <iostream>

#include "cl/context.hpp"
#include "cl/device.hpp"
#include "cl/fft/backend_choice.hpp"
#include "cli/commands.hpp"
#include "cli/scene_input.hpp"
#include "core/timing.hpp"
#include "dsp/precision.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/plan.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::cli {

int run_tune(const SceneOptions& opts, const std::string& device) {
  const auto scene = load_scene(opts);
  const auto radar = sim::derive_radar(scene);
  const auto plan = engine::make_plan(scene);
  const auto precision = plan.precision;
  Stopwatch watch;
  cl::ClContext ctx(cl::select_device(device));
  dsp::require_precision(precision, ctx.device());
  const auto layouts = engine::chain_fft_layouts(plan, radar, scene);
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
  return 0;
}

}  // namespace semta::cli
