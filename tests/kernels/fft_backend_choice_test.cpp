// How a run's FFT backend is chosen (cl/fft/backend_choice.hpp): on a CPU
// device with nothing cached, FFTW without measuring; `auto` measures once
// and caches; the default then uses that cached measurement; a name is
// taken as it is; remeasure (`semta tune`) measures again.
#include <gtest/gtest.h>

#include <filesystem>

#include "cl/context.hpp"
#include "cl/fft/backend_choice.hpp"
#include "core/errors.hpp"
#include "support/device.hpp"

namespace {
using namespace semta::cl::fft;

bool has_backend_cache_file(const std::filesystem::path& dir) {
  if (!std::filesystem::exists(dir / "fft")) return false;
  for (const auto& e : std::filesystem::directory_iterator(dir / "fft"))
    if (e.path().filename().string().rfind("backend-", 0) == 0) return true;
  return false;
}

TEST(KernelFftChoice, CpuDefaultIsFftwWithoutMeasuringThenAutoMeasuresOnceAndIsCached) {
  const auto dir = semta::test::fresh_temp_dir("fft-choice");
  semta::cl::ClContext ctx(semta::test::device_context().device(), dir);
  const std::vector<FftLayout> layouts = {{8, 96, FftAxis::contiguous, false}, {8, 192, FftAxis::strided, false}};
  BackendSelectionOptions opt;
  opt.warmup = 1;
  opt.repeats = 1;
  opt.candidates = {FftBackend::fftw};  // what is measured is not the point here; one quick candidate
  int measurements = 0;
  opt.before_measuring = [&] { ++measurements; };

  if (ctx.device().is_cpu()) {
    const auto c = choose_backend(ctx, layouts, "", opt);
    EXPECT_EQ(c.backend, FftBackend::fftw);
    EXPECT_EQ(c.reason, BackendChoiceReason::cpu_default);
    EXPECT_TRUE(c.selection.timings.empty());
    EXPECT_EQ(measurements, 0);
    EXPECT_FALSE(has_backend_cache_file(dir));  // nothing measured, nothing cached
  }

  const auto named = choose_backend(ctx, layouts, "vkfft", opt);
  EXPECT_EQ(named.backend, FftBackend::vkfft);
  EXPECT_EQ(named.reason, BackendChoiceReason::requested);
  EXPECT_EQ(measurements, 0);

  const auto first = choose_backend(ctx, layouts, "auto", opt);
  EXPECT_EQ(first.reason, BackendChoiceReason::measured);
  EXPECT_EQ(measurements, 1);
  EXPECT_TRUE(has_backend_cache_file(dir));
  ASSERT_EQ(first.selection.timings.size(), 1u);

  const auto again = choose_backend(ctx, layouts, "auto", opt);
  EXPECT_EQ(again.reason, BackendChoiceReason::cached);
  EXPECT_EQ(measurements, 1);

  const auto by_default = choose_backend(ctx, layouts, "", opt);  // the tuned decision wins over the CPU rule
  EXPECT_EQ(by_default.reason, BackendChoiceReason::cached);
  EXPECT_EQ(by_default.backend, first.backend);
  EXPECT_EQ(measurements, 1);

  opt.remeasure = true;
  EXPECT_EQ(choose_backend(ctx, layouts, "auto", opt).reason, BackendChoiceReason::measured);
  EXPECT_EQ(measurements, 2);

  EXPECT_THROW(choose_backend(ctx, layouts, "fastest", opt), semta::InputError);
  std::filesystem::remove_all(dir);
}

}  // namespace
