// The tuning database (cl/tuning/, engine/launch_tuner.hpp): every candidate
// work-group size of every tuned kernel gives the default's bits on small
// scenes that run every tuned kernel family; the cache file round-trips,
// and a damaged or foreign one is reported by name and ignored.
#include <gtest/gtest.h>

#include <fstream>
#include <set>

#include "cl/fft/cache_file.hpp"
#include "cl/tuning/launch_tuning.hpp"
#include "cl/tuning/tuning_cache.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/run.hpp"
#include "engine/run_setup.hpp"
#include "scenario/loader.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;

// Restores the shared context's tuning whatever a test does to it.
struct TuningGuard {
  cl::ClContext& ctx;
  cl::LaunchTuning saved;
  explicit TuningGuard(cl::ClContext& c) : ctx(c), saved(c.launch_tuning()) {}
  ~TuningGuard() { ctx.set_launch_tuning(saved); }
};

cl::LaunchTuning uniform(std::size_t group, bool cpu) {
  cl::LaunchTuning t(cpu);
  for (const auto& k : cl::tuned_kernels()) t.set_group_size(k.kernel, group);
  return t;
}

void expect_same_cells(const std::vector<dsp::DetectedCell>& a, const std::vector<dsp::DetectedCell>& b,
                       const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (std::size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].cell, b[i].cell) << what << " cell " << i;
    EXPECT_EQ(a[i].power, b[i].power) << what << " cell " << i;  // exact: bit-identical
    EXPECT_EQ(a[i].cross, b[i].cross) << what << " cell " << i;
    EXPECT_EQ(a[i].noise, b[i].noise) << what << " cell " << i;
  }
}

template <typename T>
void expect_same(const std::vector<T>& a, const std::vector<T>& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  std::size_t differing = 0;
  for (std::size_t i = 0; i < a.size(); ++i) differing += !(a[i] == b[i]);  // exact
  EXPECT_EQ(differing, 0u) << what << ": values differ from the default work-group sizes' output";
}

// Small scenes (16 pulses) that together run every tuned kernel: the CFAR
// chain with the full difference beam, the sparse difference beam, the
// threshold detector with per-element synthesis and the element cube, and
// the fixed-point chain.
const std::vector<std::vector<std::string>> kScenes = {
    {"radar.n_p=16", "simulation.difference_beam=full"},
    {"radar.n_p=16", "simulation.steering=truth", "simulation.difference_beam=sparse"},
    {"radar.n_p=16", "radar.detect_type=threshold", "simulation.synthesis=per_element"},
    {"radar.n_p=16", "simulation.fixed_point=true"},
};

TEST(KernelLaunchTuning, EveryCandidateGroupSizeGivesTheDefaultsBits) {
  auto& ctx = test::device_context();
  TuningGuard guard(ctx);
  const bool cpu = ctx.device().is_cpu();
  const auto candidates = cl::group_size_candidates(ctx.device().max_work_group_size);
  ASSERT_GE(candidates.size(), 2u);
  std::set<std::string> ran;
  for (const auto& overrides : kScenes) {
    const auto scene = scenario::load_default_scene(overrides);
    const engine::RunSetup setup(scene);
    auto config = engine::chain_config(setup, cl::fft::FftBackend::fftw);
    config.element_cube = config.per_element;  // the element cube kernel too
    ctx.set_launch_tuning(cl::LaunchTuning(cpu));
    dsp::DeviceChain chain(ctx, config);
    const engine::TuningFrame frame(setup, chain);
    std::vector<dsp::FrameTap> reference_taps, taps;
    const auto reference = frame.process(chain, config, &reference_taps);
    ASSERT_FALSE(reference_taps.empty());
    ASSERT_FALSE(reference_taps.front().rd_power.empty()) << "the tap must hold the cubes it compares";
    std::size_t detections = 0;
    for (const auto& f : reference) detections += f.size();
    if (config.sparse_difference) EXPECT_GT(detections, 0u) << "the sparse difference beam runs only at detected cells";
    for (const std::size_t g : candidates) {
      ctx.set_launch_tuning(uniform(g, cpu));
      const auto cells = frame.process(chain, config, &taps);
      const std::string what = overrides.back() + ", every tuned kernel at group size " + std::to_string(g);
      ASSERT_EQ(cells.size(), reference.size());
      for (std::size_t f = 0; f < cells.size(); ++f) {
        const std::string in = what + ", integration " + std::to_string(f);
        expect_same_cells(cells[f], reference[f], in);
        expect_same(taps[f].element_cube, reference_taps[f].element_cube, in + " element cube");
        expect_same(taps[f].rx_sum, reference_taps[f].rx_sum, in + " sum channel");
        expect_same(taps[f].correlation, reference_taps[f].correlation, in + " correlation");
        expect_same(taps[f].range_cube, reference_taps[f].range_cube, in + " range cube");
        expect_same(taps[f].rd_power, reference_taps[f].rd_power, in + " range-Doppler power");
        expect_same(taps[f].incoherent_power, reference_taps[f].incoherent_power, in + " incoherent power");
        expect_same(taps[f].hit_mask, reference_taps[f].hit_mask, in + " hit mask");
      }
    }
    for (const auto& [name, s] : chain.timer().seconds()) ran.insert(name);
  }
  // The scenes must reach every tuned kernel, or the test proves less than it says.
  for (const auto& k : cl::tuned_kernels()) EXPECT_TRUE(ran.count(std::string(k.function))) << k.function << " never ran";
}

