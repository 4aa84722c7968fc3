// Several targets in one scene: the [[target]] array form, --set addressing
// by index (target[i].section.key) and for every target (target.section.key),
// per-target validation naming the target, the waypoints trajectory, and the
// resolved scene writing [[target]] back.
#include <gtest/gtest.h>

#include "core/errors.hpp"
#include "engine/plan.hpp"
#include "scenario/loader.hpp"
#include "scenario/scene_geometry.hpp"
#include "scenario/writer.hpp"
#include "sim/trajectory.hpp"

namespace {
using semta::ConfigError;
using namespace semta::scenario;

// Two targets far from each other and the units (the default units sit at x = -4000 m).
const std::string kTwoTargets = R"(
[[target]]
name = "alpha"
[target.rcs]
n_sc = 16
[target.trajectory]
model = "linear"
pos_st = [0.0, 0.0, 500.0]
vel_st = [0.0, 30.0, 0.0]

[[target]]
name = "bravo"
[target.rcs]
ave_rcs = 5.0
[target.trajectory]
model = "waypoints"
waypoints = [[0.0, 500.0, 0.0, 600.0], [10.0, 500.0, -300.0, 600.0]]
)";

std::string message_of(const std::string& text, const std::vector<std::string>& overrides = {}) {
  try {
    parse_scene(text, "scene.toml", overrides);
  } catch (const ConfigError& e) {
    return e.what();
  }
  return "no error";
}

TEST(UnitSceneTargets, OneTargetFormIsOneTargetNamedTarget) {
  const Scene s = load_default_scene({"target.rcs.n_sc=8"});
  EXPECT_EQ(target_count(s), 1);
  EXPECT_EQ(s.target_name, "target");
  EXPECT_EQ(s.rcs.n_sc, 8);
  // target[0] is the one target too.
  EXPECT_EQ(load_default_scene({"target[0].rcs.n_sc=9"}).rcs.n_sc, 9);
}

TEST(UnitSceneTargets, ArrayFormHoldsEachTargetsOwnKeys) {
  const Scene s = parse_scene(kTwoTargets, "two.toml");
  ASSERT_EQ(target_count(s), 2);
  const auto targets = scene_targets(s);
  EXPECT_EQ(targets[0].name, "alpha");
  EXPECT_EQ(targets[0].rcs.n_sc, 16);
  EXPECT_DOUBLE_EQ(targets[0].rcs.ave_rcs_dbsm, 10.0);  // the default
  EXPECT_EQ(targets[1].name, "bravo");
  EXPECT_EQ(targets[1].rcs.n_sc, 32);
  EXPECT_DOUBLE_EQ(targets[1].rcs.ave_rcs_dbsm, 5.0);
  EXPECT_EQ(targets[1].trajectory.model, TrajectoryModel::waypoints);
  ASSERT_EQ(targets[1].trajectory.waypoints.size(), 2u);
  EXPECT_DOUBLE_EQ(targets[1].trajectory.waypoints[1].position_m[1], -300.0);
}

TEST(UnitSceneTargets, UnnamedTargetsOfAnArrayAreNumbered) {
  const Scene s = parse_scene("[[target]]\n[[target]]\n[target.trajectory]\nmodel = \"static\"\npos_st = [900.0, 0.0, 500.0]\n",
                              "two.toml");
  const auto targets = scene_targets(s);
  ASSERT_EQ(targets.size(), 2u);
  EXPECT_EQ(targets[0].name, "target0");
  EXPECT_EQ(targets[1].name, "target1");
}

TEST(UnitSceneTargets, SetAddressesOneTargetByIndexOrEveryTarget) {
  const Scene one = parse_scene(kTwoTargets, "two.toml", {"target[1].rcs.n_sc=4", "target[1].name=charlie"});
  EXPECT_EQ(one.rcs.n_sc, 16);
  EXPECT_EQ(one.more_targets[0].rcs.n_sc, 4);
  EXPECT_EQ(one.more_targets[0].name, "charlie");
  const Scene every = parse_scene(kTwoTargets, "two.toml", {"target.rcs.n_sc=8"});
  EXPECT_EQ(every.rcs.n_sc, 8);
  EXPECT_EQ(every.more_targets[0].rcs.n_sc, 8);
}

TEST(UnitSceneTargets, BadIndexNamesTheFlagAndTheCount) {
  const std::string m = message_of(kTwoTargets, {"target[2].rcs.n_sc=4"});
  EXPECT_NE(m.find("--set target[2].rcs.n_sc=4"), std::string::npos) << m;
  EXPECT_NE(m.find("below 2"), std::string::npos) << m;
  EXPECT_NE(message_of(kTwoTargets, {"target[x].rcs.n_sc=4"}).find("target index"), std::string::npos);
  EXPECT_NE(message_of(kTwoTargets, {"target[0].radar.prf=4"}).find("unknown"), std::string::npos);
}

TEST(UnitSceneTargets, ValidationNamesTheTarget) {
  // The second target's specular lobe is inconsistent: the message names it and its line.
  const std::string m = message_of(kTwoTargets, {"target[1].rcs.peak_rcs=1"});
  EXPECT_NE(m.find("[target[1].rcs] peak_rcs of target \"bravo\""), std::string::npos) << m;
  EXPECT_NE(m.find("--set target[1].rcs.peak_rcs=1"), std::string::npos) << m;
}

