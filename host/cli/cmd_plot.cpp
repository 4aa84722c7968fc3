// semta plot RUN_DIR [--only NAME...]: the figures of a run, after the fact,
// from the run directory alone.
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "cli/figures.hpp"
#include "cli/signals.hpp"
#include "core/errors.hpp"
#include "io/run_directory.hpp"
#include "scenario/loader.hpp"

namespace semta::cli {

int run_plot(const std::string& run_dir, const std::vector<std::string>& only, const std::vector<std::string>& formats) {
  SignalGuard signals;  // SIGINT/SIGTERM: semta.plot removes its half-written figure, we exit 130
  const std::filesystem::path dir(run_dir);
  if (!std::filesystem::is_directory(dir)) throw InputError(run_dir + ": not a directory (expected a run directory)");
  if (!std::filesystem::exists(dir / "scenario.toml") && std::filesystem::exists(dir / "summary.json")) {
    // A campaign directory: error against run time and against each sweep axis.
    const int status = make_figures(dir, only, formats.empty() ? std::vector<std::string>{"png"} : formats, std::cerr);
    if (status == 0 || status == 2) return status;
    throw IoError("semta plot: the figures failed for the campaign " + run_dir + " (exit " + std::to_string(status) + ")");
  }
  if (!std::filesystem::exists(dir / "scenario.toml") && std::filesystem::exists(dir / "bench.json")) {
    // A `semta bench` report: its roofline.
    const int status = make_bench_figures(dir, {}, std::cerr);
    if (status == 0 || status == 2) return status;
    throw IoError("semta plot: the roofline failed for the report " + run_dir + " (exit " + std::to_string(status) + ")");
  }
  if (!std::filesystem::exists(dir / "scenario.toml"))
    throw InputError(run_dir + ": no scenario.toml (expected a run directory written by `semta run`)");
  const auto scene = scenario::load_scene_file(dir / "scenario.toml");
  int status = 0;
  try {
    status = make_figures(dir, only, formats.empty() ? format_words(scene.simulation.save_format) : formats, std::cerr);
  } catch (const Interrupted& e) {
    io::RunDirectory::existing(dir).remove_temporaries();
    std::cerr << "semta: " << e.what() << "; the figures written before it are complete, no half-written one is left\n";
    return 130;
  }
  if (status == 0 || status == 2) return status;  // semta.plot said what was wrong in one line
  if (status == 3) return 1;                      // semta.plot named the missing module in one line
  throw IoError("semta plot: the figures failed (exit " + std::to_string(status) + ")");
}

}  // namespace semta::cli
