// FftPlan::run_slabs (batched campaigns): slabs back to back, unpadded (VkFFT
// plans one application for all of them) and padded to the next 128 bytes
// (one launch per slab on sub-buffers), give every slab exactly the bytes
// run() gives it alone, for every backend and both axes. Bit equality, not a
// tolerance: a batched trial must reproduce its unbatched result.
#include <gtest/gtest.h>

#include <cstring>
#include <random>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/fft/fft_factors.hpp"
#include "cl/fft/fft_plan.hpp"
#include "cl/fft/sanitizer.hpp"
#include "support/device.hpp"

namespace {
using namespace semta::cl::fft;

std::vector<float> random_floats(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<float> u(-0.5f, 0.5f);
  std::vector<float> x(n);
  for (auto& v : x) v = u(rng);
  return x;
}

class KernelFftSlabs : public ::testing::TestWithParam<FftBackend> {};

TEST_P(KernelFftSlabs, EverySlabGetsTheBitsItGetsAlone) {
  const FftBackend backend = GetParam();
  if (backend == FftBackend::clfft && !clfft_usable_under_sanitizer()) GTEST_SKIP() << "clFFT under ASan (sanitizer.hpp)";
  auto& ctx = semta::test::device_context();
  const std::size_t slabs = 3;
  for (const FftLayout layout : {FftLayout{8, 96, FftAxis::contiguous, false}, FftLayout{16, 40, FftAxis::strided, false}}) {
    auto plan = make_fft_plan(ctx, backend, layout);
    const std::size_t bytes = layout.bytes();
    for (const std::size_t stride : {bytes, (bytes + 128 + 127) / 128 * 128}) {
      SCOPED_TRACE(layout.describe() + ", slab stride " + std::to_string(stride));
      const auto input = random_floats(stride * slabs / sizeof(float), 17);
      for (const FftDirection dir : {FftDirection::forward, FftDirection::inverse}) {
        semta::cl::DeviceBuffer all(ctx, stride * slabs, "slabs");
        all.write_bytes(ctx.queue(), input.data(), stride * slabs, 0, true);
        plan->run_slabs(all.get(), slabs, stride, dir);
        std::vector<unsigned char> batched(stride * slabs);
        all.read_bytes(ctx.queue(), batched.data(), batched.size(), 0);
        for (std::size_t s = 0; s < slabs; ++s) {
          semta::cl::DeviceBuffer one(ctx, bytes, "one slab");
          one.write_bytes(ctx.queue(), reinterpret_cast<const unsigned char*>(input.data()) + s * stride, bytes, 0, true);
          plan->run(one.get(), dir);
          std::vector<unsigned char> alone(bytes);
          one.read_bytes(ctx.queue(), alone.data(), bytes, 0);
          EXPECT_EQ(std::memcmp(alone.data(), batched.data() + s * stride, bytes), 0) << "slab " << s;
          // The padding between slabs is left alone.
          if (stride > bytes)
            EXPECT_EQ(std::memcmp(batched.data() + s * stride + bytes,
                                  reinterpret_cast<const unsigned char*>(input.data()) + s * stride + bytes,
                                  stride - bytes),
                      0)
                << "padding after slab " << s;
        }
      }
    }
  }
}

INSTANTIATE_TEST_SUITE_P(KernelFft, KernelFftSlabs, ::testing::ValuesIn(kAllBackends),
                         [](const auto& info) { return std::string(backend_name(info.param)); });

}  // namespace
