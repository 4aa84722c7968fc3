// The plain fills that bench/noise_bench.cpp measures the receiver-noise
// stage against (kernels/noise_fill_test.cl): they draw the beamformer's
// numbers (host/core/philox.hpp, fp64 Box-Muller) into the cube's samples
// below n_s, the 16-lane one zeroes the padding, and neither writes past its
// cube (a canary band after it). Tolerances: fp32 rounding of the 16-lane
// polynomial log and cis (2e-5, as KernelPhilox), the built-in log and
// sincos (1e-4).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/kernel.hpp"
#include "core/philox.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;

void check_fill(const char* kernel_name, bool vector_kernel, double tolerance) {
  auto& ctx = test::device_context();
  const cl_int n_p = 3, n_s = 37, n_fft = 48, channels = 2, canary = 32;
  const cl_uint epoch = 5, unit = 1, seed = 99, trial = 2;
  const std::size_t reals = static_cast<std::size_t>(n_p) * channels * n_fft * 2;
  std::vector<float> host(reals + canary, 12345.0f);
  cl::DeviceBuffer cube(ctx, host.size() * sizeof(float), "noise fill cube");
  cube.write(ctx.queue(), std::span<const float>(host));
  auto k = ctx.create_kernel("noise_fill_test.cl", kernel_name);
  cl::set_args(k.get(), cube, n_s, n_fft, channels, 1.0f, epoch, unit, seed, trial);
  if (vector_kernel) cl::launch(ctx.queue(), k.get(), {static_cast<std::size_t>(n_fft / 16), static_cast<std::size_t>(n_p), 1}, 2);
  else cl::launch(ctx.queue(), k.get(), {static_cast<std::size_t>(n_s), static_cast<std::size_t>(n_p), 1}, 2);
  cube.read(ctx.queue(), std::span<float>(host));
  for (int p = 0; p < n_p; ++p)
    for (int n = 0; n < n_fft; ++n) {
      const auto w = philox_draw({seed, trial}, static_cast<std::uint32_t>(p * n_s + n), epoch, unit,
                                 RngStream::kReceiverNoise);
      for (int c = 0; c < channels; ++c) {
        const std::size_t at = 2 * ((static_cast<std::size_t>(p) * channels + c) * n_fft + n);
        if (n >= n_s) {
          const float pad = vector_kernel ? 0.0f : 12345.0f;  // the scalar fill leaves the padding alone
          EXPECT_EQ(host[at], pad) << "p " << p << " n " << n;
          EXPECT_EQ(host[at + 1], pad) << "p " << p << " n " << n;
          continue;
        }
        const auto g = normal_pair(w[2 * c], w[2 * c + 1]);
        ASSERT_NEAR(host[at], g[0], tolerance) << "p " << p << " c " << c << " n " << n;
        ASSERT_NEAR(host[at + 1], g[1], tolerance) << "p " << p << " c " << c << " n " << n;
      }
    }
  for (int i = 0; i < canary; ++i) EXPECT_EQ(host[reals + static_cast<std::size_t>(i)], 12345.0f) << "canary " << i;
}

TEST(KernelNoiseFill, SixteenLaneFillDrawsTheBeamformersNumbers) { check_fill("noise_fill_v16", true, 2e-5); }

TEST(KernelNoiseFill, ScalarFillDrawsTheSameNumbers) { check_fill("noise_fill_scalar", false, 1e-4); }

}  // namespace
