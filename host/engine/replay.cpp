#include "engine/replay.hpp"

#include <future>
#include <iostream>
#include <utility>

#include "cl/device.hpp"
#include "cl/fft/backend_choice.hpp"
#include "core/errors.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/unit_runner.hpp"
#include "measure/clustering.hpp"
#include "measure/estimator.hpp"
#include "multi/multistatic_setup.hpp"
#include "sim/error_curves.hpp"
#include "sim/variance_model.hpp"
#include "track/track_manager.hpp"
#include "track/tracker_config.hpp"

namespace semta::engine {
namespace {

dsp::FrameIntegration chain_integration(FrameIntegration i) {
  return i == FrameIntegration::incoherent ? dsp::FrameIntegration::incoherent : dsp::FrameIntegration::binary;
}

// The recording's CPIs in processing order, each read one step ahead on a
// helper thread: while the device processes CPI k (and while the host
// waits for a frame's detections, clusters and tracks), CPI k+1 is read and
// converted into the other of two buffers. One read in flight at a time, in
// order, so a bad sample is reported at the CPI it belongs to, as before.
class ReadAhead {
 public:
  ReadAhead(RecordedUnit& source, int cpi_per_frame) : source_(source) {
    const auto& frames = source.frames();
    for (std::size_t i = 0; i < frames.size(); ++i)
      if (frames[i].integration != FrameIntegration::skipped)
        for (int c = 0; c < cpi_per_frame; ++c) order_.push_back({i, c});
    start(0);
  }
  ~ReadAhead() {
    if (pending_.valid()) pending_.wait();  // the helper writes into buffers_: done before they go
  }
  ReadAhead(const ReadAhead&) = delete;
  ReadAhead& operator=(const ReadAhead&) = delete;

  // The beams of CPI `cpi` of frame `index` (the next in order); the one after is started.
  const std::vector<unsigned char>& next(std::size_t index, int cpi) {
    if (next_ >= order_.size() || order_[next_] != std::pair{index, cpi})
      throw Error("replay: CPI read out of order");  // the loop below asks in order_'s order
    pending_.get();  // rethrows the reader's InputError
    const std::size_t slot = next_ % 2;
    start(++next_);
    return buffers_[slot];
  }

 private:
  void start(std::size_t k) {
    if (k >= order_.size()) return;
    pending_ = std::async(std::launch::async, [this, k] { source_.read_cpi(order_[k].first, order_[k].second, buffers_[k % 2]); });
  }

