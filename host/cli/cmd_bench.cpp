// semta bench [SCENE] [--device ID] [--out DIR] [--compare REPORT ...]: the
// kernel benchmark report of a scene's own chain on one device
// (perf/kernel_bench.hpp): DIR/bench.json (docs/bench-report.md) and the
// roofline figure DIR/figures/benchRoofline.png, drawn beside the reports
// given with --compare (other devices or drivers).
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "cl/context.hpp"
#include "cl/device.hpp"
#include "cli/commands.hpp"
#include "cli/figures.hpp"
#include "cli/scene_input.hpp"
#include "cli/signals.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"
#include "perf/kernel_bench.hpp"

namespace semta::cli {
namespace {

void print_summary(const perf::KernelBenchReport& r, const nlohmann::json& j, const std::filesystem::path& file) {
  std::cout << "semta bench: " << r.scene << " on " << r.device << " (" << r.platform << ", " << r.driver << ")\n"
            << "FFT backend " << r.fft_backend << " (its FFTs are not in the table); " << r.launch_tuning << "\n"
            << std::fixed << std::setprecision(2) << "ceilings: copy " << r.ceilings.copy_bytes_per_s * 1e-9
            << " GB/s (read + written), fp32 FMA peak " << r.ceilings.fma_flops * 1e-9 << " GFLOP/s\n"
            << "per frame (" << r.rounds << " frames, median; a frame = " << r.integrations.size()
            << " integration(s) of " << r.shape.cpis_per_frame << " CPIs):\n";
  for (const auto& k : j["kernels"]) {
    std::cout << "  " << std::left << std::setw(20) << k["family"].get<std::string>() << std::setw(24)
              << k["kernel"].get<std::string>() << std::right << std::setw(9) << std::setprecision(3)
              << k["seconds_per_frame"].get<double>() * 1e3 << " ms";
    if (k.contains("bytes_per_s"))
      std::cout << std::setw(9) << std::setprecision(2) << k["bytes_per_s"].get<double>() * 1e-9 << " GB/s ("
                << std::setw(5) << std::setprecision(1) << 100 * k["fraction_of_copy_bandwidth"].get<double>()
                << "%)" << std::setw(9) << std::setprecision(2) << k["ops_per_s"].get<double>() * 1e-9
                << " Gop/s (" << std::setw(5) << std::setprecision(1) << 100 * k["fraction_of_fma_peak"].get<double>()
                << "%)";
    else
      std::cout << "   no cost model";
    std::cout << "\n";
  }
  std::cout << "wrote " << file.string() << "\n";
}

}  // namespace

int run_bench(const SceneOptions& opts, const std::string& device, const std::string& out_dir, const std::string& fft,
              const std::vector<std::string>& compare, int frames) {
  SignalGuard signals;
  for (const auto& c : compare) {
    const std::filesystem::path p(c);
    if (!std::filesystem::is_regular_file(p) && !std::filesystem::is_regular_file(p / "bench.json"))
      throw InputError("--compare " + c + ": no bench.json there (expected a `semta bench` report or its directory)");
  }
  const auto scene = load_scene(opts);
  cl::ClContext ctx(cl::select_device(device));
  perf::KernelBenchOptions options;
  options.rounds = frames;
  options.fft = fft;
  const auto report = perf::run_kernel_bench(ctx, scene, options);
  const auto j = perf::report_json(report);
  const std::filesystem::path dir(out_dir.empty() ? "results/bench" : out_dir);
  std::filesystem::create_directories(dir);
  const auto file = dir / "bench.json";
  io::write_file_atomic(file, j.dump(2) + "\n");
  print_summary(report, j, file);
  const int status = make_bench_figures(dir, compare, std::cout);
  if (status == 0) return 0;
  if (status == 2) return 2;  // semta.plot said what was wrong in one line
  if (status == 3) return 1;  // it named the missing module
  throw IoError("semta bench: the roofline figure failed (exit " + std::to_string(status) + ")");
}

}  // namespace semta::cli
