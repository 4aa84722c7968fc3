#include "engine/unit_runner.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "engine/recording.hpp"
#include "sim/error_curves.hpp"
#include "sim/range_offset_curve.hpp"
#include "sim/variance_model.hpp"
#include "sim/truth.hpp"
#include "sim/echo_table.hpp"
#include "track/beam_scheduler.hpp"
#include "track/mode_control.hpp"
#include "track/track_manager.hpp"

namespace semta::engine {
namespace {

const measure::Measurement* nearest(const std::vector<measure::Measurement>& ms, std::size_t from, const sim::TruthRow& t) {
  const measure::Measurement* best = nullptr;
  double best_d = 0;
  for (std::size_t i = from; i < ms.size(); ++i) {
    const double d = std::abs(ms[i].range_m - t.range_m);
    if (!best || d < best_d) {
      best = &ms[i];
      best_d = d;
    }
  }
  return best;
}

}  // namespace

std::optional<sim::RangeOffsetCurve> range_offset_curve(const scenario::Scene& scene) {
  if (!scene.radar.range_off) return std::nullopt;
  auto curve = sim::RangeOffsetCurve::embedded();
  if (!curve)
    throw ConfigError("[radar] range_off = true: this build holds no range offset curve (" +
                      std::string(sim::RangeOffsetCurve::kEmbeddedName) + ")");
  return curve;
}

UnitRunner::UnitRunner(const RunSetup& setup, dsp::DeviceChain& chain, const sim::RadarUnit& unit)
    : setup_(setup),
      chain_(chain),
      unit_(unit),
      echo_model_(setup.radar, setup.trajectory, setup.rcs, setup.plan.per_element_synthesis),
      estimator_(setup.radar, sim::VarianceModel(setup.radar, sim::ErrorCurves::best_available()),
                 range_offset_curve(setup.scene)) {}

dsp::FrameIntegration UnitRunner::integration_for(bool track_mode) const {
  switch (setup_.scene.radar.int_type) {
    case scenario::IntegrationType::binary: return dsp::FrameIntegration::binary;
    case scenario::IntegrationType::incoherent: return dsp::FrameIntegration::incoherent;
    case scenario::IntegrationType::automatic: break;
  }
  return track_mode ? dsp::FrameIntegration::incoherent : dsp::FrameIntegration::binary;
}

UnitResult UnitRunner::run(const RunOptions& options, std::optional<SavedFrame>* saved, UnitRecorder* recorder) {
  Stopwatch wall;
  const auto& scene = setup_.scene;
  const auto& radar = setup_.radar;
  const auto& plan = setup_.plan;
  const int frames = setup_.clock.frames();
  const int n_cpi = radar.cpi_per_frame;
  const double ave_rcs = db_to_power(scene.rcs.ave_rcs_dbsm);
  const auto steering = scene.simulation.steering;

  UnitResult result;
  result.unit = unit_;
  track::TrackManager tracker(unit_, setup_.tracker);
  const track::ModeController modes;
  track::BeamScheduler scheduler(track::search_sector(scene.radar));
  track::BeamCommand command{track::RadarMode::search, scheduler.next_angle(track::RadarMode::search, std::nullopt)};
  const auto& array = echo_model_.array();

  for (int f = 0; f < frames; ++f) {
    if (options.interrupted && options.interrupted->load()) throw Interrupted("interrupted");
    const bool track_mode = command.mode == track::RadarMode::track;
    const auto integration = integration_for(track_mode);
    const bool incoherent = integration == dsp::FrameIntegration::incoherent;
    const double t_meas = setup_.clock.measurement_time(unit_.index, f, incoherent);
    const sim::TruthRow truth = sim::truth_at(unit_, f, t_meas, setup_.trajectory, radar, ave_rcs);
    result.truth.push_back(truth);

    double steer = command.steer_angle_rad;
    if (steering == scenario::Steering::truth) steer = truth.angle_rad;
    else if (steering == scenario::Steering::fixed) steer = deg_to_rad(scene.simulation.steer_angle_deg);

    FrameRecord rec;
    rec.frame = f;
    rec.time_s = t_meas;
    rec.mode = command.mode;
    rec.steer_angle_rad = steer;
    RecordedFrame recorded_frame{f, t_meas, command.mode, FrameIntegration::skipped, steer, {}, truth};
    const std::size_t first_measurement = result.measurements.size();
    const bool skip = plan.fast_simulation && truth.snr_db < scene.radar.min_SNR_db;
    if (skip) {
      rec.integration = FrameIntegration::skipped;
      ++result.frames_skipped;
    } else {
      rec.integration = recorded(integration);
      recorded_frame.integration = rec.integration;
      const bool save_here = saved && f == scene.simulation.saved_frame && plan.write_h5;
      std::optional<SavedFrame> frame_save;
      if (save_here) {
        frame_save.emplace();
        frame_save->unit = unit_.index;
        frame_save->frame = f;
        frame_save->steer_angle_rad = steer;
        frame_save->integration = integration;
        frame_save->tap.cpi_cubes = plan.h5_cubes;
      }
      dsp::FrameTap* tap = frame_save ? &frame_save->tap : nullptr;
      dsp::BeamSet beams{array.sum_weights(steer), {}};
      beams.difference = array.difference_weights(beams.sum);
      std::vector<std::complex<double>> basis;
      if (tap && tap->cpi_cubes && plan.element_cube) basis = array.noise_basis(beams.sum, beams.difference);
      chain_.begin_frame(integration);
      for (int c = 0; c < n_cpi; ++c) {
        sim::CpiEcho echo;
        sim::EchoTable table;
        {
          ScopedStage s(result.host_seconds, "echo model (host)");
          echo = echo_model_.cpi(unit_, setup_.clock.cpi_start(unit_.index, f, c), steer);
          table = sim::build_echo_table(echo, radar);
        }
        ScopedStage s(result.host_seconds, "device submit (host)");
        const dsp::NoiseCounter noise{setup_.key, static_cast<std::uint32_t>(unit_.index),
                                      static_cast<std::uint32_t>(f * n_cpi + c)};
        if (recorder) {  // the beams leave the device only for the recording
          chain_.form_beams(echo, table, beams, basis, noise, c, tap);
          recorded_frame.cpi_start_s.push_back(setup_.clock.cpi_start(unit_.index, f, c));
          recorder->cpi(recorded_frame, c, chain_.read_beams());
          chain_.process_beams(c, tap);
        } else {
          chain_.process_cpi(echo, table, beams, basis, noise, c, tap);
        }
        ++result.cpis;
      }
      std::vector<dsp::DetectedCell> cells;
      {
        ScopedStage s(result.host_seconds, "device wait + readback (host)");
        cells = chain_.end_frame(tap);
      }
      rec.detected_cells = static_cast<int>(cells.size());
      std::vector<measure::Measurement> ms;
      {
        ScopedStage s(result.host_seconds, "clustering + estimation (host)");
        const auto labels = clusterer_.label(cells, static_cast<std::size_t>(radar.n_p),
                                             static_cast<std::size_t>(radar.samples_per_pri));
        ms = estimator_.estimate(cells, labels, {steer, plan.monopulse}, {unit_.index, f, t_meas});
      }
      result.measurements.insert(result.measurements.end(), ms.begin(), ms.end());
      if (frame_save) *saved = std::move(frame_save);
    }
    rec.measurements = static_cast<int>(result.measurements.size() - first_measurement);
    if (recorder) recorder->frame_done(recorded_frame);
    {
      ScopedStage s(result.host_seconds, "tracking (host)");
      tracker.step(f, t_meas, std::span(result.measurements).subspan(first_measurement));
      const double next_time = setup_.clock.measurement_time(unit_.index, f + 1, false);
      const auto next = track::next_beam_command(tracker, modes, scheduler, next_time);
      command = next;
    }
    result.frames.push_back(rec);
    if (options.progress) {
      FrameProgress p;
      p.unit = unit_.index;
      p.units = static_cast<int>(setup_.units.size());
      p.frame = f;
      p.frames = frames;
      p.sim_time_s = t_meas;
      p.simulation_time_s = scene.multi.simulation_time;
      p.record = &result.frames.back();
      p.truth = &result.truth.back();
      p.best_measurement = nearest(result.measurements, first_measurement, truth);
      const auto* primary = tracker.primary_track();
      p.track = primary && !tracker.history().empty() ? &tracker.history().back() : nullptr;
      options.progress->frame_done(p);
    }
  }
  {
    ScopedStage s(result.host_seconds, "tracking (host)");
    result.tracks = tracker.history();
    if (plan.bidirectional_single) result.smoothed = tracker.smoothed_history();
  }
  result.wall_s = wall.seconds();
  return result;
}

}  // namespace semta::engine
