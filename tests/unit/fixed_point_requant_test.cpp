// The fixed-point requantisation rule of the bit-true model
// (host/dsp/reference/fixed_point_reference.hpp), worked by hand: rounding
// half up or truncating, saturating or wrapping, and the overflow count.
#include <gtest/gtest.h>

#include <cstdint>

#include "dsp/reference/fixed_point_reference.hpp"

namespace {
namespace fxp = semta::dsp::reference::fxp;

// The requantisation rule, worked by hand.
TEST(UnitFixedPointRequant, RoundsSaturatesAndWrapsAsDocumented) {
  std::uint64_t n = 0;
  EXPECT_EQ(fxp::requant(5, 1, 16, 0, n), 3);    // 2.5 -> 3 (half up)
  EXPECT_EQ(fxp::requant(-5, 1, 16, 0, n), -2);  // -2.5 -> -2 (half up)
  EXPECT_EQ(fxp::requant(-5, 1, 16, 1, n), -3);  // truncate: floor
  EXPECT_EQ(fxp::requant(3, -2, 16, 0, n), 12);
  EXPECT_EQ(n, 0u);
  EXPECT_EQ(fxp::requant(40000, 0, 16, 0, n), 32767);
  EXPECT_EQ(fxp::requant(-40000, 0, 16, 0, n), -32768);
  EXPECT_EQ(fxp::requant(32768, 0, 16, 2, n), -32768);  // wrap
  EXPECT_EQ(fxp::requant(1, -15, 16, 0, n), 32767);     // 2^15 does not fit
  EXPECT_EQ(fxp::requant(-1, -15, 16, 0, n), -32768);   // -2^15 does
  EXPECT_EQ(n, 4u);
  EXPECT_EQ(fxp::requant_unsigned(70000, 0, 16, 0, n), 65535u);
  EXPECT_EQ(fxp::requant_unsigned(70000, 0, 16, 2, n), 70000u - 65536u);
  EXPECT_EQ(n, 6u);
}

}  // namespace
