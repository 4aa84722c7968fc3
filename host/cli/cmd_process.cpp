// semta process: SigMF recordings through range/Doppler processing, CFAR,
// integration, clustering, estimation, tracking and fusion (engine/replay.hpp);
// writes a run directory of detections, tracks and, when the recordings
// carry truth, errors and metrics.
#include <iomanip>
#include <iostream>
#include <memory>
#include <set>
#include <sstream>

#include "cl/fft/fft_plan.hpp"
#include "cli/text_format.hpp"
#include "cli/commands.hpp"
#include "cli/signals.hpp"
#include "core/errors.hpp"
#include "engine/replay.hpp"
#include "io/atomic_file.hpp"
#include "io/run_directory.hpp"
#include "io/run_writer.hpp"
#include "io/sigmf_reader.hpp"

namespace semta::cli {

int run_process(const std::vector<std::string>& recordings, const std::vector<std::string>& overrides,
                const std::string& out_dir, const std::string& device, const std::string& fft, bool plan_only) {
  SignalGuard signals;
  std::optional<io::RunDirectory> dir;
  try {
    if (recordings.empty()) throw InputError("semta process: expected at least one RECORDING.sigmf-meta");
    std::vector<std::unique_ptr<io::SigmfRecording>> opened;
    std::set<int> units;
    for (const auto& path : recordings) {
      opened.push_back(std::make_unique<io::SigmfRecording>(path, overrides));
      const auto& m = opened.back()->metadata();
      if (m.scene_object != opened.front()->metadata().scene_object)
        throw InputError(path + ": global.semta:scene: expected the scene of " + recordings.front() +
                         " (recordings processed together come from one run)");
      if (!units.insert(m.unit.index).second)
        throw InputError(path + ": global.semta:unit.index: expected a unit not given already, got " +
                         std::to_string(m.unit.index));
    }
    if (!fft.empty() && fft != "auto") (void)cl::fft::parse_backend(fft);
    engine::ReplayOptions options;
    options.device = device;
    options.interrupted = &signals.flag();
    // The backend the recording was processed with, so a rerun is the same arithmetic.
    const auto& recorded_fft = opened.front()->metadata().fft_backend;
    if (!fft.empty()) options.fft = fft;
    else if (!recorded_fft.empty()) options.fft = recorded_fft;
    if (options.fft && *options.fft != "auto") (void)cl::fft::parse_backend(*options.fft);

    auto scene = opened.front()->metadata().scene;
    scene.source = recordings.front();
    std::vector<engine::RecordedUnit*> sources;
    for (auto& r : opened) sources.push_back(r.get());
    if (plan_only) {
      bool truth = true;
      for (const auto* s : sources)
        for (const auto& f : s->frames()) truth = truth && f.truth.has_value();
      std::cout << engine::describe_plan(
          engine::make_recorded_plan(scene, static_cast<int>(sources.front()->frames().size()), truth), scene);
      return 0;
    }
    const auto report = engine::replay(scene, sources, options);
    io::throw_if_interrupted("after the last frame");

    const auto& r = report.result;
    const std::string stamp = scene.simulation.timestampfile ? io::utc_timestamp() : std::string();
    dir.emplace(out_dir.empty() ? "results" : out_dir, scene.simulation.filename + "_process", stamp);
    const bool truth = r.plan.error_estimation;
    io::write_scenario(*dir, r.scene);
    io::write_units(*dir, r);
    io::write_detections(*dir, r);
    if (r.plan.tracks_csv) io::write_tracks(*dir, r);
    if (r.plan.tracks_multi_csv && report.multistatic) io::write_tracks_multi(*dir, report);
    if (truth) {
      io::write_truth(*dir, r);
      io::write_errors(*dir, report);
      io::write_metrics(*dir, report);
    }
    std::cout << "semta process: " << recordings.size() << " recording(s) -> " << dir->path().string() << "\n";
    for (std::size_t i = 0; i < r.units.size(); ++i) {
      const auto& u = r.units[i];
      std::cout << "unit " << u.unit.index << ": " << u.frames.size() << " frames, " << u.cpis << " CPIs, "
                << u.measurements.size() << " measurements";
      if (truth) {
        const auto& e = report.errors[i];
        if (e.track.samples > 0)
          std::cout << ", track RMSE position " << fixed_decimals(e.track.rmse_position_m, 2) << " m, range "
                    << fixed_decimals(e.track.rmse_range_m, 2) << " m, velocity " << fixed_decimals(e.track.rmse_radial_velocity_mps, 2)
                    << " m/s, angle " << fixed_decimals(e.track.rmse_angle_deg, 3) << " deg";
        else
          std::cout << ", no track on target";
      } else {
        std::cout << " (no truth annotations: no errors)";
      }
      std::cout << ", " << fixed_decimals(u.wall_s, 2) << " s\n";
    }
    std::cout << "device " << r.device << ", FFT " << r.fft_backend << ", wall " << fixed_decimals(r.wall_s, 2) << " s\n";
    return 0;
  } catch (const Interrupted& e) {
    if (dir) dir->remove_temporaries();
    std::cerr << "semta: " << e.what() << "\n";
    return 130;
  } catch (...) {
    if (dir) dir->remove_temporaries();
    throw;
  }
}

}  // namespace semta::cli