  RecordedUnit& source_;
  std::vector<std::pair<std::size_t, int>> order_;
  std::size_t next_ = 0;
  std::vector<unsigned char> buffers_[2];
  std::future<void> pending_;
};

// One unit's frames: the loop of UnitRunner::run from the beams on, with the
// recorded steering in place of the beam command.
UnitResult replay_unit(RecordedUnit& source, dsp::DeviceChain& chain, const RunResult& run,
                       const track::TrackerConfig& tracker_config, const ReplayOptions& options) {
  Stopwatch wall;
  const auto& radar = run.radar;
  UnitResult result;
  result.unit = source.unit();
  measure::Clusterer clusterer;
  auto splitter = peak_splitter(run.scene);
  measure::CentroidEstimator estimator(radar, sim::VarianceModel(radar, sim::ErrorCurves::best_available()),
                                             range_offset_curve(run.scene));
  track::TrackManager tracker(result.unit, tracker_config);
  ReadAhead reader(source, radar.cpi_per_frame);
  const auto& frames = source.frames();
  for (std::size_t i = 0; i < frames.size(); ++i) {
    if (options.interrupted && options.interrupted->load()) throw Interrupted("interrupted");
    const auto& fr = frames[i];
    if (fr.truth) result.truth.push_back(*fr.truth);
    result.more_truth.insert(result.more_truth.end(), fr.more_truth.begin(), fr.more_truth.end());
    FrameRecord rec;
    rec.frame = fr.frame;
    rec.time_s = fr.time_s;
    rec.mode = fr.mode;
    rec.integration = fr.integration;
    rec.steer_angle_rad = fr.steer_angle_rad;
    const std::size_t first_measurement = result.measurements.size();
    if (fr.integration == FrameIntegration::skipped) {
      ++result.frames_skipped;
    } else {
      chain.begin_frame(chain_integration(fr.integration));
      for (int c = 0; c < radar.cpi_per_frame; ++c) {
        const std::vector<unsigned char>* beams = nullptr;
        {
          ScopedStage s(result.host_seconds, "read recording (host: wait for the read-ahead)");
          beams = &reader.next(i, c);
        }
        ScopedStage s(result.host_seconds, "device submit (host)");
        chain.upload_beams(*beams);
        chain.process_beams(c);
        ++result.cpis;
      }
      std::vector<dsp::DetectedCell> cells;
      {
        ScopedStage s(result.host_seconds, "device wait + readback (host)");
        cells = chain.end_frame();
      }
      rec.detected_cells = static_cast<int>(cells.size());
      ScopedStage s(result.host_seconds, "clustering + estimation (host)");
      const auto n_doppler = static_cast<std::size_t>(radar.n_p);
      const auto n_range = static_cast<std::size_t>(radar.samples_per_pri);
      const auto labels =
          splitter ? splitter->split(cells, n_doppler, n_range) : clusterer.label(cells, n_doppler, n_range);
      const auto ms = estimator.estimate(cells, labels, {fr.steer_angle_rad, run.plan.monopulse},
                                         {result.unit.index, fr.frame, fr.time_s});
      result.measurements.insert(result.measurements.end(), ms.begin(), ms.end());
    }
    rec.measurements = static_cast<int>(result.measurements.size() - first_measurement);
    {
      ScopedStage s(result.host_seconds, "tracking (host)");
      tracker.step(fr.frame, fr.time_s, std::span(result.measurements).subspan(first_measurement));
    }
    result.frames.push_back(rec);
  }
  result.tracks = tracker.history();
  if (run.plan.bidirectional_single) result.smoothed = tracker.smoothed_history();
  result.wall_s = wall.seconds();
  return result;
}

bool all_truth(std::span<RecordedUnit* const> units) {
  for (const auto* u : units)
    for (const auto& f : u->frames())
      if (!f.truth) return false;
  return true;
}

}  // namespace

RunReport replay(const scenario::Scene& scene, std::span<RecordedUnit* const> units, const ReplayOptions& options) {
  Stopwatch wall;
  if (units.empty()) throw InputError("semta process: no recording given");
  const bool truth = all_truth(units);
  RunReport report;
  RunResult& result = report.result;
  result.scene = scene;
  result.radar = sim::derive_radar(scene);
  result.plan = make_recorded_plan(scene, static_cast<int>(units.front()->frames().size()), truth);
  // Fusion over the recordings given, whatever the recorded scene's num_receivers.
  result.plan.multistatic = units.size() > 1;
  result.plan.bidirectional_multi = result.plan.multistatic && scene.radar.bi_multi;
  result.plan.tracks_multi_csv = result.plan.multistatic && scene.simulation.save_track;
  const auto tracker_config = track::tracker_config(scene, result.radar);
  result.target_altitude_m = tracker_config.target_altitude_m;

  Stopwatch setup_watch;
  cl::ClContext ctx(cl::select_device(options.device));
  dsp::require_precision(result.plan.precision, ctx.device());
  result.device = ctx.device().name + " (" + ctx.device().platform_name + ")";
  const auto layouts = dsp::RangeDopplerProcessor::fft_layouts(result.radar, result.plan.precision);
  const auto choice = cl::fft::choose_backend(ctx, layouts, options.fft.value_or(""));
  result.fft_backend = std::string(cl::fft::backend_name(choice.backend));
  result.fft_measured = choice.reason == cl::fft::BackendChoiceReason::measured;
  result.fft_choice = std::string(cl::fft::describe(choice.reason));
  auto config = chain_config(result.plan, result.radar);
  config.fft = choice.backend;
  const auto tuning = cached_launch_tuning(ctx, config);
  if (!tuning.warning.empty()) std::cerr << tuning.warning << "\n";
  ctx.set_launch_tuning(tuning.tuning);
  result.launch_tuning = tuning.description;
  dsp::DeviceChain chain(ctx, config);
  result.setup_s = setup_watch.seconds();

  for (auto* source : units) {
    const auto before = chain.timer().seconds();
    auto u = replay_unit(*source, chain, result, tracker_config, options);
    for (const auto& [k, v] : chain.timer().seconds()) {
      auto it = before.find(k);
      u.device_seconds[k] = v - (it == before.end() ? 0.0 : it->second);
    }
    result.units.push_back(std::move(u));
  }
  if (truth) {
    for (const auto& u : result.units) {
      std::vector<char> simulated;
      for (const auto& f : u.frames) simulated.push_back(f.integration != FrameIntegration::skipped);
      report.errors.push_back(metrics::unit_errors({u.unit, u.truth, u.measurements, u.tracks, u.smoothed, simulated, u.more_truth},
                                                   result.radar, result.target_altitude_m));
    }
  }
  if (result.plan.multistatic) {
    if (truth) {
      add_multistatic(report);
    } else {
      std::vector<std::vector<double>> times(result.units.size());
      std::vector<multi::UnitTracks> tracks;
      for (std::size_t i = 0; i < result.units.size(); ++i) {
        for (const auto& f : result.units[i].frames) times[i].push_back(f.time_s);
        tracks.push_back({result.units[i].unit.index, result.units[i].tracks, times[i]});
      }
      report.multistatic = multi::multistatic_tracker(scene, result.radar).run(tracks, result.plan.frames);
    }
  }
  if (truth) add_tracking_metrics(report);  // a recording without truth has nothing to score against
  result.wall_s = wall.seconds();
  return report;
}

}  // namespace semta::engine
