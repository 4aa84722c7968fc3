// `semta bench` from the command line on a short scene: the report's fields,
// its rates and fractions consistent with its own bytes, operations and
// times, the bytes of two kernels against their formulas worked here from
// the report's shape, and the roofline figure. No time is asserted.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include <filesystem>

#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

const nlohmann::json* kernel_named(const nlohmann::json& report, const std::string& name) {
  for (const auto& k : report["kernels"])
    if (k["kernel"] == name) return &k;
  return nullptr;
}

TEST(SystemCliBench, WritesAConsistentReportAndTheRoofline) {
  const auto out = test::fresh_temp_dir("bench-report");
  const auto r = test::run_cli("bench --out " + out.string() +
                               " --frames 2 --set radar.n_p=16 --set multi.simulation_time=0.3"
                               " --set simulation.timestampfile=false");
  ASSERT_EQ(r.status, 0) << r.err << r.out;
  EXPECT_NE(r.out.find("wrote " + (out / "bench.json").string()), std::string::npos) << r.out;
  const auto j = nlohmann::json::parse(test::read_text(out / "bench.json"));
  EXPECT_EQ(j["report"], "semta bench");
  for (const char* key : {"device", "fft_backend", "launch_tuning", "tuned", "frames", "frame", "shape", "ceilings",
                          "kernels", "families", "device_seconds_per_frame"})
    EXPECT_TRUE(j.contains(key)) << key;
  EXPECT_EQ(j["frames"], 2);
  const double copy = j["ceilings"]["copy_bytes_per_s"], peak = j["ceilings"]["fma_flops"];
  EXPECT_GT(copy, 0.0);
  EXPECT_GT(peak, 0.0);
  ASSERT_FALSE(j["kernels"].empty());

  int modelled = 0;
  for (const auto& k : j["kernels"]) {
    SCOPED_TRACE(k["kernel"].get<std::string>());
    for (const char* key : {"family", "seconds_per_frame", "seconds_per_frame_mean", "launches_per_frame"})
      EXPECT_TRUE(k.contains(key)) << key;
    EXPECT_GT(k["launches_per_frame"].get<double>(), 0.0);
    if (!k.contains("bytes_per_launch")) continue;
    ++modelled;
    for (const char* key : {"ops_per_launch", "bytes_formula", "ops_formula", "bytes_per_s", "ops_per_s",
                            "fraction_of_copy_bandwidth", "fraction_of_fma_peak"})
      EXPECT_TRUE(k.contains(key)) << key;
    const double launches = k["launches_per_frame"], seconds = k["seconds_per_frame"];
    const double bytes = k["bytes_per_frame"], ops = k["ops_per_frame"];
    EXPECT_NEAR(bytes, k["bytes_per_launch"].get<double>() * launches, 1e-9 * bytes);
    EXPECT_NEAR(ops, k["ops_per_launch"].get<double>() * launches, 1e-9 * ops);
    EXPECT_GT(bytes, 0.0);
    EXPECT_GT(ops, 0.0);
    if (seconds <= 0) continue;  // below the profiling clock's resolution
    EXPECT_NEAR(k["bytes_per_s"].get<double>(), bytes / seconds, 1e-9 * bytes / seconds);
    const double fb = k["fraction_of_copy_bandwidth"], fp = k["fraction_of_fma_peak"];
    EXPECT_NEAR(fb, bytes / seconds / copy, 1e-9 * fb);
    EXPECT_NEAR(fp, ops / seconds / peak, 1e-9 * fp);
    // A kernel cannot move its compulsory bytes much faster than the
    // device copies (some slack: a small kernel's data may sit in a cache
    // the copy's 4 MiB do not fit), nor compute faster than the FMA peak.
    EXPECT_GT(fb, 0.0);
    EXPECT_LE(fb, 1.5);
    EXPECT_GT(fp, 0.0);
    EXPECT_LE(fp, 1.5);
  }
  EXPECT_GE(modelled, 6);

  // Two formulas worked from the shape: the spectrum multiply reads and
  // writes the cube and reads the filter and the Doppler window; the row
  // prefix reads the power plane and writes n_s + 1 doubles per row.
  const auto& s = j["shape"];
  const double n_p = s["n_p"], n_s = s["n_s"], n_fft = s["n_fft"], c_cube = s["C_cube"], b = s["b"];
  EXPECT_EQ(n_p, 16);
  const auto* multiply = kernel_named(j, "spectrum_multiply");
  ASSERT_NE(multiply, nullptr);
  EXPECT_DOUBLE_EQ((*multiply)["bytes_per_launch"].get<double>(),
                   2 * n_p * c_cube * n_fft * 2 * b + n_fft * 2 * b + n_p * b);
  const auto* prefix = kernel_named(j, "cfar_row_prefix");
  ASSERT_NE(prefix, nullptr);
  EXPECT_DOUBLE_EQ((*prefix)["bytes_per_launch"].get<double>(), n_p * n_s * b + n_p * (n_s + 1) * 8);
  // The CFAR runs once per CPI of a binary frame and once on the incoherent sum.
  double cfar_launches = 0;
  for (const auto& integration : j["frame"]["integrations"])
    cfar_launches += integration == "binary" ? s["K"].get<double>() : 1.0;
  EXPECT_DOUBLE_EQ((*prefix)["launches_per_frame"].get<double>(), cfar_launches);

  EXPECT_GT(fs::file_size(out / "figures" / "benchRoofline.png"), 1000u);

  // Compared with itself, side by side; an unknown report is one line and exit 2.
  const auto again = test::run_cli("plot " + out.string());
  EXPECT_EQ(again.status, 0) << again.err;
  const auto bad = test::run_cli("bench --compare " + (out / "missing").string());
  EXPECT_EQ(bad.status, 2);
  EXPECT_EQ(bad.err_lines(), 1) << bad.err;
  fs::remove_all(out);
}

}  // namespace
