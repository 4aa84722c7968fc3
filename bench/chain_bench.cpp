// The device chain: a whole default CPI from receive cube to detection list
// (per FFT backend, against the CPI's own duration), the CFAR per window
// size against a memcpy of the cube, frame integration against a memcpy of
// the cubes it reads, and whole default runs (real-time factor per unit).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <cstring>

#include "bench/bench_support.hpp"
#include "cl/fft/fastest_backend.hpp"
#include "dsp/buffer_names.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/detection_compactor.hpp"
#include "dsp/device_chain.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/run.hpp"
#include "engine/run_setup.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_table.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;

struct DefaultScene {
  scenario::Scene scene;
  engine::RunSetup setup;
  explicit DefaultScene(const std::vector<std::string>& overrides = {})
      : scene(scenario::load_default_scene(overrides)), setup(scene) {}
};

// Receive cube (beamformed, in the channel cube) -> range processing ->
// Doppler -> power/cross -> CFAR into the hit mask, per CPI; compaction once
// per frame of 4 CPIs, counted a quarter per CPI. The CPI lasts n_p / prf =
// 6.4 ms: the "realtime_ratio" counter is CPI duration / processing time.
void BM_CpiReceiveToDetections(benchmark::State& state) {
  const auto backend = static_cast<cl::fft::FftBackend>(state.range(0));
  DefaultScene d;
  auto& ctx = bench::context();
  const auto& r = d.setup.radar;
  const auto cfg = engine::chain_config(d.setup, backend);
  dsp::RangeDopplerProcessor rd(ctx, r, engine::processing_setup(d.scene.radar), backend, dsp::Precision::single);
  dsp::CfarConfig cc{{d.scene.radar.num_guard[0], d.scene.radar.num_train[0], d.scene.radar.num_guard[1],
                      d.scene.radar.num_train[1]},
                     d.scene.radar.Pfa, r.samples_per_pri, r.n_p, r.range_gate_first, r.range_gate_last, 4};
  dsp::CfarDetector cfar(ctx, cc, dsp::Precision::single);
  dsp::DetectionCompactor compactor(ctx, r.samples_per_pri, r.n_p, r.range_gate_first, r.range_gate_last,
                                    dsp::Precision::single);
  const std::size_t cells = r.cells();
  cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(r.n_p) * r.channels * r.n_fft * 8, "channel cube"),
      source(ctx, cube.bytes(), "receive cube"), power(ctx, cells * 4, "power"), cross(ctx, cells * 4, "cross"),
      mask(ctx, cells * 4, "mask"), status(ctx, 4, "status");
  // A real receive cube of the default scene, kept to restore each iteration.
  {
    dsp::DeviceChain chain(ctx, cfg);  // only to make the same cube the run would
    const sim::EchoModel model(r, d.setup.trajectory, d.setup.rcs, false);
    const auto& unit = d.setup.units[0];
    const double steer = sim::line_of_sight(unit, d.setup.trajectory.at(2.0).position).angle_rad;
    const auto echo = model.cpi(unit, 2.0, steer);
    dsp::EchoSynthesizer synth(ctx, r, 1, echo.scatterers, dsp::Precision::single);
    synth.synthesize(sim::build_echo_table(echo, r));
    dsp::Beamformer bf(ctx, r, false, false, dsp::Precision::single);
    dsp::BeamSet beams{model.array().sum_weights(steer), {}};
    beams.difference = model.array().difference_weights(beams.sum);
    bf.form_factorised(synth.signal(), echo.channel_gains, beams, {d.setup.key, 0, 0}, source);
  }
  mask.fill_zero(ctx.queue());
  status.fill_zero(ctx.queue());
  ctx.finish();
  int cpi = 0;
  for (auto _ : state) {
    clEnqueueCopyBuffer(ctx.queue(), source.get(), cube.get(), 0, 0, cube.bytes(), 0, nullptr, nullptr);
    rd.compress_range(cube);
    rd.doppler(cube);
    rd.power_cross(cube, power, &cross, status, false);
    cfar.detect(power, mask, status, dsp::mark_params_for(r, cpi % 4, 4, true), false);
    if (++cpi % 4 == 0) benchmark::DoNotOptimize(compactor.compact(mask, {&power, &cross, &cfar.noise_estimate(), nullptr, 3, 1.0}));
    ctx.finish();
  }
  state.counters["realtime_ratio"] =
      benchmark::Counter(r.cpi_s, benchmark::Counter::kIsIterationInvariantRate);  // CPI duration / time per CPI
  state.SetLabel(std::string(cl::fft::backend_name(backend)) + ", includes a device copy of the receive cube");
}
BENCHMARK(BM_CpiReceiveToDetections)
    ->Arg(static_cast<int>(cl::fft::FftBackend::vkfft))
    ->Arg(static_cast<int>(cl::fft::FftBackend::clfft))
    ->Arg(static_cast<int>(cl::fft::FftBackend::fftw))
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The same chain from the scatterer table: synthesis + beamforming with
// noise + processing, a whole frame of 4 CPIs through compaction, as the run
// does it (DeviceChain), with the backend the run would choose.
void BM_FrameFromSceneToDetections(benchmark::State& state) {
  DefaultScene d;
  auto& ctx = bench::context();
  const auto& r = d.setup.radar;
  const auto backend = cl::fft::fastest_backend(ctx, dsp::RangeDopplerProcessor::fft_layouts(r, dsp::Precision::single));
  dsp::DeviceChain chain(ctx, engine::chain_config(d.setup, backend));
  const sim::EchoModel model(r, d.setup.trajectory, d.setup.rcs, false);
  const auto& unit = d.setup.units[0];
  const double steer = sim::line_of_sight(unit, d.setup.trajectory.at(2.0).position).angle_rad;
  dsp::BeamSet beams{model.array().sum_weights(steer), {}};
  beams.difference = model.array().difference_weights(beams.sum);
  std::uint32_t epoch = 0;
  for (auto _ : state) {
    chain.begin_frame(dsp::FrameIntegration::binary);
    for (int c = 0; c < r.cpi_per_frame; ++c) {
      const auto echo = model.cpi(unit, 2.0 + c * r.cpi_s, steer);
      chain.process_cpi(echo, sim::build_echo_table(echo, r), beams, {}, {d.setup.key, 0, epoch++}, c);
    }
    benchmark::DoNotOptimize(chain.end_frame());
  }
  state.counters["realtime_ratio"] = benchmark::Counter(r.cpi_s * r.cpi_per_frame, benchmark::Counter::kIsIterationInvariantRate);
  state.SetLabel(std::string(cl::fft::backend_name(backend)) + ", 4 CPIs + M-of-N compaction");
}
BENCHMARK(BM_FrameFromSceneToDetections)->Unit(benchmark::kMillisecond)->UseRealTime();

