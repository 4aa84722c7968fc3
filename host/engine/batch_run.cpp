// Session::run_batch: the trials of one campaign point advanced frame by
// frame in lockstep on one DeviceChain of B slots (session.hpp says what it promises).
//
// Each slot holds one (trial, unit) and its UnitRunner in the frame-by-frame
// form; per frame step every occupied slot begins its own frame (its own
// steering, mode and integration from its own tracker), then CPI by CPI the
// host builds each slot's echo and the batch processes the CPIs of all slots
// whose frame is simulated in one submission (one launch per stage for all
// of them, dsp/device_chain_batch.cpp says which stages); then each slot's frame
// ends (its own incoherent detection, compaction and readback, clustering,
// estimation, tracking). A slot whose
// unit has finished takes the next (trial, unit), so a partial batch only
// occurs at the end. The host work of a slot is the same sequence of calls
// run() makes, and the device work of a slot is its chain's, so the numbers
// do not depend on the slot.
#include <optional>
#include <utility>

#include "core/errors.hpp"
#include "core/timing.hpp"
#include "engine/run.hpp"
#include "engine/run_setup.hpp"
#include "engine/session.hpp"
#include "engine/stage_seconds.hpp"
#include "engine/unit_runner.hpp"

namespace semta::engine {
namespace {

// What a batch cannot do: no device (no_simulation), a chain that does not
// batch, the saved frame's cubes (run.h5) or a recording (save_sigmf).
bool batchable(const RunSetup& setup, const RunOptions& options) {
  if (setup.plan.no_simulation() || setup.plan.write_h5 || setup.plan.sigmf || options.recorder) return false;
  return dsp::DeviceChain::batches(chain_config(setup, cl::fft::FftBackend::fftw));
}

struct Trial {
  std::unique_ptr<RunSetup> setup;
  RunReport report;
  std::vector<std::optional<UnitResult>> units;
  std::size_t units_left = 0;
  Stopwatch wall;
};

struct Slot {
  std::size_t trial = 0, unit = 0;
  std::unique_ptr<UnitRunner> runner;
  std::map<std::string, double> timer_before;
  bool simulated = false;  // this frame
  bool busy() const { return static_cast<bool>(runner); }
};

}  // namespace

void Session::run_batch(const std::vector<scenario::Scene>& scenes, int slots, const RunOptions& options,
                        const TrialDone& done) {
  if (scenes.empty()) return;
  if (slots <= 1) {
    for (std::size_t i = 0; i < scenes.size(); ++i) done(i, run(scenes[i], options));
    return;
  }
  {
    const RunSetup first(scenes.front());
    if (!batchable(first, options)) {
      for (std::size_t i = 0; i < scenes.size(); ++i) done(i, run(scenes[i], options));
      return;
    }
  }
  (void)context();
  std::vector<Trial> trials(scenes.size());
  std::vector<Slot> slot(static_cast<std::size_t>(slots));
  ShapeChain* shape = nullptr;
  std::string key;
  std::size_t next_trial = 0, next_unit = 0;  // the next (trial, unit) to place

  // Places the next (trial, unit) in slot s; false when none is left.
  auto fill = [&](Slot& s) {
    if (next_trial == trials.size()) return false;
    Trial& t = trials[next_trial];
    if (!t.setup) {  // the trial's first unit: its setup and the run() header of its report
      t.wall.restart();
      Stopwatch setup_watch;
      t.setup = std::make_unique<RunSetup>(scenes[next_trial]);
      if (!batchable(*t.setup, options)) throw Error("run_batch: trial " + std::to_string(next_trial) + " cannot batch");
      const auto k = shape_key(*t.setup);
      if (!shape) {
        shape = &chain_for(*t.setup, options);
        key = k;
        if (!shape->batch || shape->batch->slots() != slots)
          shape->batch = std::make_unique<dsp::DeviceChain>(context(), chain_config(*t.setup, shape->backend), slots);
      } else if (k != key) {
        throw Error("run_batch: trial " + std::to_string(next_trial) + " is of another shape than trial 0");
      }
      begin_report(t.report.result, *t.setup, *shape, setup_watch.seconds());
      t.units.resize(t.setup->units.size());
      t.units_left = t.setup->units.size();
    }
    s.trial = next_trial;
    s.unit = next_unit;
    s.runner = std::make_unique<UnitRunner>(*t.setup, nullptr, t.setup->units[next_unit]);
    s.runner->start(options);
    s.timer_before = shape->batch->timer(static_cast<int>(&s - slot.data())).seconds();
    if (++next_unit == t.setup->units.size()) {
      next_unit = 0;
      ++next_trial;
    }
    return true;
  };

  for (auto& s : slot) fill(s);
  dsp::DeviceChain& batch = *shape->batch;  // made by the first fill
  const int n_cpi = trials.front().setup->radar.cpi_per_frame;

  while (true) {
    bool any = false;
    for (std::size_t k = 0; k < slot.size(); ++k) {
      auto& s = slot[k];
      if (!s.busy()) continue;
      any = true;
      s.simulated = s.runner->begin_frame();
      if (s.simulated) batch.begin_frame(s.runner->integration(), static_cast<int>(k));
    }
    if (!any) break;
    // CPI by CPI: each simulated slot's echo on the host, then one submission for all.
    std::vector<sim::CpiEcho> echoes(slot.size());
    std::vector<sim::EchoTable> tables(slot.size());
    for (int c = 0; c < n_cpi; ++c) {
      std::vector<dsp::DeviceChain::SlotCpi> cpis;
      for (std::size_t k = 0; k < slot.size(); ++k) {
        auto& s = slot[k];
        if (!s.busy() || !s.simulated) continue;
        s.runner->cpi_echo(c, echoes[k], tables[k]);
        cpis.push_back({static_cast<int>(k), &echoes[k], &tables[k], &s.runner->beams(), s.runner->noise(c), c});
      }
      if (cpis.empty()) break;
      Stopwatch submit;
      batch.process_cpis(cpis);
      const double t = submit.seconds();
      for (const auto& cpi : cpis) slot[static_cast<std::size_t>(cpi.slot)].runner->host_seconds().add("device submit (host)", t);
    }
    for (std::size_t k = 0; k < slot.size(); ++k) {
      auto& s = slot[k];
      if (!s.busy()) continue;
      std::vector<dsp::DetectedCell> cells;
      if (s.simulated) {
        ScopedStage stage(s.runner->host_seconds(), "device wait + readback (host)");
        cells = batch.end_frame(nullptr, static_cast<int>(k));
      }
      s.runner->end_frame(cells);
      if (!s.runner->done()) continue;
      // The unit has finished: its result, and the trial's report when it was the last unit.
      Trial& t = trials[s.trial];
      auto u = s.runner->finish();
      u.device_seconds = stage_seconds_since(batch.timer(static_cast<int>(k)).seconds(), s.timer_before);
      t.units[s.unit] = std::move(u);
      s.runner.reset();
      if (--t.units_left == 0) {
        for (auto& r : t.units) t.report.result.units.push_back(std::move(*r));
        finish_report(t.report, *t.setup);
        t.report.result.wall_s = t.wall.seconds();
        const std::size_t index = s.trial;
        done(index, std::move(t.report));
        t = Trial{};
      }
      fill(s);
    }
  }
}

}  // namespace semta::engine
