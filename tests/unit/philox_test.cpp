// Philox4x32-10 on the host (core/philox.hpp) against Random123's known
// answers; the same answers in a kernel: tests/kernels/philox_test.cpp.
#include <gtest/gtest.h>

#include "core/philox.hpp"
#include "support/philox_known_answers.hpp"

namespace {
using semta::test::kPhiloxKnownAnswers;

TEST(UnitPhilox, KnownAnswersOnHost) {
  for (const auto& k : kPhiloxKnownAnswers) EXPECT_EQ(semta::philox4x32_10(k.counter, k.key), k.expected);
}

}  // namespace