// CFAR (row prefix + detection, both O(1) per cell) for windows from 3x3 to
// 41x21 on the default 64 x 2000 cube and a 256 x 4096 one, ns per cell and
// cube bytes per second; BM_MemcpyCube is the memcpy of the same bytes.
void BM_Cfar(benchmark::State& state) {
  const int train_r = static_cast<int>(state.range(0)), train_d = static_cast<int>(state.range(1));
  const int n_p = static_cast<int>(state.range(2)), n_s = static_cast<int>(state.range(3));
  auto& ctx = bench::context();
  dsp::CfarConfig c{{0, train_r, 0, train_d}, 1e-6, n_s, n_p, 0, n_s - 1, 4};
  if (train_r == 1 && train_d == 1) c.window = {0, 1, 0, 1};  // 3 x 3
  dsp::CfarDetector cfar(ctx, c, dsp::Precision::single);
  const std::size_t cells = static_cast<std::size_t>(n_p) * n_s;
  bench::PowerCube input(ctx, n_p, n_s);
  auto& [power, mask, status] = input;
  cl::DeviceTimer timer;
  for (auto _ : state) {
    cfar.detect(power, mask, status, dsp::MarkParams{}, false, &timer);
    ctx.finish();
  }
  timer.resolve();
  for (const auto& [k, v] : timer.seconds())
    state.counters[k + "_us"] = v * 1e6 / static_cast<double>(state.iterations());
  state.counters["ns_per_cell"] = benchmark::Counter(static_cast<double>(cells) * 1e-9,
                                                     benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * cells * 4));
  state.SetLabel(std::to_string(2 * train_r + 1) + "x" + std::to_string(2 * train_d + 1) + " window, " +
                 std::to_string(n_p) + "x" + std::to_string(n_s));
}
BENCHMARK(BM_Cfar)
    ->Args({1, 1, 64, 2000})
    ->Args({5, 3, 64, 2000})
    ->Args({10, 6, 64, 2000})
    ->Args({20, 10, 64, 2000})
    ->Args({1, 1, 256, 4096})
    ->Args({20, 10, 256, 4096})
    ->Unit(benchmark::kMicrosecond)
    ->UseRealTime();

