// engine::Plan leaves out what a scene does not need, with the reason.
#include <gtest/gtest.h>

#include "engine/plan.hpp"
#include "scenario/loader.hpp"
#include "support/paths.hpp"

namespace {
using semta::engine::make_plan;

TEST(UnitPlan, DefaultSceneRunsTheWholeChain) {
  const auto p = make_plan(semta::scenario::load_default_scene());
  for (const char* s : {"rcs ensemble", "specular term", "echo synthesis", "monopulse", "cfar",
                        "binary m-of-n integration", "incoherent integration", "tracking"})
    EXPECT_TRUE(p.includes(s)) << s;
  EXPECT_FALSE(p.includes("threshold detector"));
  EXPECT_FALSE(p.per_element_synthesis) << p.stage("echo synthesis")->reason;
  EXPECT_EQ(p.scatterers, 33);
}

TEST(UnitPlan, SingleUnitThresholdSceneLeavesOutWhatItDoesNotNeed) {
  const auto def = make_plan(semta::scenario::load_default_scene());
  const auto small = make_plan(semta::scenario::load_scene_file(std::string(semta::test::kSourceDir) +
                                                                "/scenarios/single_unit_threshold.toml"));
  EXPECT_FALSE(small.includes("rcs ensemble"));
  EXPECT_NE(small.stage("rcs ensemble")->reason.find("rcs_model = \"constant\""), std::string::npos);
  EXPECT_FALSE(small.includes("specular term"));
  EXPECT_NE(small.stage("specular term")->reason.find("rcs_model = \"constant\""), std::string::npos);
  EXPECT_FALSE(small.includes("cfar"));
  EXPECT_NE(small.stage("cfar")->reason.find("detect_type = \"threshold\""), std::string::npos);
  EXPECT_TRUE(small.includes("threshold detector"));
  EXPECT_FALSE(small.includes("multistatic fusion"));
  EXPECT_NE(small.stage("multistatic fusion")->reason.find("num_receivers = 1"), std::string::npos);
  EXPECT_LT(small.device_bytes(), def.device_bytes());
  EXPECT_EQ(small.buffer("cfar row sums"), nullptr);
  EXPECT_EQ(small.buffer("noise estimate"), nullptr);
  EXPECT_NE(def.buffer("cfar row sums"), nullptr);
  EXPECT_EQ(small.scatterers, 1);
}

// Multistatic: fusion and its inputs with several units, left out with one.
TEST(UnitPlan, MultistaticFusionNeedsMoreThanOneUnit) {
  const auto def = make_plan(semta::scenario::load_default_scene());
  EXPECT_TRUE(def.multistatic);
  EXPECT_TRUE(def.includes("multistatic fusion"));
  const auto& why = def.stage("multistatic fusion")->reason;
  EXPECT_NE(why.find("num_receivers = 3"), std::string::npos) << why;
  EXPECT_NE(why.find("fusion = \"information\""), std::string::npos) << why;
  EXPECT_NE(why.find("timing_jitter"), std::string::npos) << why;
  EXPECT_TRUE(def.includes("multistatic bidirectional pass"));
  EXPECT_TRUE(def.includes("tracks_multi.csv"));
  const auto one = make_plan(semta::scenario::load_default_scene({"multi.num_receivers=1"}));
  EXPECT_FALSE(one.multistatic);
  EXPECT_FALSE(one.includes("multistatic fusion"));
  EXPECT_FALSE(one.includes("multistatic bidirectional pass"));
  EXPECT_FALSE(one.includes("tracks_multi.csv"));
  const auto no_save = make_plan(semta::scenario::load_default_scene({"simulation.save_track=false"}));
  EXPECT_TRUE(no_save.includes("multistatic fusion"));
  EXPECT_FALSE(no_save.includes("tracks_multi.csv"));
}

TEST(UnitPlan, IntegrationFollowsIntType) {
  const auto bin = make_plan(semta::scenario::load_default_scene({"radar.int_type=binary"}));
  EXPECT_TRUE(bin.binary_integration);
  EXPECT_FALSE(bin.incoherent_integration);
  EXPECT_EQ(bin.buffer("incoherent power"), nullptr);
  const auto inc = make_plan(semta::scenario::load_default_scene({"radar.int_type=incoherent"}));
  EXPECT_FALSE(inc.binary_integration);
  EXPECT_NE(inc.buffer("incoherent power"), nullptr);
}

TEST(UnitPlan, ExtendedTargetUsesPerElementSynthesis) {
  // A 2 km wide target at 4 km spans ~30 deg: the factorised path would be wrong.
  const auto p = make_plan(semta::scenario::load_default_scene({"target.rcs.dim=2000.0"}));
  EXPECT_TRUE(p.per_element_synthesis) << p.stage("echo synthesis")->reason;
  EXPECT_NE(p.buffer("beam weights"), nullptr);
}

TEST(UnitPlan, SingleElementHasNoMonopulse) {
  const auto p = make_plan(semta::scenario::load_default_scene({"radar.n_ant=1", "radar.beamwidth=120.0"}));
  EXPECT_FALSE(p.monopulse);
  EXPECT_EQ(p.buffer("cross cube"), nullptr);
}

TEST(UnitPlan, SaveMatAddsTheElementCubeUnlessReduced) {
  EXPECT_NE(make_plan(semta::scenario::load_default_scene({"simulation.save_mat=true"})).buffer("element cube"), nullptr);
  EXPECT_EQ(make_plan(semta::scenario::load_default_scene({"simulation.save_mat=true", "simulation.reduce_mat=true"}))
                .buffer("element cube"),
            nullptr);
}

}  // namespace
