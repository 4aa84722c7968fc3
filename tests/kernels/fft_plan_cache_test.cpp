// Plan-level behaviour of the FFT backends: VkFFT's on-disk binary cache,
// the measured and cached backend choice, clFFT's reference-counted library
// setup, FFTW's unaligned and concurrent paths, and the error names.
#include <gtest/gtest.h>

#include <algorithm>
#include <complex>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>
#include <string>
#include <thread>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/fft/clfft_library.hpp"
#include "cl/fft/cache_file.hpp"
#include "cl/fft/clfft_plan.hpp"
#include "cl/fft/fastest_backend.hpp"
#include "cl/fft/fft_error.hpp"
#include "cl/fft/fft_factors.hpp"
#include "cl/fft/fftw_host_plan.hpp"
#include "cl/fft/sanitizer.hpp"
#include "cl/fft/vkfft_plan.hpp"
#include "core/errors.hpp"
#include "dsp/reference/fft_reference.hpp"
#include "support/device.hpp"

namespace {

using namespace semta::cl::fft;
using cf = std::complex<float>;

std::vector<cf> random_floats(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<cf> x(n);
  for (auto& v : x) v = {u(rng), u(rng)};
  return x;
}

// Forward transform of x on `ctx` with `plan`, read back.
std::vector<cf> forward_on_device(semta::cl::ClContext& ctx, FftPlan& plan, const std::vector<cf>& x) {
  semta::cl::DeviceBuffer buf(ctx, x.size() * sizeof(cf), "fft cache test data");
  buf.write(ctx.queue(), std::span<const cf>(x));
  plan.forward(buf.get());
  std::vector<cf> y(x.size());
  buf.read(ctx.queue(), std::span<cf>(y));
  return y;
}

double relative_l2_vs_reference(const std::vector<cf>& y, const std::vector<cf>& x, const FftLayout& l) {
  std::vector<std::complex<double>> r(x.begin(), x.end());
  if (l.axis == FftAxis::contiguous)
    semta::dsp::reference::fft_rows(r, l.rows, l.cols, false);
  else
    semta::dsp::reference::fft_columns(r, l.rows, l.cols, false);
  double num = 0, den = 0;
  for (std::size_t i = 0; i < y.size(); ++i) {
    num += std::norm(std::complex<double>(y[i]) - r[i]);
    den += std::norm(r[i]);
  }
  return std::sqrt(num / den);
}

std::vector<std::filesystem::path> files_with_prefix(const std::filesystem::path& dir, const std::string& prefix) {
  std::vector<std::filesystem::path> out;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir))
    if (e.path().filename().string().rfind(prefix, 0) == 0) out.push_back(e.path());
  return out;
}

// ---- VkFFT binary cache ----

// What a plan whose binaries are in the cache reports: loaded, except in
// ASan builds, which never load (VkfftPlan::loads_cached_binaries).
VkfftCacheOutcome loaded_or_stored() {
  return VkfftPlan::loads_cached_binaries() ? VkfftCacheOutcome::loaded : VkfftCacheOutcome::compiled_and_stored;
}

// A second context with the same cache directory loads the binaries instead
// of compiling, and the loaded kernels compute bit-for-bit the same result.
TEST(KernelFftVkfftCache, SecondPlanLoadsBinariesAndComputesTheSame) {
  const auto dir = semta::test::fresh_temp_dir("vkfft-cache");
  const auto device = semta::test::device_context().device();
  for (const FftLayout l : {FftLayout{8, 1024, FftAxis::contiguous, false}, FftLayout{64, 30, FftAxis::strided, false},
                            FftLayout{4, 2205, FftAxis::contiguous, true}}) {
    const auto x = random_floats(l.rows * l.cols * (l.double_precision ? 2 : 1), 77);
    std::vector<cf> first_result;
    {
      semta::cl::ClContext first(device, dir);
      VkfftPlan plan(first, l);
      EXPECT_EQ(plan.cache_outcome(), VkfftCacheOutcome::compiled_and_stored) << l.describe();
      first_result = forward_on_device(first, plan, x);
    }
    semta::cl::ClContext second(device, dir);
    VkfftPlan plan(second, l);
    EXPECT_EQ(plan.cache_outcome(), loaded_or_stored()) << l.describe();
    const auto again = forward_on_device(second, plan, x);
    ASSERT_EQ(again.size(), first_result.size());
    EXPECT_EQ(std::memcmp(again.data(), first_result.data(), again.size() * sizeof(cf)), 0) << l.describe();
    if (!l.double_precision) EXPECT_LT(relative_l2_vs_reference(again, x, l), 1e-6 * std::log2(l.length()));
  }
  EXPECT_EQ(files_with_prefix(dir / "fft", "vkfft-").size(), 3u);
  std::filesystem::remove_all(dir);
}