TEST(UnitSceneTargets, TwoTargetsAtOnePointAreRefused) {
  const std::string m = message_of(kTwoTargets, {"target[1].trajectory.waypoints=[[0.0, 0.0, 0.0, 500.0], [10.0, 0.0, 300.0, 500.0]]"});
  EXPECT_NE(m.find("never meets target[0] (\"alpha\")"), std::string::npos) << m;
}

TEST(UnitSceneTargets, TargetInsideARangeBinOfAUnitIsRefusedByThePlan) {
  const Scene s = parse_scene(kTwoTargets, "two.toml",
                              {"target[1].trajectory.waypoints=[[0.0, -4000.0, 2000.0, 1.0], [10.0, -4000.0, 2000.0, 1.0]]"});
  std::string m;
  try {
    (void)semta::engine::make_plan(s);
  } catch (const ConfigError& e) {
    m = e.what();
  }
  EXPECT_NE(m.find("[target[1].trajectory] / [multi]: target \"bravo\" comes within 1 m of unit 2"), std::string::npos) << m;
}

TEST(UnitSceneTargets, NamesMustDiffer) {
  const std::string m = message_of(kTwoTargets, {"target[1].name=alpha"});
  EXPECT_NE(m.find("[target[1]] name"), std::string::npos) << m;
  EXPECT_NE(m.find("no other target has"), std::string::npos) << m;
}

TEST(UnitSceneTargets, SeveralTargetsNeedAnArray) {
  const std::string m = message_of(kTwoTargets, {"radar.n_ant=1", "radar.beamwidth=101"});
  EXPECT_NE(m.find("[radar] n_ant"), std::string::npos) << m;
}

TEST(UnitSceneTargets, WaypointsAreCheckedInOrder) {
  EXPECT_NE(message_of("[target.trajectory]\nmodel = \"waypoints\"\nwaypoints = [[0.0, 0.0, 0.0, 500.0]]\n")
                .find("at least two"),
            std::string::npos);
  const std::string m =
      message_of("[target.trajectory]\nmodel = \"waypoints\"\nwaypoints = [[5.0, 0.0, 0.0, 500.0], [1.0, 0.0, 9.0, 500.0]]\n");
  EXPECT_NE(m.find("scene.toml:3: [target.trajectory] waypoints: expected waypoint times in increasing order"),
            std::string::npos)
      << m;
  EXPECT_NE(message_of("[target.trajectory]\nwaypoints = [[0.0, 1.0]]\n").find("[t, x, y, z]"), std::string::npos);
}

TEST(UnitSceneTargets, WaypointsMoveAtConstantVelocityBetweenPoints) {
  const std::vector<Waypoint> w = {{0.0, {0.0, 0.0, 500.0}}, {10.0, {100.0, -50.0, 500.0}}, {20.0, {100.0, 50.0, 600.0}}};
  const auto mid = waypoint_state(w, 5.0);
  EXPECT_DOUBLE_EQ(mid.position_m[0], 50.0);
  EXPECT_DOUBLE_EQ(mid.position_m[1], -25.0);
  EXPECT_DOUBLE_EQ(mid.velocity_mps[0], 10.0);
  const auto second = waypoint_state(w, 15.0);
  EXPECT_DOUBLE_EQ(second.position_m[1], 0.0);
  EXPECT_DOUBLE_EQ(second.velocity_mps[1], 10.0);
  EXPECT_DOUBLE_EQ(second.velocity_mps[2], 10.0);
  EXPECT_DOUBLE_EQ(waypoint_state(w, -1.0).position_m[2], 500.0);  // before the first: at the first, at rest
  EXPECT_DOUBLE_EQ(waypoint_state(w, 99.0).velocity_mps[1], 0.0);  // after the last: at the last, at rest
  TrajectorySetup setup;
  setup.model = TrajectoryModel::waypoints;
  setup.waypoints = w;
  const auto s = semta::sim::Trajectory(setup).at(5.0);
  EXPECT_DOUBLE_EQ(s.position.x(), 50.0);
  EXPECT_DOUBLE_EQ(s.velocity.y(), -5.0);
}

TEST(UnitSceneTargets, ResolvedSceneWritesTheArrayBack) {
  const Scene a = parse_scene(kTwoTargets, "two.toml");
  const std::string text = write_scene_toml(a, "resolved");
  EXPECT_NE(text.find("\n[[target]]\n"), std::string::npos);
  const Scene b = parse_scene(text, "resolved.toml");
  EXPECT_EQ(write_scene_toml(b, ""), write_scene_toml(a, ""));
  ASSERT_EQ(target_count(b), 2);
  EXPECT_EQ(b.more_targets[0].name, "bravo");
  EXPECT_EQ(b.more_targets[0].trajectory.waypoints.size(), 2u);
  // One target keeps the [target] form.
  EXPECT_EQ(write_scene_toml(load_default_scene(), "").find("\n[[target]]\n"), std::string::npos);
}

}  // namespace
