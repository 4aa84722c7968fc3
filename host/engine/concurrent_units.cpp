#include "engine/concurrent_units.hpp"

#include <atomic>
#include <chrono>
#include <exception>
#include <mutex>
#include <optional>
#include <thread>

#include "core/errors.hpp"

namespace semta::engine {
namespace {

// Progress from several lanes: the sinks (progress bar, readout lines) are
// written for one thread, so their calls are serialised here.
class LockedProgress : public ProgressSink {
 public:
  explicit LockedProgress(ProgressSink& inner) : inner_(inner) {}
  void frame_done(const FrameProgress& p) override {
    std::lock_guard lock(mutex_);
    inner_.frame_done(p);
  }
  void setup_step(const std::string& what) override {
    std::lock_guard lock(mutex_);
    inner_.setup_step(what);
  }

 private:
  ProgressSink& inner_;
  std::mutex mutex_;
};

}  // namespace

std::vector<UnitResult> run_units_concurrently(const std::vector<sim::RadarUnit>& units,
                                               const std::vector<dsp::DeviceChain*>& chains,
                                               const RunOptions& options, const UnitJob& run_unit) {
  std::atomic<bool> stop{false};
  std::optional<LockedProgress> progress;
  RunOptions lane_options = options;
  lane_options.interrupted = &stop;
  lane_options.unit_finished = nullptr;
  if (options.progress) lane_options.progress = &progress.emplace(*options.progress);

  std::vector<std::optional<UnitResult>> results(units.size());
  std::atomic<std::size_t> next{0};
  std::atomic<int> running{static_cast<int>(chains.size())};
  std::mutex error_mutex;
  std::exception_ptr first_error;
  std::vector<std::thread> threads;
  for (dsp::DeviceChain* chain : chains)
    threads.emplace_back([&, chain] {
      for (std::size_t i; (i = next.fetch_add(1)) < units.size();) {
        if (stop.load()) break;
        try {
          results[i] = run_unit(*chain, units[i], lane_options);
        } catch (...) {
          std::lock_guard lock(error_mutex);
          if (!first_error) first_error = std::current_exception();  // later ones are the stop it caused
          stop = true;
          break;
        }
      }
      --running;
    });
  // The caller's interrupt flag reaches the lanes through `stop`.
  while (running.load() > 0) {
    if (options.interrupted && options.interrupted->load()) stop = true;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  for (auto& t : threads) t.join();
  if (first_error) std::rethrow_exception(first_error);
  if (options.interrupted && options.interrupted->load()) throw Interrupted("interrupted");
  std::vector<UnitResult> out;
  for (auto& r : results) {
    out.push_back(std::move(*r));
    if (options.unit_finished) options.unit_finished(out.back());
  }
  return out;
}

}  // namespace semta::engine