TEST(KernelFftVkfftCache, TuningIsPartOfTheKey) {
  const auto dir = semta::test::fresh_temp_dir("vkfft-tuning");
  semta::cl::ClContext ctx(semta::test::device_context().device(), dir);
  const FftLayout l{4, 256, FftAxis::contiguous, false};
  VkfftPlan defaults(ctx, l);
  EXPECT_EQ(defaults.cache_outcome(), VkfftCacheOutcome::compiled_and_stored);
  VkfftTuning tuning;
  tuning.aim_threads = 64;
  VkfftPlan tuned(ctx, l, tuning);
  EXPECT_EQ(tuned.cache_outcome(), VkfftCacheOutcome::compiled_and_stored);
  VkfftPlan tuned_again(ctx, l, tuning);
  EXPECT_EQ(tuned_again.cache_outcome(), loaded_or_stored());
  const auto x = random_floats(l.rows * l.cols, 5);
  EXPECT_LT(relative_l2_vs_reference(forward_on_device(ctx, tuned_again, x), x, l), 1e-6 * 8);
  std::filesystem::remove_all(dir);
}

// VkFFT 1.2.26 cannot round-trip the binaries of its Bluestein sub-plan on
// PoCL (it stores them as C strings), so such plans compile every time.
TEST(KernelFftVkfftCache, BluesteinLengthsAreCompiledNotCached) {
  const auto dir = semta::test::fresh_temp_dir("vkfft-bluestein");
  semta::cl::ClContext ctx(semta::test::device_context().device(), dir);
  const FftLayout l{4, 97, FftAxis::contiguous, false};
  VkfftPlan plan(ctx, l);
  EXPECT_EQ(plan.cache_outcome(), VkfftCacheOutcome::compiled_uncached);
  VkfftPlan again(ctx, l);
  EXPECT_EQ(again.cache_outcome(), VkfftCacheOutcome::compiled_uncached);
  const auto x = random_floats(l.rows * l.cols, 9);
  EXPECT_LT(relative_l2_vs_reference(forward_on_device(ctx, again, x), x, l), 1e-6 * 7);
  EXPECT_TRUE(files_with_prefix(dir / "fft", "vkfft-").empty());
  std::filesystem::remove_all(dir);
}

// A damaged cache file fails its checksum and is rebuilt, never loaded.
TEST(KernelFftVkfftCache, CorruptFileIsRebuilt) {
  const auto dir = semta::test::fresh_temp_dir("vkfft-corrupt");
  semta::cl::ClContext ctx(semta::test::device_context().device(), dir);
  const FftLayout l{4, 128, FftAxis::contiguous, false};
  { VkfftPlan plan(ctx, l); }
  const auto files = files_with_prefix(dir / "fft", "vkfft-");
  ASSERT_EQ(files.size(), 1u);
  {
    std::fstream f(files[0], std::ios::in | std::ios::out | std::ios::binary);
    f.seekp(static_cast<std::streamoff>(std::filesystem::file_size(files[0]) / 2));
    f.put('\x7f').put('\x00').put('\x13');
  }
  VkfftPlan plan(ctx, l);
  EXPECT_EQ(plan.cache_outcome(), VkfftCacheOutcome::compiled_and_stored);
  const auto x = random_floats(l.rows * l.cols, 4);
  EXPECT_LT(relative_l2_vs_reference(forward_on_device(ctx, plan, x), x, l), 1e-6 * 7);
  VkfftPlan reloaded(ctx, l);
  EXPECT_EQ(reloaded.cache_outcome(), loaded_or_stored());
  std::filesystem::remove_all(dir);
}

// ---- measured backend choice ----

