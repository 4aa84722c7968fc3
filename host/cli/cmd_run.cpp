// semta run: simulate and process a scene, write the run directory, print
// a summary of accuracy against what it cost.
#include "io/fixed_point_metrics.hpp"
#include <unistd.h>

#include <algorithm>
#include <cctype>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <optional>
#include <sstream>

#include "cl/device.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cli/text_format.hpp"
#include "cli/alert.hpp"
#include "cli/commands.hpp"
#include "cli/figures.hpp"
#include "cli/progress.hpp"
#include "cli/run_post.hpp"
#include "cli/scene_input.hpp"
#include "cli/signals.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "engine/plan.hpp"
#include "engine/run.hpp"
#include "engine/no_simulation_run.hpp"
#include "io/run_directory.hpp"
#include "io/atomic_file.hpp"
#include "io/run_writer.hpp"
#include "io/sigmf_writer.hpp"
#include "scenario/limits_text.hpp"
#include "scenario/schema.hpp"

namespace semta::cli {
namespace {

void print_summary(const engine::RunReport& report, const io::RunDirectory& dir, std::ostream& out) {
  const auto& r = report.result;
  out << "semta run: " << r.scene.source << " -> " << dir.path().string() << "\n";
  out << "device " << r.device << ", FFT " << r.fft_backend << " (" << r.fft_choice << "), setup "
      << fixed_decimals(r.setup_s, 2) << " s, " << r.units.size() << " unit(s), "
            << (r.units.empty() ? 0 : r.units.front().frames.size()) << " frames each, wall "
            << fixed_decimals(r.wall_s, 2) << " s\n";
  out << "unit  track RMSE: position   range  velocity  angle    continuity  first track  measurements  "
               "false/100fr  real-time\n";
  for (std::size_t i = 0; i < r.units.size(); ++i) {
    const auto& u = r.units[i];
    const auto& e = report.errors[i];
    // No sample (no track on target): "n/a", never an RMSE of 0.
    const bool any = e.track.samples > 0;
    auto rmse = [any](double v, int digits, const char* unit) { return any ? fixed_decimals(v, digits) + unit : std::string("n/a"); };
    out << std::setw(4) << u.unit.index << "  " << std::setw(21) << rmse(e.track.rmse_position_m, 2, " m")
              << std::setw(8) << rmse(e.track.rmse_range_m, 2, " m") << std::setw(11)
              << rmse(e.track.rmse_radial_velocity_mps, 2, " m/s") << std::setw(10)
              << rmse(e.track.rmse_angle_deg, 3, " deg") << std::setw(9) << fixed_decimals(100 * e.continuity, 1) << " %"
              << std::setw(10)
              << (e.first_track_on_target_s ? fixed_decimals(*e.first_track_on_target_s, 2) + " s" : std::string("none"))
              << std::setw(14) << u.measurements.size() << std::setw(13) << fixed_decimals(e.false_per_100_frames, 2)
              << std::setw(10) << fixed_decimals(u.wall_s > 0 ? r.scene.multi.simulation_time / u.wall_s : 0, 2) << "x\n";
  }
  if (report.multistatic_errors) {
    const auto& m = *report.multistatic_errors;
    out << "multi " << std::setw(18) << fixed_decimals(m.track.rmse_position_m, 2) << " m" << std::setw(17)
        << fixed_decimals(m.track.rmse_velocity_mps, 2) << " m/s" << std::setw(19) << fixed_decimals(100 * m.continuity, 1) << " %"
        << std::setw(10) << (m.first_track_on_target_s ? fixed_decimals(*m.first_track_on_target_s, 2) + " s" : std::string("none"))
        << "   fusion " << multi::to_string(report.multistatic->fusion)
        << (report.multistatic->bidirectional ? ", bidirectional" : "") << ", NEES " << fixed_decimals(m.track.nees.mean_state, 2)
        << " (4 expected), " << m.frames_without_fused_point << " frame(s) without a fused point\n";
  }
}


// --seed as typed: an integer in the range of [simulation] seed, digits
// only ("-5", "", "0x10", "1e3" are refused, never ignored or converted).
std::string checked_seed(const std::string& text) {
  scenario::Scene probe;
  const auto schema = scenario::bind_schema(probe);
  const auto spec = std::find_if(schema.begin(), schema.end(),
                                 [](const scenario::KeySpec& k) { return k.section == "simulation" && k.name == "seed"; });
  const auto& limits = spec->limits;
  const std::string expected = "expected an integer" + scenario::limits_text(limits) + " (overrides [simulation] seed)";
  const std::string shown = text.empty() ? std::string("nothing") : "\"" + text.substr(0, 40) + "\"";
  const bool digits = !text.empty() && text.size() <= 20 &&
                      std::all_of(text.begin(), text.end(), [](unsigned char c) { return std::isdigit(c) != 0; });
  if (!digits) throw InputError("--seed " + (text.empty() ? std::string("''") : text.substr(0, 40)) + ": " + expected + ", got " + shown);
  const long double v = std::stold(text);
  if ((limits.min && v < *limits.min) || (limits.max && v > *limits.max))
    throw InputError("--seed " + text + ": " + expected + ", got " + text);
  return text;
}

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const auto& f : names) s += (s.empty() ? "" : ", ") + f;
  return s.empty() ? "nothing" : s;
}

}  // namespace

