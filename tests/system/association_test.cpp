// radar.association = "gnn" on the default scene: one target, whose track
// takes the measurement nearest it under either pairing; the few frames
// with several (tentative) tracks have no contention where the greedy and
// the global pairing differ. So the global nearest neighbour gives
// nearest's detections and tracks byte for byte (same process, same FFT
// plans); a frame where they differ would show here.
#include <gtest/gtest.h>

#include "support/cli.hpp"

namespace {
namespace fs = std::filesystem;

TEST(SystemAssociation, GnnGivesTheTracksOfNearestOnTheDefaultScene) {
  const auto out = semta::test::fresh_temp_dir("association");
  const std::string args = "run --out " + out.string() + " --set simulation.timestampfile=false";
  const auto nearest = semta::test::run_cli(args + " --set simulation.filename=nearest");
  ASSERT_EQ(nearest.status, 0) << nearest.err;
  const auto gnn = semta::test::run_cli(args + " --set simulation.filename=gnn --set radar.association=gnn");
  ASSERT_EQ(gnn.status, 0) << gnn.err;
  EXPECT_NE(semta::test::read_text(out / "gnn" / "scenario.toml").find("association = \"gnn\""), std::string::npos);
  for (const char* file : {"detections.csv", "tracks.csv", "tracks_smoothed.csv", "tracks_multi.csv"})
    EXPECT_EQ(semta::test::read_text(out / "nearest" / file), semta::test::read_text(out / "gnn" / file)) << file;
  fs::remove_all(out);
}

}  // namespace
