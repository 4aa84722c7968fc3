// semta process against the simulated chain: one unit of the
// default scene, 0.3 s simulated (11 frames x 4 CPIs of 64 x 2000 samples x 2
// beams), once simulated from the scene (synthesis, beamforming, noise, then
// the chain) and once processed from its SigMF recording (read, convert,
// upload, then the same chain). Manual time = the unit's frame loop
// (UnitResult::wall_s), so both exclude device and program setup; the
// counter is receive samples (complex, per beam) per second.
#include <benchmark/benchmark.h>

#include <unistd.h>

#include <filesystem>

#include "engine/replay.hpp"
#include "engine/run.hpp"
#include "io/run_directory.hpp"
#include "io/sigmf_reader.hpp"
#include "io/sigmf_writer.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

const std::vector<std::string> kScene = {"multi.simulation_time=0.3", "multi.num_receivers=1"};

double receive_samples(const engine::UnitResult& u, const sim::RadarParameters& r) {
  return static_cast<double>(u.cpis) * r.n_p * r.samples_per_pri * r.channels;
}

// The recording BM_ProcessRecording reads, written once per process and
// removed at exit (90 MB).
struct TempTree {
  std::filesystem::path path = std::filesystem::temp_directory_path() / ("semta-sigmf-bench-" + std::to_string(::getpid()));
  ~TempTree() {
    std::error_code ec;
    std::filesystem::remove_all(path, ec);
  }
};

const std::filesystem::path& recording() {
  static TempTree tree;
  static const std::filesystem::path meta = [] {
    const auto& parent = tree.path;
    std::filesystem::remove_all(parent);
    io::RunDirectory dir(parent, "bench", "");
    auto overrides = kScene;
    overrides.push_back("simulation.save_sigmf=true");
    const auto scene = scenario::load_default_scene(overrides);
    io::SigmfRecordings recordings(dir, "bench");
    engine::RunOptions options;
    options.recorder = recordings.factory();
    (void)engine::run_scene(scene, options);
    return recordings.commit().front();
  }();
  return meta;
}

void BM_SimulatedUnit(benchmark::State& state) {
  const auto scene = scenario::load_default_scene(kScene);
  double samples = 0;
  for (auto _ : state) {
    const auto report = engine::run_scene(scene, {});
    const auto& u = report.result.units.front();
    state.SetIterationTime(u.wall_s);
    samples += receive_samples(u, report.result.radar);
  }
  state.counters["samples_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
  state.SetLabel("synthesis + beamforming + noise + chain + tracking (semta run, save_sigmf = false)");
}
BENCHMARK(BM_SimulatedUnit)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);

void BM_ProcessRecording(benchmark::State& state) {
  const auto& meta = recording();
  double samples = 0, bytes = 0;
  for (auto _ : state) {
    io::SigmfRecording rec(meta, {});
    engine::RecordedUnit* units[] = {&rec};
    const auto report = engine::replay(rec.metadata().scene, units, {});
    const auto& u = report.result.units.front();
    state.SetIterationTime(u.wall_s);
    samples += receive_samples(u, report.result.radar);
    bytes += static_cast<double>(std::filesystem::file_size(io::sigmf_data_path(meta)));
  }
  state.counters["samples_per_s"] = benchmark::Counter(samples, benchmark::Counter::kIsRate);
  state.counters["file_bytes_per_s"] = benchmark::Counter(bytes, benchmark::Counter::kIsRate);
  state.SetLabel("read cf32_le + convert + upload + chain + tracking (semta process; file in the page cache)");
}
BENCHMARK(BM_ProcessRecording)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(3);

}  // namespace