void BM_MemcpyCube(benchmark::State& state) {
  const std::size_t bytes = static_cast<std::size_t>(state.range(0)) * static_cast<std::size_t>(state.range(1)) * 4;
  std::vector<unsigned char> a(bytes, 1), b(bytes);
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), bytes);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.SetLabel("host memcpy of a " + std::to_string(state.range(0)) + "x" + std::to_string(state.range(1)) +
                 " fp32 cube");
}
BENCHMARK(BM_MemcpyCube)->Args({64, 2000})->Args({256, 4096})->Unit(benchmark::kMicrosecond)->UseRealTime();

// The device's own copy of the same bytes (clEnqueueCopyBuffer), the
// baseline for device kernels that stream a cube.
void BM_DeviceCopyCube(benchmark::State& state) {
  auto& ctx = bench::context();
  const std::size_t bytes = static_cast<std::size_t>(state.range(0)) * static_cast<std::size_t>(state.range(1)) * 4;
  cl::DeviceBuffer a(ctx, bytes, "a"), b(ctx, bytes, "b");
  a.fill_zero(ctx.queue());
  double device_s = 0;
  for (auto _ : state) {
    cl_event ev = nullptr;
    clEnqueueCopyBuffer(ctx.queue(), a.get(), b.get(), 0, 0, bytes, 0, nullptr, &ev);
    const cl::EventHandle event(ev);
    ctx.finish();
    cl_ulong start = 0, end = 0;
    clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_START, sizeof start, &start, nullptr);
    clGetEventProfilingInfo(ev, CL_PROFILING_COMMAND_END, sizeof end, &end, nullptr);
    device_s += static_cast<double>(end - start) * 1e-9;
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  // As semta bench's copy ceiling counts it (perf/device_ceilings.hpp): bytes
  // read + written over the copy's own device time (profiling events).
  state.counters["device_rw_GB_per_s"] = 2.0 * static_cast<double>(bytes) * static_cast<double>(state.iterations()) /
                                         device_s * 1e-9;
}
BENCHMARK(BM_DeviceCopyCube)->Args({64, 2000})->Args({256, 4096})->Unit(benchmark::kMicrosecond)->UseRealTime();

// Frame integration: incoherent accumulation of the frame's power/cross
// cubes (power_cross with accumulate, 4 CPIs) and the M-of-N count +
// compaction of the hit mask; bytes = the cubes they read.
void BM_FrameIntegration(benchmark::State& state) {
  DefaultScene d;
  auto& ctx = bench::context();
  const auto& r = d.setup.radar;
  dsp::RangeDopplerProcessor rd(ctx, r, engine::processing_setup(d.scene.radar), cl::fft::FftBackend::fftw, dsp::Precision::single);
  dsp::DetectionCompactor compactor(ctx, r.samples_per_pri, r.n_p, r.range_gate_first, r.range_gate_last,
                                    dsp::Precision::single);
  const std::size_t cells = r.cells();
  cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(r.n_p) * r.channels * r.n_fft * 8, "channel cube"),
      power(ctx, cells * 4, "power"), cross(ctx, cells * 4, "cross"), noise(ctx, cells * 4, "noise"),
      mask(ctx, cells * 4, "mask"), status(ctx, 4, "status");
  cube.fill_zero(ctx.queue());
  noise.fill_zero(ctx.queue());
  mask.fill_zero(ctx.queue());
  status.fill_zero(ctx.queue());
  for (auto _ : state) {
    for (int c = 0; c < r.cpi_per_frame; ++c) rd.power_cross(cube, power, &cross, status, c > 0);
    benchmark::DoNotOptimize(compactor.compact(mask, {&power, &cross, &noise, nullptr, 3, 0.25}));
    ctx.finish();
  }
  // Bytes read: per CPI the sum and difference rows of the channel cube (n_s
  // of n_fft per row) and the running sums; then the mask once.
  const double per_frame = r.cpi_per_frame * (cells * 16.0 + cells * 8.0) + cells * 4.0;
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * per_frame));
  state.SetLabel("4 CPIs incoherent accumulate + M-of-N compaction");
}
BENCHMARK(BM_FrameIntegration)->Unit(benchmark::kMicrosecond)->UseRealTime();