int run_run(const SceneOptions& opts_in, const std::string& out_dir, const std::string& device, const std::string& fft,
            const std::string& post_url, const std::string& token_file, const std::optional<std::string>& seed) {
  // From the first moment on, SIGINT/SIGTERM only set a flag that every
  // phase polls: loading, device and kernel setup, the frame loop, each file
  // commit and the figures. Each ends in exit 130 and one line.
  SignalGuard signals;
  std::optional<io::RunDirectory> dir;
  try {
    SceneOptions opts = opts_in;
    if (seed) opts.overrides.push_back("simulation.seed=" + checked_seed(*seed));
    const auto scene = load_scene(opts);
    const std::string post_to = !post_url.empty() ? post_url : scene.simulation.server_IP;
    std::optional<RunPoster> poster;
    if (!post_to.empty()) poster.emplace(post_to, token_file);

    // Bad flags, and anything the scene makes impossible (the plan's
    // closest approach), fail before anything is written.
    if (engine::chain_variant(scene.simulation) == engine::ChainVariant::no_simulation)
      (void)engine::no_simulation_curves(scene);  // no device: the curves instead
    else (void)cl::select_device(device);
    if (!fft.empty() && fft != "auto") (void)cl::fft::parse_backend(fft);
    if (const auto plan = engine::make_plan(scene); !plan.outside_curves_warning.empty())
      std::cerr << "semta: warning: " << plan.outside_curves_warning << "\n";
    io::throw_if_interrupted("before the run started");

    const std::string stamp = scene.simulation.timestampfile ? io::utc_timestamp() : std::string();
    dir.emplace(out_dir.empty() ? "results" : out_dir, scene.simulation.filename, stamp);
    if (poster) poster->send_earlier(dir->path().parent_path(), std::cerr);
    io::write_scenario(*dir, scene);
    ProgressPrinter progress(scene.simulation.readout, ::isatty(STDERR_FILENO) != 0);
    engine::RunOptions options;
    options.device = device;
    if (!fft.empty()) options.fft = fft;
    options.interrupted = &signals.flag();
    options.progress = &progress;
    if (poster) poster->attach(options, scene, dir->path(), std::cerr);
    std::optional<io::SigmfRecordings> recordings;  // save_sigmf
    if (scene.simulation.save_sigmf) options.recorder = recordings.emplace(*dir, scene.simulation.filename).factory();
    const auto report = engine::run_scene(scene, options);
    progress.finish();
    if (poster) poster->finish(dir->path(), std::cerr);
    io::throw_if_interrupted("after the last frame");
    io::write_run(*dir, report);
    if (recordings) recordings->commit();
    if (report.result.plan.figures && make_figures(dir->path(), {}, format_words(scene.simulation.save_format), std::cerr) != 0)
      throw IoError("save_figs: the figures (semta.plot) failed for " + dir->path().string() +
                    " (the run's other files are complete; it said why above)");
    std::ostringstream summary;
    print_summary(report, *dir, summary);
    if (const auto line = io::fixed_point_summary(report.result)) summary << *line << "\n";
    std::cout << summary.str() << std::flush;
    if (const auto warning = io::fixed_point_warning(report.result)) std::cerr << *warning << "\n";
    if (scene.simulation.send_alert) {
      io::throw_if_interrupted("before sending the alert");
      send_alert({scene.simulation.alert_address, "semta run finished: " + dir->path().filename().string(),
                  summary.str(), scene.simulation.attach_zip ? dir->path() : std::filesystem::path()},
                 std::cerr);
    }
    if (signals.interrupted()) {
      std::cerr << "semta: interrupted after the run was complete; kept everything in " << dir->path().string() << "\n";
      return 130;
    }
    return 0;
  } catch (const Interrupted& e) {
    if (!dir) {
      std::cerr << "semta: " << e.what() << "; nothing was written\n";
      return 130;
    }
    dir->remove_temporaries();
    std::cerr << "semta: " << e.what() << "; nothing half-written is left. Kept in " << dir->path().string() << ": "
              << joined(dir->kept_files()) << "\n";
    return 130;
  } catch (...) {
    if (dir) dir->remove_temporaries();
    throw;
  }
}

}  // namespace semta::cli