TEST(KernelLaunchTuning, DefaultsAreTheFormerConstants) {
  for (bool cpu : {true, false}) {
    const cl::LaunchTuning t(cpu);
    EXPECT_EQ(t.group_size(cl::TunedKernel::synthesize_echo), cl::vector_group_width(cpu));
    EXPECT_EQ(t.group_size(cl::TunedKernel::spectrum_multiply), cl::vector_group_width(cpu));
    EXPECT_EQ(t.group_size(cl::TunedKernel::cfar_detect), cl::looping_group_size(cpu));
    EXPECT_EQ(t.group_size(cl::TunedKernel::fxp_range_compress), cl::looping_group_size(cpu));
    EXPECT_EQ(t.group_size(cl::TunedKernel::element_cube), 64u);
    EXPECT_EQ(t.group_size(cl::TunedKernel::power_cross), 0u);  // the driver's choice, as before
  }
  for (const auto& k : cl::tuned_kernels()) EXPECT_EQ(cl::tuned_kernel_named(k.function), k.kernel);
  EXPECT_EQ(cl::tuned_families().size(), 11u);
}

TEST(KernelLaunchTuning, CacheRoundTripsAndADamagedFileIsNamedAndIgnored) {
  auto& ctx = test::device_context();
  const cl::ClContext local(ctx.device(), test::fresh_temp_dir("tuning-cache"));
  const auto dir = local.programs().dir();
  const auto scene = scenario::load_default_scene({"radar.n_p=16"});
  const engine::RunSetup setup(scene);
  const auto config = engine::chain_config(setup, cl::fft::FftBackend::fftw);
  const auto shape = engine::launch_shape(config);

  auto none = engine::cached_launch_tuning(local, config);
  EXPECT_EQ(none.tuning, cl::LaunchTuning(ctx.device().is_cpu()));
  EXPECT_EQ(none.description, "default work-group sizes");
  EXPECT_TRUE(none.warning.empty()) << "no file is not a problem";

  cl::TuningRecord record{cl::LaunchTuning(ctx.device().is_cpu()), {}};
  record.tuning.set_group_size(cl::TunedKernel::cfar_detect, 4);
  record.tuning.set_group_size(cl::TunedKernel::power_cross, 16);
  record.timings.push_back({cl::TunedKernel::cfar_detect, 1, 4, 2.5e-3, 1.25e-3});
  const auto file = cl::tuning_cache_file(local, shape);
  ASSERT_TRUE(cl::write_tuning(file, cl::tuning_key(local.device(), shape), record));
  EXPECT_EQ(file.parent_path(), dir / "tuning");

  const auto loaded = cl::load_tuning(local, shape);
  ASSERT_TRUE(loaded.record) << loaded.problem;
  EXPECT_EQ(loaded.record->tuning, record.tuning);
  ASSERT_EQ(loaded.record->timings.size(), 1u);
  EXPECT_EQ(loaded.record->timings[0].best_group, 4u);
  EXPECT_EQ(loaded.record->timings[0].default_s, 2.5e-3);
  auto cached = engine::cached_launch_tuning(local, config);
  EXPECT_EQ(cached.tuning, record.tuning);
  EXPECT_EQ(cached.description, "tuned work-group sizes (" + file.string() + ")");

  // Another shape does not find it.
  auto other = config;
  other.radar.n_p = 32;
  EXPECT_EQ(engine::cached_launch_tuning(local, other).tuning, cl::LaunchTuning(ctx.device().is_cpu()));

  // One flipped byte in the payload: the checksum fails; named, ignored.
  {
    std::fstream f(file, std::ios::in | std::ios::out | std::ios::binary);
    f.seekg(-12, std::ios::end);
    char c = 0;
    f.read(&c, 1);
    f.seekp(-12, std::ios::end);
    c ^= 0x01;
    f.write(&c, 1);
  }
  auto damaged = engine::cached_launch_tuning(local, config);
  EXPECT_EQ(damaged.tuning, cl::LaunchTuning(ctx.device().is_cpu()));
  EXPECT_EQ(damaged.description, "default work-group sizes");
  EXPECT_NE(damaged.warning.find(file.string()), std::string::npos) << damaged.warning;
  EXPECT_NE(damaged.warning.find("checksum"), std::string::npos) << damaged.warning;

  // Not a cache file at all.
  std::ofstream(file, std::ios::trunc) << "group cfar_detect 4\n";
  auto foreign = engine::cached_launch_tuning(local, config);
  EXPECT_NE(foreign.warning.find("not a semta cache file"), std::string::npos) << foreign.warning;

  // A file under this shape's name holding another key (copied from elsewhere).
  const auto other_shape = engine::launch_shape(other);
  ASSERT_TRUE(cl::fft::write_cache_file(file, cl::tuning_key(local.device(), other_shape), cl::encode_tuning(record)));
  auto moved = engine::cached_launch_tuning(local, config);
  EXPECT_NE(moved.warning.find("another device, driver or shape"), std::string::npos) << moved.warning;

  // A well-formed container whose record does not parse: the record is named.
  ASSERT_TRUE(cl::fft::write_cache_file(file, cl::tuning_key(local.device(), shape), "group no_such_kernel 4\n"));
  auto unparsed = engine::cached_launch_tuning(local, config);
  EXPECT_NE(unparsed.warning.find("no_such_kernel"), std::string::npos) << unparsed.warning;
  std::string payload = cl::encode_tuning(record);
  payload.erase(0, payload.find('\n') + 1);  // the first kernel's size left out
  ASSERT_TRUE(cl::fft::write_cache_file(file, cl::tuning_key(local.device(), shape), payload));
  auto missing = engine::cached_launch_tuning(local, config);
  EXPECT_NE(missing.warning.find("no work-group size for synthesize_echo"), std::string::npos) << missing.warning;
  std::filesystem::remove_all(dir);
}

