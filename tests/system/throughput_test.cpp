// Throughput switches: the sparse difference beam measures what the full
// cube measured, and concurrent units write the files sequential units write.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "core/constants.hpp"
#include "engine/run.hpp"
#include "scenario/loader.hpp"
#include "support/cli.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;

std::string file_text(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Three units, 2 s: the concurrent run (two lanes on this machine, or one
// per unit) and the sequential run give byte-identical result files.
TEST(SystemThroughput, ConcurrentUnitsWriteTheFilesSequentialUnitsWrite) {
  const auto out = test::fresh_temp_dir("concurrent");
  const std::string common = " --set multi.simulation_time=2 --set simulation.timestampfile=false";
  for (const char* on : {"true", "false"}) {
    const auto r = test::run_cli("run --out " + (out / on).string() + common +
                                 " --set simulation.concurrent_units=" + on);
    ASSERT_EQ(r.status, 0) << r.err;
  }
  for (const char* f : {"detections.csv", "tracks.csv", "tracks_multi.csv", "truth.csv"}) {
    const auto a = file_text(out / "true" / "semta" / f), b = file_text(out / "false" / "semta" / f);
    EXPECT_GT(a.size(), 100u) << f;
    EXPECT_EQ(a, b) << f;
  }
  std::filesystem::remove_all(out);
}

// With the beam on the true target (no closed loop, so the frames are the
// same whatever an angle came out as) every measurement of the sparse run
// matches the full run's: same cells, range and velocity to 1e-6 (the sum
// beam's FFTs have another batch shape, which may round differently), the
// monopulse angle to 1e-4 deg (fp32 rounding of the cross term; the angle's
// own noise is ~0.1 deg).
TEST(SystemThroughput, SparseDifferenceBeamMeasuresWhatTheFullCubeMeasured) {
  const std::vector<std::string> common = {"simulation.steering=truth", "multi.simulation_time=1.5"};
  auto with = [&](const char* mode) {
    auto o = common;
    o.push_back(std::string("simulation.difference_beam=\"") + mode + "\"");
    return engine::run_scene(scenario::load_default_scene(o), {});
  };
  const auto sparse = with("sparse"), full = with("full");
  ASSERT_EQ(sparse.result.units.size(), full.result.units.size());
  std::size_t compared = 0;
  for (std::size_t u = 0; u < full.result.units.size(); ++u) {
    const auto& a = sparse.result.units[u].measurements;
    const auto& b = full.result.units[u].measurements;
    ASSERT_EQ(a.size(), b.size()) << "unit " << u;
    for (std::size_t i = 0; i < a.size(); ++i) {
      EXPECT_EQ(a[i].frame, b[i].frame);
      EXPECT_EQ(a[i].cells, b[i].cells);
      EXPECT_NEAR(a[i].range_m, b[i].range_m, 1e-6);
      EXPECT_NEAR(a[i].radial_velocity_mps, b[i].radial_velocity_mps, 1e-6);
      EXPECT_EQ(a[i].angle_valid, b[i].angle_valid);
      if (a[i].angle_valid) EXPECT_NEAR(rad_to_deg(a[i].angle_rad), rad_to_deg(b[i].angle_rad), 1e-4) << "unit " << u;
      ++compared;
    }
  }
  EXPECT_GT(compared, 100u);
}

}  // namespace