TEST(KernelFftSelection, ReturnsAvailableBackendAndCachesTheDecision) {
  const auto dir = semta::test::fresh_temp_dir("fft-select");
  semta::cl::ClContext ctx(semta::test::device_context().device(), dir);
  const std::vector<FftLayout> layouts = {{8, 256, FftAxis::contiguous, false}, {64, 12, FftAxis::strided, false}};
  BackendSelectionOptions opt;
  opt.warmup = 1;
  opt.repeats = 3;
  const auto first = select_fastest_backend(ctx, layouts, opt);
  EXPECT_TRUE(first.measured);
  ASSERT_EQ(first.timings.size(), default_candidates().size());
  const BackendTiming* chosen = nullptr;
  for (const auto& t : first.timings) {
    EXPECT_TRUE(t.available) << backend_title(t.backend) << ": " << t.reason;
    if (t.backend == first.backend) chosen = &t;
  }
  ASSERT_NE(chosen, nullptr);
  for (const auto& t : first.timings)
    if (t.available) EXPECT_LE(chosen->seconds, t.seconds) << "chose a slower backend than " << backend_title(t.backend);
  EXPECT_TRUE(std::filesystem::exists(first.cache_file));

  const auto second = select_fastest_backend(ctx, layouts, opt);
  EXPECT_FALSE(second.measured);  // read back, not re-measured
  EXPECT_EQ(second.backend, first.backend);
  ASSERT_EQ(second.timings.size(), first.timings.size());
  for (std::size_t i = 0; i < first.timings.size(); ++i) {
    EXPECT_EQ(second.timings[i].backend, first.timings[i].backend);
    EXPECT_DOUBLE_EQ(second.timings[i].seconds, first.timings[i].seconds);
  }
  EXPECT_EQ(fastest_backend(ctx, layouts), first.backend);

  // Other layouts (here: the precision) are another decision.
  const std::vector<FftLayout> in_double = {{8, 256, FftAxis::contiguous, true}};
  EXPECT_TRUE(select_fastest_backend(ctx, in_double, opt).measured);
  std::filesystem::remove_all(dir);
}

TEST(KernelFftSelection, SkipsBackendsThatCannotPlanWithTheReason) {
  const auto dir = semta::test::fresh_temp_dir("fft-select-skip");
  semta::cl::ClContext ctx(semta::test::device_context().device(), dir);
  const std::vector<FftLayout> layouts = {{4, 97, FftAxis::contiguous, false}};
  BackendSelectionOptions opt;
  opt.warmup = 1;
  opt.repeats = 1;
  // clFFT as a candidate even in ASan builds: it refuses 97 before making a plan.
  opt.candidates = {FftBackend::vkfft, FftBackend::clfft, FftBackend::fftw};
  const auto sel = select_fastest_backend(ctx, layouts, opt);
  EXPECT_NE(sel.backend, FftBackend::clfft);
  bool saw_clfft = false;
  for (const auto& t : sel.timings) {
    if (t.backend != FftBackend::clfft) continue;
    saw_clfft = true;
    EXPECT_FALSE(t.available);
    EXPECT_NE(t.reason.find("97"), std::string::npos) << t.reason;
  }
  EXPECT_TRUE(saw_clfft);
  // Only an unable candidate: a typed error listing why.
  opt.candidates = {FftBackend::clfft};
  try {
    select_fastest_backend(ctx, layouts, opt);
    FAIL() << "expected FftError";
  } catch (const FftError& e) {
    EXPECT_NE(std::string(e.what()).find("clFFT"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("97"), std::string::npos) << e.what();
  }
  EXPECT_THROW(select_fastest_backend(ctx, std::vector<FftLayout>{}, opt), semta::InputError);
  std::filesystem::remove_all(dir);
}

// ---- clFFT ----

#define SEMTA_SKIP_UNDER_ASAN_FOR_CLFFT()                                                          \
  if (!clfft_usable_under_sanitizer())                                                             \
  GTEST_SKIP() << "clFFT 2.12 trips AddressSanitizer inside clfftDestroyPlan (new-delete-type-mismatch); " \
                  "set ASAN_OPTIONS=new_delete_type_mismatch=0 to run it"

TEST(KernelFftClfft, LibrarySetupIsReferenceCounted) {
  SEMTA_SKIP_UNDER_ASAN_FOR_CLFFT();
  auto& ctx = semta::test::device_context();
  const int before = ClfftLibrary::users();
  {
    ClfftPlan a(ctx, {4, 64, FftAxis::contiguous, false});
    EXPECT_EQ(ClfftLibrary::users(), before + 1);
    {
      ClfftPlan b(ctx, {64, 4, FftAxis::strided, false});
      EXPECT_EQ(ClfftLibrary::users(), before + 2);
    }
    EXPECT_EQ(ClfftLibrary::users(), before + 1);
    const auto x = random_floats(4 * 64, 1);
    EXPECT_LT(relative_l2_vs_reference(forward_on_device(ctx, a, x), x, a.layout()), 6e-6);
  }
  EXPECT_EQ(ClfftLibrary::users(), before);
  // Setup again after a full teardown works.
  ClfftPlan c(ctx, {2, 32, FftAxis::contiguous, false});
  const auto x = random_floats(64, 2);
  EXPECT_LT(relative_l2_vs_reference(forward_on_device(ctx, c, x), x, c.layout()), 5e-6);
  EXPECT_FALSE(ClfftLibrary::version().empty());
}

TEST(KernelFftClfft, UnsupportedLengthIsAClearTypedError) {
  SEMTA_SKIP_UNDER_ASAN_FOR_CLFFT();
  auto& ctx = semta::test::device_context();
  const int before = ClfftLibrary::users();
  try {
    ClfftPlan plan(ctx, {2, 2 * 3 * 17, FftAxis::strided, false});  // transforms of length rows = 2: fine
    SUCCEED();
  } catch (const FftError& e) {
    FAIL() << e.what();
  }
  try {
    ClfftPlan plan(ctx, {2 * 3 * 17, 2, FftAxis::strided, false});
    FAIL() << "expected FftUnsupported";
  } catch (const FftUnsupported& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("clFFT"), std::string::npos) << what;
    EXPECT_NE(what.find("length 102 = 2 * 3 * 17"), std::string::npos) << what;
    EXPECT_EQ(e.backend(), "clFFT");
  }
  EXPECT_EQ(ClfftLibrary::users(), before);  // the failed plan released its setup
}

