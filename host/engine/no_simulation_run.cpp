#include "engine/no_simulation_run.hpp"

#include <fstream>
#include <sstream>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "engine/range_glint_sequence.hpp"
#include "engine/run_setup.hpp"
#include "engine/unit_frame_end.hpp"
#include "sim/detection_simulator.hpp"
#include "sim/error_curves.hpp"
#include "track/beam_scheduler.hpp"
#include "track/mode_control.hpp"
#include "track/track_manager.hpp"

namespace semta::engine {
namespace {

std::optional<std::string> read_optional(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("error reading curve file " + file.string());
  return text.str();
}

// The measured-error curves: simulation.curves/measured_variance.csv when
// the directory has one, else the built-in ones (the tracker's too).
sim::ErrorCurves error_curves(const scenario::Scene& scene) {
  if (!scene.simulation.curves.empty()) {
    const auto file = std::filesystem::path(scene.simulation.curves) / "measured_variance.csv";
    if (const auto text = read_optional(file)) return sim::ErrorCurves::parse(*text, file.string());
  }
  return sim::ErrorCurves::best_available();
}

// The raw centroid range bias (the range offset curve), added to every drawn
// range; range_off = true then removes it as the chain's estimator does.
std::optional<sim::RangeOffsetCurve> raw_range_offset(const scenario::Scene& scene) {
  if (!scene.simulation.curves.empty()) {
    const auto file = std::filesystem::path(scene.simulation.curves) / "range_offset.csv";
    if (const auto text = read_optional(file)) return sim::RangeOffsetCurve::parse(*text, file.string());
  }
  return sim::RangeOffsetCurve::embedded();
}

sim::CurveIntegration integration_for(const scenario::Scene& scene, bool track_mode) {
  switch (scene.radar.int_type) {
    case scenario::IntegrationType::binary: return sim::CurveIntegration::search;
    case scenario::IntegrationType::incoherent: return sim::CurveIntegration::track;
    case scenario::IntegrationType::automatic: break;
  }
  return track_mode ? sim::CurveIntegration::track : sim::CurveIntegration::search;
}

UnitResult run_unit(const RunSetup& setup, const sim::RadarUnit& unit, const sim::DetectionSimulator& detections,
                    const std::vector<sim::EffectiveSnr>& target_snr, const RunOptions& options) {
  Stopwatch wall;
  const auto& scene = setup.scene;
  const int frames = setup.clock.frames();
  const double ave_rcs = db_to_power(scene.rcs.ave_rcs_dbsm);
  UnitResult result;
  result.unit = unit;
  track::TrackManager tracker(unit, setup.tracker);
  const track::ModeController modes;
  track::BeamScheduler scheduler(track::search_sector(scene.radar));
  track::BeamCommand command{track::RadarMode::search, scheduler.next_angle(track::RadarMode::search, std::nullopt)};
  // The glint with the tracker's own extent and wavelength, so its correlation time is the one the filter assumes.
  RangeGlintSequence glint(unit, setup.trajectory, detections.range_glint_var(), setup.tracker.target_extent_m,
                           setup.tracker.wavelength_m, setup.key);
  std::vector<RangeGlintSequence> more_glint;  // targets 1..: each its own sequence
  for (std::size_t i = 1; i < setup.targets.size(); ++i) {
    const auto& rcs = scenario::scene_targets(scene)[i].rcs;
    more_glint.emplace_back(unit, setup.targets[i].trajectory, detections.range_glint_var(),
                            rcs.rcs_model == scenario::RcsModelType::model ? rcs.dim : 0.0, setup.tracker.wavelength_m,
                            setup.key, static_cast<int>(i));
  }
  for (int f = 0; f < frames; ++f) {
    if (options.interrupted && options.interrupted->load()) throw Interrupted("interrupted");
    const auto integration = integration_for(scene, command.mode == track::RadarMode::track);
    const bool incoherent = integration == sim::CurveIntegration::track;
    const double t_meas = setup.clock.measurement_time(unit.index, f, incoherent);
    const sim::TruthRow truth = sim::truth_at(unit, f, t_meas, setup.trajectory, setup.radar, ave_rcs);
    result.truth.push_back(truth);
    for (std::size_t i = 1; i < setup.targets.size(); ++i) {
      sim::TruthRow row = sim::truth_at(unit, f, t_meas, setup.targets[i].trajectory, setup.radar, setup.targets[i].ave_rcs_m2);
      row.target = setup.targets[i].index;
      result.more_truth.push_back(row);
    }
    double steer = command.steer_angle_rad;
    if (scene.simulation.steering == scenario::Steering::truth) steer = truth.angle_rad;
    else if (scene.simulation.steering == scenario::Steering::fixed) steer = deg_to_rad(scene.simulation.steer_angle_deg);
    FrameRecord rec;
    rec.frame = f;
    rec.time_s = t_meas;
    rec.mode = command.mode;
    rec.steer_angle_rad = steer;
    rec.integration = incoherent ? FrameIntegration::incoherent : FrameIntegration::binary;
    const std::size_t first = result.measurements.size();
    {
      ScopedStage s(result.host_seconds, "detection simulator (host)");
      const double range_glint = glint.next(f, t_meas);
      const sim::FrameDraw draw{integration, steer, setup.plan.monopulse, range_glint};
      std::vector<measure::Measurement> ms;
      if (more_glint.empty()) {
        ms = detections.frame(unit, truth, draw);
      } else {
        std::vector<sim::TargetInFrame> in_frame = {{&result.truth.back(), &target_snr.front(), range_glint}};
        const std::size_t first_row = result.more_truth.size() - more_glint.size();
        for (std::size_t i = 0; i < more_glint.size(); ++i)
          in_frame.push_back({&result.more_truth[first_row + i], &target_snr[i + 1], more_glint[i].next(f, t_meas)});
        ms = detections.frame(unit, in_frame, draw);
      }
      result.measurements.insert(result.measurements.end(), ms.begin(), ms.end());
    }
    rec.measurements = static_cast<int>(result.measurements.size() - first);
    rec.detected_cells = 0;
    for (std::size_t k = first; k < result.measurements.size(); ++k) rec.detected_cells += result.measurements[k].cells;
    {
      ScopedStage s(result.host_seconds, "tracking (host)");
      tracker.step(f, t_meas, std::span(result.measurements).subspan(first));
      command = track::next_beam_command(tracker, modes, scheduler, setup.clock.measurement_time(unit.index, f + 1, false));
    }
    result.frames.push_back(rec);
    report_frame_progress(options.progress, setup, f, frames, t_meas, result, first, tracker);
  }
  take_tracks(result, setup, tracker);
  result.wall_s = wall.seconds();
  return result;
}

}  // namespace

sim::DetectionCurves no_simulation_curves(const scenario::Scene& scene) {
  return sim::DetectionCurves::load(scene.simulation.curves, scene);
}

RunReport run_no_simulation(const scenario::Scene& scene, const RunOptions& options) {
  Stopwatch wall;
  Stopwatch setup_watch;
  const RunSetup setup(scene);
  RunReport report;
  RunResult& result = report.result;
  result.scene = scene;
  result.plan = setup.plan;
  result.radar = setup.radar;
  result.device = "none (no_simulation: no OpenCL context)";
  result.fft_backend = "none";
  result.fft_choice = "no_simulation: no FFT";
  result.target_altitude_m = setup.tracker.target_altitude_m;
  std::vector<sim::EffectiveSnr> target_snr;
  for (const auto& t : setup.targets) target_snr.emplace_back(setup.radar, t.trajectory, t.rcs, t.ave_rcs_m2);
  const sim::DetectionSimulator detections(
      setup.radar, sim::EffectiveSnr(setup.radar, setup.trajectory, setup.rcs, db_to_power(scene.rcs.ave_rcs_dbsm)),
      no_simulation_curves(scene), sim::VarianceModel(setup.radar, error_curves(scene)), raw_range_offset(scene),
      scene.radar.range_off, setup.key);
  result.setup_s = setup_watch.seconds();
  for (const auto& unit : setup.units) {
    result.units.push_back(run_unit(setup, unit, detections, target_snr, options));
    if (options.unit_finished) options.unit_finished(result.units.back());
  }
  finish_report(report, setup);  // every frame's detections were drawn: none is "skipped"
  result.wall_s = wall.seconds();
  return report;
}

}  // namespace semta::engine
