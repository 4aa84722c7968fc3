// `semta plan` from the command line: two scenes give two plans, each naming
// what it leaves out and its memory total.
#include <gtest/gtest.h>

#include <string>

#include "support/cli.hpp"

namespace {

TEST(SystemCliPlan, PlansDifferBetweenScenes) {
  auto a = semta::test::run_cli("plan");
  auto b = semta::test::run_cli(std::string("plan ") + semta::test::kSourceDir + "/scenarios/single_unit_threshold.toml");
  EXPECT_EQ(a.status, 0) << a.err;
  EXPECT_EQ(b.status, 0) << b.err;
  EXPECT_NE(a.out, b.out);
  EXPECT_NE(b.out.find("left out  rcs_model = \"constant\""), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("total"), std::string::npos);
}

}  // namespace
