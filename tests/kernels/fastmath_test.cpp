// The kernels' inline transcendental functions (kernels/fastmath.h) against
// fp64, and the SEMTA_LANES-wide (16) Philox (kernels/philox_v16.h) bit for bit against
// Random123 on the host.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "chain_abi.h"
#include "cl/buffer.hpp"
#include "cl/kernel.hpp"
#include "core/constants.hpp"
#include "core/philox.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;

TEST(KernelFastMath, CisIsAccurateOverManyCycles) {
  auto& ctx = test::device_context();
  const std::size_t n = 1 << 16;
  std::vector<float> c(n);
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-300.0f, 300.0f);
  for (std::size_t i = 0; i < n; ++i) c[i] = i < 64 ? static_cast<float>(i) * 0.125f - 4.0f : u(rng);
  cl::DeviceBuffer in(ctx, n * 4, "cis in"), out(ctx, 2 * n * 4, "cis out");
  in.write<float>(ctx.queue(), c);
  auto k = ctx.create_kernel("fastmath_test.cl", "cis_points");
  cl::set_args(k.get(), in, out);
  cl::launch_1d(ctx.queue(), k.get(), n / SEMTA_LANES);
  const auto got = out.read_all<float>(ctx.queue());
  double worst_phase = 0, worst_mag = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t block = i / SEMTA_LANES, lane = i % SEMTA_LANES;
    const double co = got[block * 2 * SEMTA_LANES + lane], si = got[block * 2 * SEMTA_LANES + SEMTA_LANES + lane];
    const double exact = kTwoPi * (static_cast<double>(c[i]) - std::nearbyint(static_cast<double>(c[i])));
    worst_phase = std::max(worst_phase, std::abs(wrap_pi(std::atan2(si, co) - exact)));
    worst_mag = std::max(worst_mag, std::abs(std::hypot(co, si) - 1));
  }
  EXPECT_LT(worst_phase, 5e-7);  // a few fp32 ulp of the reduced angle
  EXPECT_LT(worst_mag, 5e-7);
}

TEST(KernelFastMath, LogIsAccurateOnTheUniformsOfBoxMuller) {
  auto& ctx = test::device_context();
  const std::size_t n = 1 << 16;
  std::vector<float> u(n);
  for (std::size_t i = 0; i < n; ++i) u[i] = static_cast<float>(uniform_open01(static_cast<std::uint32_t>(i * 65521u)));
  u[0] = static_cast<float>(uniform_open01(0));           // the smallest uniform
  u[1] = static_cast<float>(uniform_open01(0xffffffffu));  // the largest
  cl::DeviceBuffer in(ctx, n * 4, "log in"), out(ctx, n * 4, "log out");
  in.write<float>(ctx.queue(), u);
  auto k = ctx.create_kernel("fastmath_test.cl", "log_points");
  cl::set_args(k.get(), in, out);
  cl::launch_1d(ctx.queue(), k.get(), n / SEMTA_LANES);
  const auto got = out.read_all<float>(ctx.queue());
  double worst = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double exact = std::log(static_cast<double>(u[i]));
    worst = std::max(worst, std::abs(got[i] - exact) / std::max(1e-3, std::abs(exact)));
  }
  EXPECT_LT(worst, 1e-6);
}

TEST(KernelFastMath, VectorPhiloxEqualsRandom123) {
  auto& ctx = test::device_context();
  const std::uint32_t n = 4096, index0 = 0xfffff000u, epoch = 17, unit = 2, stream = 1, seed = 99, trial = 4;
  cl::DeviceBuffer out(ctx, 4 * n * 4, "philox out");
  auto k = ctx.create_kernel("fastmath_test.cl", "philox_points");
  cl::set_args(k.get(), out, index0, epoch, unit, stream, seed, trial);
  cl::launch_1d(ctx.queue(), k.get(), n / SEMTA_LANES);
  const auto got = out.read_all<std::uint32_t>(ctx.queue());
  for (std::uint32_t i = 0; i < n; ++i) {
    const auto want = philox4x32_10({index0 + i, epoch, unit, stream}, {seed, trial});
    const std::uint32_t block = i / SEMTA_LANES, lane = i % SEMTA_LANES;
    for (std::uint32_t w = 0; w < 4; ++w) ASSERT_EQ(got[block * 4 * SEMTA_LANES + w * SEMTA_LANES + lane], want[w]) << i << " word " << w;
  }
}

}  // namespace