TEST(KernelLaunchTuning, TuneWritesBothShapesAndLeavesTheDefaults) {
  auto& ctx = test::device_context();
  cl::ClContext local(ctx.device(), test::fresh_temp_dir("tuning-run"));
  const auto scene = scenario::load_default_scene({"radar.n_p=16"});
  const engine::RunSetup setup(scene);
  engine::LaunchTuneOptions options;
  options.warmup = 0;
  options.repeats = 1;
  const auto tuned = engine::tune_launches(local, setup, cl::fft::FftBackend::fftw, options);
  EXPECT_TRUE(tuned.written);
  EXPECT_EQ(local.launch_tuning(), cl::LaunchTuning(ctx.device().is_cpu()));
  EXPECT_FALSE(tuned.record.timings.empty());
  for (const auto& t : tuned.record.timings) {
    EXPECT_LE(t.best_s, t.default_s) << cl::tuned_kernel_info(t.kernel).function;
    EXPECT_EQ(tuned.record.tuning.group_size(t.kernel), t.best_group);
  }
  auto config = engine::chain_config(setup, cl::fft::FftBackend::fftw);
  EXPECT_EQ(engine::cached_launch_tuning(local, config).tuning, tuned.record.tuning);
  config.recorded = true;  // semta process of a recording of this scene
  EXPECT_EQ(engine::cached_launch_tuning(local, config).tuning, tuned.record.tuning);
  std::filesystem::remove_all(local.programs().dir());
}

}  // namespace