// ---- FFTW on host memory ----

// A pointer whose alignment differs from the planning array's runs the
// FFTW_UNALIGNED plan: a different algorithm (no SIMD codelets), so equal
// to the aligned result only to rounding, and as accurate.
TEST(KernelFftFftwHost, MisalignedPointerIsTransformedCorrectly) {
  const FftLayout l{3, 100, FftAxis::contiguous, false};
  FftwHostPlan plan(l, 2, {});
  const auto x = random_floats(l.rows * l.cols, 8);
  std::vector<cf> aligned(x);
  plan.execute(aligned.data(), FftDirection::forward);
  std::vector<cf> storage(x.size() + 1);
  cf* shifted = storage.data() + 1;  // 8 bytes off the vector's 16-byte alignment
  std::copy(x.begin(), x.end(), shifted);
  plan.execute(shifted, FftDirection::forward);
  const std::vector<cf> unaligned(shifted, shifted + x.size());
  EXPECT_LT(relative_l2_vs_reference(aligned, x, l), 1e-6 * 7);
  EXPECT_LT(relative_l2_vs_reference(unaligned, x, l), 1e-6 * 7);
  double diff = 0, norm = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    diff += std::norm(std::complex<double>(unaligned[i]) - std::complex<double>(aligned[i]));
    norm += std::norm(std::complex<double>(aligned[i]));
  }
  EXPECT_LT(std::sqrt(diff / norm), 1e-6);
}

// Plans made on several threads at once (FFTW's planner is serialised
// inside) are all correct.
TEST(KernelFftFftwHost, ConcurrentPlanningIsSafe) {
  std::vector<double> errors(4, 1.0);
  std::vector<std::thread> threads;
  for (int t = 0; t < 4; ++t)
    threads.emplace_back([t, &errors] {
      const FftLayout l{2, static_cast<std::size_t>(60 + 4 * t), FftAxis::contiguous, t % 2 == 1};
      FftwHostPlan plan(l, 1, {});
      const auto x = random_floats(l.rows * l.cols, 30 + t);
      if (l.double_precision) {
        std::vector<std::complex<double>> d(x.begin(), x.end());
        plan.execute(d.data(), FftDirection::forward);
        std::vector<std::complex<double>> r(x.begin(), x.end());
        semta::dsp::reference::fft_rows(r, l.rows, l.cols, false);
        double num = 0, den = 0;
        for (std::size_t i = 0; i < d.size(); ++i) {
          num += std::norm(d[i] - r[i]);
          den += std::norm(r[i]);
        }
        errors[t] = std::sqrt(num / den);
      } else {
        std::vector<cf> y(x);
        plan.execute(y.data(), FftDirection::forward);
        errors[t] = relative_l2_vs_reference(y, x, l);
      }
    });
  for (auto& th : threads) th.join();
  for (int t = 0; t < 4; ++t) EXPECT_LT(errors[t], t % 2 == 1 ? 1e-13 : 1e-5) << "thread " << t;
}

