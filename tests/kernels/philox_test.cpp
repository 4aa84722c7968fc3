// Philox4x32-10 known-answer test (Random123 tests/kat_vectors, the three
// "philox4x32 10" lines) in a kernel on the OpenCL device, and its normal
// pairs against the host's (the host's answers: tests/unit/philox_test.cpp).
#include <gtest/gtest.h>

#include <array>
#include <vector>

#include "chain_abi.h"
#include "cl/buffer.hpp"
#include "cl/kernel.hpp"
#include "core/philox.hpp"
#include "dsp/precision.hpp"
#include "support/device.hpp"
#include "support/philox_known_answers.hpp"

namespace {
using semta::test::kPhiloxKnownAnswers;

TEST(KernelPhilox, KnownAnswersOnDevice) {
  auto& ctx = semta::test::device_context();
  std::vector<std::uint32_t> ctr, key;
  for (const auto& k : kPhiloxKnownAnswers) {
    ctr.insert(ctr.end(), k.counter.begin(), k.counter.end());
    key.insert(key.end(), k.key.begin(), k.key.end());
  }
  const auto n = static_cast<cl_uint>(kPhiloxKnownAnswers.size());
  semta::cl::DeviceBuffer d_ctr(ctx, ctr.size() * 4, "kat counters"), d_key(ctx, key.size() * 4, "kat keys"),
      d_out(ctx, ctr.size() * 4, "kat out");
  d_ctr.write<std::uint32_t>(ctx.queue(), ctr);
  d_key.write<std::uint32_t>(ctx.queue(), key);
  auto kernel = ctx.create_kernel("rng_test.cl", "philox_block");
  semta::cl::set_args(kernel.get(), d_ctr, d_key, d_out, n);
  semta::cl::launch_1d(ctx.queue(), kernel.get(), n);
  auto out = d_out.read_all<std::uint32_t>(ctx.queue());
  for (std::size_t i = 0; i < kPhiloxKnownAnswers.size(); ++i)
    for (std::size_t j = 0; j < 4; ++j) EXPECT_EQ(out[4 * i + j], kPhiloxKnownAnswers[i].expected[j]) << "vector " << i << " word " << j;
}

// The Gaussian conversion of kernels/noise.h, the copy the beamforming
// kernels call, in each precision, against the host's fp64 Box-Muller from
// the same Philox draws, all four numbers of each draw. fp32: fastmath.h's
// log is good to ~1e-7 relative and its sin/cos to 2.5e-8 absolute, so the
// N(0,1) values (|x| <= 5.8 for 24-bit uniforms) are within a few ulp:
// 2e-5 absolute. fp64: the OpenCL built-ins, 1e-12. The scalar path
// (semta_normal_quad, the element cube's) must give the same bits.
void check_normal_pairs(semta::dsp::Precision precision, double tolerance) {
  auto& ctx = semta::test::device_context();
  const cl_uint n = 4096, epoch = 7, unit = 2, stream = 1, seed = 12345, trial = 3;
  const std::size_t rb = semta::dsp::real_bytes(precision);
  semta::cl::DeviceBuffer out(ctx, n * 4 * rb, "normal pairs"), quad(ctx, n * 4 * rb, "normal quads");
  auto kernel = ctx.create_kernel("rng_test.cl", "normal_pairs", semta::dsp::precision_option(precision));
  semta::cl::set_args(kernel.get(), out, quad, epoch, unit, stream, seed, trial);
  semta::cl::launch_1d(ctx.queue(), kernel.get(), n / SEMTA_LANES);
  const auto got = semta::dsp::read_reals(ctx.queue(), out, precision);
  const auto got_quad = semta::dsp::read_reals(ctx.queue(), quad, precision);
  for (cl_uint i = 0; i < n; ++i) {
    auto r = semta::philox_draw({seed, trial}, i, epoch, unit, semta::RngStream::kReceiverNoise);
    const auto g0 = semta::normal_pair(r[0], r[1]), g1 = semta::normal_pair(r[2], r[3]);
    const double want[4] = {g0[0], g0[1], g1[0], g1[1]};
    for (int k = 0; k < 4; ++k) {
      ASSERT_NEAR(got[4 * i + k], want[k], tolerance) << "sample " << i << " number " << k;
      ASSERT_EQ(got_quad[4 * i + k], got[4 * i + k]) << "sample " << i << " number " << k;
    }
  }
}

TEST(KernelPhilox, NormalPairsMatchHostSingle) { check_normal_pairs(semta::dsp::Precision::single, 2e-5); }

TEST(KernelPhilox, NormalPairsMatchHostDouble) {
  if (!semta::test::device_context().device().fp64) GTEST_SKIP() << "device has no fp64";
  check_normal_pairs(semta::dsp::Precision::fp64, 1e-12);
}

}  // namespace
