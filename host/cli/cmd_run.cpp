// semta run: simulate and process a scene, write the run directory, print
// a summary of accuracy against what it cost.
#include <unistd.h>

#include <atomic>
#include <csignal>
#include <cstdio>
#include <iomanip>
#include <iostream>
#include <sstream>

#include "cl/device.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cli/alert.hpp"
#include "cli/commands.hpp"
#include "cli/figures.hpp"
#include "cli/progress.hpp"
#include "cli/run_post.hpp"
#include "cli/scene_input.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "engine/run.hpp"
#include "io/run_directory.hpp"
#include "io/run_writer.hpp"

namespace semta::cli {
namespace {

// The one piece of process-wide mutable state: a signal handler can only
// reach a global, and it only ever sets this flag, which the frame loop polls.
std::atomic<bool> g_interrupted{false};

extern "C" void on_signal(int) { g_interrupted.store(true); }

class SignalGuard {
 public:
  SignalGuard() {
    struct sigaction sa {};
    sa.sa_handler = on_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~SignalGuard() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

void print_summary(const engine::RunReport& report, const io::RunDirectory& dir, std::ostream& out) {
  const auto& r = report.result;
  out << "semta run: " << r.scene.source << " -> " << dir.path().string() << "\n";
  out << "device " << r.device << ", FFT " << r.fft_backend << ", " << r.units.size() << " unit(s), "
            << (r.units.empty() ? 0 : r.units.front().frames.size()) << " frames each, wall "
            << fixed(r.wall_s, 2) << " s\n";
  out << "unit  track RMSE: position   range  velocity  angle    continuity  first track  measurements  "
               "false/100fr  real-time\n";
  for (std::size_t i = 0; i < r.units.size(); ++i) {
    const auto& u = r.units[i];
    const auto& e = report.errors[i];
    out << std::setw(4) << u.unit.index << "  " << std::setw(19) << fixed(e.track.rmse_position_m, 2) << " m"
              << std::setw(6) << fixed(e.track.rmse_range_m, 2) << " m" << std::setw(7)
              << fixed(e.track.rmse_radial_velocity_mps, 2) << " m/s" << std::setw(6)
              << fixed(e.track.rmse_angle_deg, 3) << " deg" << std::setw(9) << fixed(100 * e.continuity, 1) << " %"
              << std::setw(10)
              << (e.first_track_on_target_s ? fixed(*e.first_track_on_target_s, 2) + " s" : std::string("none"))
              << std::setw(14) << u.measurements.size() << std::setw(13) << fixed(e.false_per_100_frames, 2)
              << std::setw(10) << fixed(u.wall_s > 0 ? r.scene.multi.simulation_time / u.wall_s : 0, 2) << "x\n";
  }
  if (report.multistatic_errors) {
    const auto& m = *report.multistatic_errors;
    out << "multi " << std::setw(18) << fixed(m.track.rmse_position_m, 2) << " m" << std::setw(17)
        << fixed(m.track.rmse_velocity_mps, 2) << " m/s" << std::setw(19) << fixed(100 * m.continuity, 1) << " %"
        << std::setw(10) << (m.first_track_on_target_s ? fixed(*m.first_track_on_target_s, 2) + " s" : std::string("none"))
        << "   fusion " << multi::to_string(report.multistatic->fusion)
        << (report.multistatic->bidirectional ? ", bidirectional" : "") << ", NEES " << fixed(m.track.nees.mean_state, 2)
        << " (4 expected), " << m.frames_without_fused_point << " frame(s) without a fused point\n";
  }
}

}  // namespace

int run_run(const SceneOptions& opts_in, const std::string& out_dir, const std::string& device, const std::string& fft,
            const std::string& post_url, const std::string& token_file, std::int64_t seed) {
  SceneOptions opts = opts_in;
  if (seed >= 0) opts.overrides.push_back("simulation.seed=" + std::to_string(seed));
  const auto scene = load_scene(opts);
  const std::string post_to = !post_url.empty() ? post_url : scene.simulation.server_IP;
  std::optional<RunPoster> poster;
  if (!post_to.empty()) poster.emplace(post_to, token_file);

  // Bad flags fail before anything is written.
  (void)cl::select_device(device);
  if (!fft.empty()) (void)cl::fft::parse_backend(fft);

  SignalGuard signals;
  g_interrupted.store(false);
  const std::string stamp = scene.simulation.timestampfile ? io::utc_timestamp() : std::string();
  const io::RunDirectory dir(out_dir.empty() ? "results" : out_dir, scene.simulation.filename, stamp);
  if (poster) poster->send_earlier(dir.path().parent_path(), std::cerr);
  try {
    io::write_scenario(dir, scene);
    ProgressPrinter progress(scene.simulation.readout, ::isatty(STDERR_FILENO) != 0);
    engine::RunOptions options;
    options.device = device;
    if (!fft.empty()) options.fft = fft;
    options.interrupted = &g_interrupted;
    options.progress = &progress;
    if (poster) poster->attach(options, scene, dir.path(), std::cerr);
    const auto report = engine::run_scene(scene, options);
    progress.finish();
    if (poster) poster->finish(dir.path(), std::cerr);
    if (g_interrupted.load()) throw Interrupted("interrupted");
    io::write_run(dir, report);
    if (report.result.plan.figures && make_figures(dir.path(), {}, scene.simulation.save_format, std::cerr) != 0)
      throw IoError("save_figs: scripts/plot.py failed for " + dir.path().string() +
                    " (the run's other files are complete; scripts/setup.sh installs numpy, h5py and matplotlib)");
    std::ostringstream summary;
    print_summary(report, dir, summary);
    std::cout << summary.str();
    if (scene.simulation.send_alert)
      send_alert({scene.simulation.alert_address, "semta run finished: " + dir.path().filename().string(),
                  summary.str(), scene.simulation.attach_zip ? dir.path() : std::filesystem::path()},
                 std::cerr);
    return 0;
  } catch (const Interrupted&) {
    dir.remove_temporaries();
    std::string kept;
    for (const auto& f : dir.kept_files()) kept += (kept.empty() ? "" : ", ") + f;
    std::cerr << "semta: interrupted; nothing half-written is left. Kept in " << dir.path().string() << ": "
              << (kept.empty() ? "nothing" : kept) << "\n";
    return 130;
  } catch (...) {
    dir.remove_temporaries();
    throw;
  }
}

}  // namespace semta::cli