// The measured plans are recorded as FFTW wisdom in the cache directory (what
// makes later runs pick the same plans without measuring).
TEST(KernelFftFftwHost, WisdomIsStoredInTheCacheDirectory) {
  const auto dir = semta::test::fresh_temp_dir("fftw-wisdom");
  { FftwHostPlan plan({16, 360, FftAxis::contiguous, false}, 2, dir); }
  const auto files = files_with_prefix(dir, "fftw-wisdom-");
  ASSERT_EQ(files.size(), 1u);
  EXPECT_GT(std::filesystem::file_size(files[0]), 0u);
  std::filesystem::remove_all(dir);
}

// The wisdom file is shared by every process on the machine, so planning
// holds its lock from reading it to writing it back (fftw_host_plan.cpp):
// another process (here util-linux `flock -n`, which fails at once on a held
// lock) cannot take it while we hold it, and can once we let go.
TEST(KernelFftFftwHost, WisdomFileLockExcludesOtherProcesses) {
  const auto dir = semta::test::fresh_temp_dir("fftw-wisdom-lock");
  const auto file = dir / "fftw-wisdom-0.txt";
  const auto lock_file = dir / ".fftw-wisdom-0.txt.lock";
  const std::string try_lock = "flock -n '" + lock_file.string() + "' true";
  {
    CacheFileLock held(file);
    ASSERT_TRUE(std::filesystem::exists(lock_file));
    EXPECT_NE(std::system(try_lock.c_str()), 0) << "another process took a held lock";
  }
  EXPECT_EQ(std::system(try_lock.c_str()), 0) << "the lock outlived its holder";
  { CacheFileLock none(std::filesystem::path{}); }  // no cache directory: holds nothing, throws nothing
  std::filesystem::remove_all(dir);
}

// ---- names and factors (host only) ----

TEST(KernelFftNames, LibraryCodesHaveTheirNames) {
  EXPECT_EQ(vkfft_result_name(3001), "VKFFT_ERROR_UNSUPPORTED_RADIX");
  EXPECT_EQ(vkfft_result_name(4031), "VKFFT_ERROR_FAILED_TO_COMPILE_PROGRAM");
  EXPECT_EQ(vkfft_result_name(123456), "VKFFT_UNKNOWN_ERROR");
  EXPECT_EQ(clfft_status_name(4097), "CLFFT_NOTIMPLEMENTED");
  EXPECT_EQ(clfft_status_name(-38), "CL_INVALID_MEM_OBJECT");
  EXPECT_EQ(vkfft_version(), 10226);
  FftError e("VkFFT", "initializeVkFFT", 3001, "VKFFT_ERROR_UNSUPPORTED_RADIX", "4 x 97");
  EXPECT_NE(std::string(e.what()).find("VkFFT call initializeVkFFT failed with VKFFT_ERROR_UNSUPPORTED_RADIX (3001)"),
            std::string::npos)
      << e.what();
}

TEST(KernelFftNames, BackendsParseAndLayoutsDescribe) {
  EXPECT_EQ(parse_backend("vkfft"), FftBackend::vkfft);
  EXPECT_EQ(parse_backend("clfft"), FftBackend::clfft);
  EXPECT_EQ(parse_backend("fftw"), FftBackend::fftw);
  EXPECT_THROW(parse_backend("cufft"), semta::InputError);
  EXPECT_EQ(factorisation(2205), "3^2 * 5 * 7^2");
  EXPECT_EQ(factorisation(97), "97");
  EXPECT_EQ(largest_prime_factor(858), 13u);
  EXPECT_EQ(largest_prime_factor(1), 1u);
  const FftLayout l{64, 4410, FftAxis::strided, false};
  EXPECT_EQ(l.length(), 64u);
  EXPECT_EQ(l.batch(), 4410u);
  EXPECT_EQ(l.bytes(), 64u * 4410u * 8u);
  EXPECT_DOUBLE_EQ(l.flops(), 5.0 * 64 * 6 * 4410);
  EXPECT_EQ(l.key(), "64x4410:s:f32");
}

}  // namespace