void BM_MemcpyFrameCubes(benchmark::State& state) {
  DefaultScene d;
  const auto& r = d.setup.radar;
  const std::size_t cells = r.cells();
  const std::size_t bytes = static_cast<std::size_t>(r.cpi_per_frame * (cells * 16.0 + cells * 8.0) + cells * 4.0);
  std::vector<unsigned char> a(bytes, 1), b(bytes);
  for (auto _ : state) {
    std::memcpy(b.data(), a.data(), bytes);
    benchmark::ClobberMemory();
  }
  state.SetBytesProcessed(static_cast<std::int64_t>(state.iterations() * bytes));
  state.SetLabel("host memcpy of the bytes BM_FrameIntegration reads");
}
BENCHMARK(BM_MemcpyFrameCubes)->Unit(benchmark::kMicrosecond)->UseRealTime();

// The whole default run (3 units x 10 s simulated): wall time and real-time
// factor per unit (simulated time / unit wall time), with and without
// fast_simulation (min_SNR 27 dB skips part of the frames of the outer units).
// Args: fast_simulation, difference beam sparse (1) or full (0), concurrent
// units (1) or one after another (0); {0, 0, 0} is the chain before the throughput switches,
// the baseline of the same sitting. process_cpu_s (user + system seconds of
// the whole process) tells work saved from cores filled on a shared machine.
double process_cpu_seconds() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

void BM_WholeDefaultRun(benchmark::State& state) {
  const bool fast = state.range(0) != 0, sparse = state.range(1) != 0, concurrent = state.range(2) != 0;
  std::vector<std::string> overrides;
  if (fast) overrides = {"simulation.fast_simulation=true", "radar.min_SNR=27.0"};
  overrides.push_back(std::string("simulation.difference_beam=\"") + (sparse ? "sparse" : "full") + "\"");
  overrides.push_back(std::string("simulation.concurrent_units=") + (concurrent ? "true" : "false"));
  const auto scene = scenario::load_default_scene(overrides);
  double rtf_min = 1e300, skipped = 0, rmse = 0, cpu_s = 0;
  for (auto _ : state) {
    const double cpu0 = process_cpu_seconds();
    const auto report = engine::run_scene(scene, {});
    cpu_s += process_cpu_seconds() - cpu0;
    for (const auto& u : report.result.units) {
      rtf_min = std::min(rtf_min, scene.multi.simulation_time / u.wall_s);
      skipped += u.frames_skipped;
    }
    for (const auto& e : report.errors) rmse = std::max(rmse, e.track.rmse_position_m);
  }
  state.counters["real_time_factor_min_unit"] = rtf_min;
  state.counters["frames_skipped"] = skipped / static_cast<double>(state.iterations());
  state.counters["worst_track_rmse_m"] = rmse;
  state.counters["process_cpu_s"] = cpu_s / static_cast<double>(state.iterations());
  state.SetLabel(std::string(fast ? "fast_simulation, min_SNR 27 dB" : "every frame simulated") +
                 (sparse ? ", sparse difference beam" : ", full difference cube") +
                 (concurrent ? ", concurrent units" : ", units in turn"));
}
BENCHMARK(BM_WholeDefaultRun)
    ->Args({0, 0, 0})
    ->Args({0, 1, 0})
    ->Args({0, 0, 1})
    ->Args({0, 1, 1})
    ->Args({1, 0, 0})
    ->Args({1, 1, 1})
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();

}  // namespace
