// The plan of a fixed-point scene shows the integer stages, the float stages
// they replace (with the reason) and only the fixed-point buffers.
#include <gtest/gtest.h>

#include "engine/plan.hpp"
#include "scenario/loader.hpp"

namespace {
using namespace semta;

TEST(UnitFixedPointPlan, ShowsTheIntegerStagesAndWhatTheyReplace) {
  const auto p = engine::make_plan(scenario::load_default_scene({"simulation.fixed_point=true"}));
  for (const char* s : {"fixed-point adc", "fixed-point range compression", "fixed-point doppler fft",
                        "fixed-point power", "fixed-point cfar"})
    EXPECT_TRUE(p.includes(s)) << s;
  for (const char* s : {"range processing", "doppler processing", "cfar"}) {
    ASSERT_NE(p.stage(s), nullptr) << s;
    EXPECT_FALSE(p.stage(s)->included) << s;
    EXPECT_NE(p.stage(s)->reason.find("replaced by fixed-point"), std::string::npos) << p.stage(s)->reason;
  }
  EXPECT_EQ(p.buffer("cfar row sums"), nullptr);  // the float CFAR is not built
  EXPECT_NE(p.buffer("fixed-point cfar row sums"), nullptr);
  const auto f = engine::make_plan(scenario::load_default_scene({}));
  EXPECT_EQ(f.stage("fixed-point adc"), nullptr);
  EXPECT_TRUE(f.includes("range processing"));
}

}  // namespace
