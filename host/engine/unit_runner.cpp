#include "engine/unit_runner.hpp"

#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "engine/recording.hpp"
#include "engine/unit_frame_end.hpp"
#include "sim/error_curves.hpp"
#include "sim/range_offset_curve.hpp"
#include "sim/variance_model.hpp"
#include "sim/truth.hpp"
#include "sim/echo_table.hpp"
#include "track/beam_scheduler.hpp"
#include "track/mode_control.hpp"
#include "track/track_manager.hpp"

namespace semta::engine {

std::optional<sim::RangeOffsetCurve> range_offset_curve(const scenario::Scene& scene) {
  if (!scene.radar.range_off) return std::nullopt;
  auto curve = sim::RangeOffsetCurve::embedded();
  if (!curve)
    throw ConfigError("[radar] range_off = true: this build holds no range offset curve (" +
                      std::string(sim::RangeOffsetCurve::kEmbeddedName) + ")");
  return curve;
}

std::optional<measure::PeakSplitter> peak_splitter(const scenario::Scene& scene) {
  if (scene.radar.cluster_split != scenario::ClusterSplit::peaks) return std::nullopt;
  return measure::PeakSplitter(scene.radar.cluster_split_db);
}

UnitRunner::UnitRunner(const RunSetup& setup, dsp::DeviceChain* chain, const sim::RadarUnit& unit)
    : setup_(setup),
      chain_(chain),
      unit_(unit),
      echo_model_(setup.radar, setup.targets, setup.plan.per_element_synthesis),
      estimator_(setup.radar, sim::VarianceModel(setup.radar, sim::ErrorCurves::best_available()),
                 range_offset_curve(setup.scene)),
      splitter_(peak_splitter(setup.scene)) {}

dsp::FrameIntegration UnitRunner::integration_for(bool track_mode) const {
  switch (setup_.scene.radar.int_type) {
    case scenario::IntegrationType::binary: return dsp::FrameIntegration::binary;
    case scenario::IntegrationType::incoherent: return dsp::FrameIntegration::incoherent;
    case scenario::IntegrationType::automatic: break;
  }
  return track_mode ? dsp::FrameIntegration::incoherent : dsp::FrameIntegration::binary;
}

void UnitRunner::start(const RunOptions& options, UnitRecorder* recorder) {
  wall_.restart();
  options_ = &options;
  recorder_ = recorder;
  frames_ = setup_.clock.frames();
  frame_ = 0;
  result_ = UnitResult{};
  result_.unit = unit_;
  tracker_.emplace(unit_, setup_.tracker);
  scheduler_.emplace(track::search_sector(setup_.scene.radar));
  command_ = {track::RadarMode::search, scheduler_->next_angle(track::RadarMode::search, std::nullopt)};
}

bool UnitRunner::begin_frame() {
  const auto& scene = setup_.scene;
  const auto& radar = setup_.radar;
  const int f = frame_;
  if (options_->interrupted && options_->interrupted->load()) throw Interrupted("interrupted");
  const bool track_mode = command_.mode == track::RadarMode::track;
  integration_ = integration_for(track_mode);
  const bool incoherent = integration_ == dsp::FrameIntegration::incoherent;
  t_meas_ = setup_.clock.measurement_time(unit_.index, f, incoherent);
  const sim::TruthRow truth = sim::truth_at(unit_, f, t_meas_, setup_.targets.front().trajectory, radar,
                                            setup_.targets.front().ave_rcs_m2);
  result_.truth.push_back(truth);
  // fast_simulation skips a frame only when every target is below min_SNR.
  bool all_below_min_snr = truth.snr_db < scene.radar.min_SNR_db;
  for (std::size_t i = 1; i < setup_.targets.size(); ++i) {
    const auto& target = setup_.targets[i];
    sim::TruthRow row = sim::truth_at(unit_, f, t_meas_, target.trajectory, radar, target.ave_rcs_m2);
    row.target = target.index;
    all_below_min_snr = all_below_min_snr && row.snr_db < scene.radar.min_SNR_db;
    result_.more_truth.push_back(row);
  }

  double steer = command_.steer_angle_rad;
  if (scene.simulation.steering == scenario::Steering::truth) steer = truth.angle_rad;
  else if (scene.simulation.steering == scenario::Steering::fixed) steer = deg_to_rad(scene.simulation.steer_angle_deg);
  steer_ = steer;

  rec_ = FrameRecord{};
  rec_.frame = f;
  rec_.time_s = t_meas_;
  rec_.mode = command_.mode;
  rec_.steer_angle_rad = steer;
  recorded_frame_ = RecordedFrame{f, t_meas_, command_.mode, FrameIntegration::skipped, steer, {}, truth, {}};
  recorded_frame_.more_truth.assign(result_.more_truth.end() - static_cast<std::ptrdiff_t>(setup_.targets.size() - 1),
                                    result_.more_truth.end());
  first_measurement_ = result_.measurements.size();
  const bool skip = setup_.plan.fast_simulation && all_below_min_snr;
  if (skip) {
    rec_.integration = FrameIntegration::skipped;
    ++result_.frames_skipped;
    return false;
  }
  rec_.integration = recorded(integration_);
  recorded_frame_.integration = rec_.integration;
  const auto& array = echo_model_.array();
  beams_ = dsp::BeamSet{array.sum_weights(steer), {}};
  beams_.difference = array.difference_weights(beams_.sum);
  return true;
}

void UnitRunner::cpi_echo(int c, sim::CpiEcho& echo, sim::EchoTable& table) {
  ScopedStage s(result_.host_seconds, "echo model (host)");
  echo = echo_model_.cpi(unit_, setup_.clock.cpi_start(unit_.index, frame_, c), steer_);
  table = sim::build_echo_table(echo, setup_.radar);
}

dsp::NoiseCounter UnitRunner::noise(int c) const {
  return {setup_.key, static_cast<std::uint32_t>(unit_.index),
          static_cast<std::uint32_t>(frame_ * setup_.radar.cpi_per_frame + c)};
}

void UnitRunner::end_frame(const std::vector<dsp::DetectedCell>& cells) {
  const auto& radar = setup_.radar;
  const int f = frame_;
  if (rec_.integration != FrameIntegration::skipped) {
    result_.cpis += radar.cpi_per_frame;
    rec_.detected_cells = static_cast<int>(cells.size());
    std::vector<measure::Measurement> ms;
    {
      ScopedStage s(result_.host_seconds, "clustering + estimation (host)");
      const auto n_doppler = static_cast<std::size_t>(radar.n_p);
      const auto n_range = static_cast<std::size_t>(radar.samples_per_pri);
      const auto labels =
          splitter_ ? splitter_->split(cells, n_doppler, n_range) : clusterer_.label(cells, n_doppler, n_range);
      ms = estimator_.estimate(cells, labels, {steer_, setup_.plan.monopulse}, {unit_.index, f, t_meas_});
    }
    result_.measurements.insert(result_.measurements.end(), ms.begin(), ms.end());
  }
  rec_.measurements = static_cast<int>(result_.measurements.size() - first_measurement_);
  if (recorder_) recorder_->frame_done(recorded_frame_);
  {
    ScopedStage s(result_.host_seconds, "tracking (host)");
    tracker_->step(f, t_meas_, std::span(result_.measurements).subspan(first_measurement_));
    const double next_time = setup_.clock.measurement_time(unit_.index, f + 1, false);
    command_ = track::next_beam_command(*tracker_, modes_, *scheduler_, next_time);
  }
  result_.frames.push_back(rec_);
  report_frame_progress(options_->progress, setup_, f, frames_, t_meas_, result_, first_measurement_, *tracker_);
  ++frame_;
}

UnitResult UnitRunner::finish() {
  take_tracks(result_, setup_, *tracker_);
  result_.wall_s = wall_.seconds();
  return std::move(result_);
}

UnitResult UnitRunner::run(const RunOptions& options, std::optional<SavedFrame>* saved, UnitRecorder* recorder) {
  if (!chain_) throw Error("UnitRunner::run without a device chain");
  auto& chain = *chain_;
  const auto& scene = setup_.scene;
  const auto& plan = setup_.plan;
  const int n_cpi = setup_.radar.cpi_per_frame;
  start(options, recorder);
  while (!done()) {
    if (!begin_frame()) {
      end_frame({});
      continue;
    }
    const int f = frame_;
    const auto integration = integration_;
    const bool save_here = saved && f == scene.simulation.saved_frame && plan.write_h5;
    std::optional<SavedFrame> frame_save;
    if (save_here) {
      frame_save.emplace();
      frame_save->unit = unit_.index;
      frame_save->frame = f;
      frame_save->steer_angle_rad = steer_;
      frame_save->integration = integration;
      frame_save->tap.cpi_cubes = plan.h5_cubes;
    }
    dsp::FrameTap* tap = frame_save ? &frame_save->tap : nullptr;
    std::vector<std::complex<double>> basis;
    if (tap && tap->cpi_cubes && plan.element_cube) basis = echo_model_.array().noise_basis(beams_.sum, beams_.difference);
    chain.begin_frame(integration);
    for (int c = 0; c < n_cpi; ++c) {
      sim::CpiEcho echo;
      sim::EchoTable table;
      cpi_echo(c, echo, table);
      ScopedStage s(result_.host_seconds, "device submit (host)");
      const dsp::NoiseCounter counter = noise(c);
      if (recorder) {  // the beams leave the device only for the recording
        chain.form_beams(echo, table, beams_, basis, counter, c, tap);
        recorded_frame_.cpi_start_s.push_back(setup_.clock.cpi_start(unit_.index, f, c));
        recorder->cpi(recorded_frame_, c, chain.read_beams());
        chain.process_beams(c, tap);
      } else {
        chain.process_cpi(echo, table, beams_, basis, counter, c, tap);
      }
    }
    std::vector<dsp::DetectedCell> cells;
    {
      ScopedStage s(result_.host_seconds, "device wait + readback (host)");
      cells = chain.end_frame(tap);
    }
    if (frame_save) *saved = std::move(frame_save);
    end_frame(cells);
  }
  return finish();
}

}  // namespace semta::engine
