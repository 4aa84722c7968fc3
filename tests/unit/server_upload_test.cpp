// The upload format (server/unit_upload.hpp) and the run store
// (server/run_store.hpp), without HTTP and without the engine.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "scenario/loader.hpp"
#include "server/content_hash.hpp"
#include "server/post_client.hpp"
#include "server/run_store.hpp"
#include "server/unit_upload.hpp"
#include "engine/plan.hpp"
#include "sim/frame_clock.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/trajectory.hpp"
#include "sim/truth.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

// The default scene cut to 0.11 s: four frames of 25.6 ms.
scenario::Scene short_scene(std::vector<std::string> overrides = {}) {
  overrides.push_back("multi.simulation_time=0.11");
  return scenario::load_default_scene(overrides);
}

// A unit result of the scene: its frames at the frame clock's times, the
// truth from its trajectory (what the server checks an upload against), and
// a few measurements; frame 2 was skipped (no measurement).
engine::UnitResult small_unit(int index, const scenario::Scene& scene) {
  engine::UnitResult u;
  u.unit = sim::make_units(scene.multi).at(static_cast<std::size_t>(index));
  const auto radar = sim::derive_radar(scene);
  const sim::FrameClock clock(radar, scene.multi.simulation_time, scene.multi.timing_jitter,
                              engine::philox_key(scene.simulation));
  const sim::Trajectory trajectory(scene.trajectory);
  for (int f = 0; f < clock.frames(); ++f) {
    const double time_s = clock.measurement_time(index, f, false);
    u.truth.push_back(sim::truth_at(u.unit, f, time_s, trajectory, radar, db_to_power(scene.rcs.ave_rcs_dbsm)));
    u.truth.back().unit = index;
    engine::FrameRecord rec;
    rec.frame = f;
    rec.time_s = time_s;
    rec.integration = f == 2 ? semta::engine::FrameIntegration::skipped : semta::engine::FrameIntegration::binary;
    u.frames.push_back(rec);
    if (f == 2) continue;
    measure::Measurement m;
    m.unit = index;
    m.frame = f;
    m.time_s = time_s;
    m.range_m = u.truth.back().range_m + 1.0 / 7.0;
    m.angle_rad = u.truth.back().angle_rad + 1e-5;
    m.angle_valid = f != 3;
    m.range_var_m2 = 0.7;
    m.range_glint_var_m2 = 0.3;
    m.radial_velocity_var = 0.01;
    m.angle_var_rad2 = 1e-6;
    m.cells = 3;
    u.measurements.push_back(m);
  }
  return u;
}

TEST(UnitServerUpload, RoundTripsEveryNumberExactly) {
  const auto scene = short_scene();
  const auto u = small_unit(1, scene);
  ASSERT_EQ(u.frames.size(), 4u);
  const auto files = server::make_upload_files(scene, u);
  ASSERT_EQ(files.size(), server::kUploadFiles.size());
  const auto d = server::parse_upload(files, 1);
  EXPECT_EQ(d.unit.index, 1);
  EXPECT_EQ(d.unit.position, u.unit.position);
  EXPECT_EQ(d.unit.boresight_rad, u.unit.boresight_rad);
  ASSERT_EQ(d.truth.size(), 4u);
  ASSERT_EQ(d.frames.size(), 4u);
  EXPECT_FALSE(d.frames[2].simulated);
  EXPECT_TRUE(d.frames[3].simulated);
  ASSERT_EQ(d.measurements.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    EXPECT_EQ(d.measurements[i].range_m, u.measurements[i].range_m);  // bit for bit
    EXPECT_EQ(d.measurements[i].angle_valid, u.measurements[i].angle_valid);
    if (u.measurements[i].angle_valid) EXPECT_EQ(d.measurements[i].angle_rad, u.measurements[i].angle_rad);
    EXPECT_EQ(d.measurements[i].range_var_m2, 0.7);
    EXPECT_EQ(d.measurements[i].range_glint_var_m2, 0.3);
  }
  for (std::size_t f = 0; f < 4; ++f) {
    EXPECT_EQ(d.truth[f].angle_rad, u.truth[f].angle_rad);
    EXPECT_EQ(d.frames[f].time_s, u.frames[f].time_s);
  }
}

TEST(UnitServerUpload, DigestIsTheContentNotTheOrder) {
  const auto scene = short_scene();
  auto files = server::make_upload_files(scene, small_unit(0, scene));
  const auto d1 = server::upload_digest(files);
  server::UploadFiles copy(files.rbegin(), files.rend());
  EXPECT_EQ(server::upload_digest(copy), d1);
  files["truth.csv"] += "\n";
  EXPECT_NE(server::upload_digest(files), d1);
  EXPECT_EQ(server::sha256_hex("abc"), "ba7816bf8f01cfea414140de5dae2223b00361a396177a9cb410ff61f20015ad");  // FIPS 180-2
}

void expect_rejected(const server::UploadFiles& files, int unit, const std::string& says) {
  try {
    (void)server::parse_upload(files, unit);
    FAIL() << "accepted; expected an error saying " << says;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(says), std::string::npos) << e.what();
  }
}

TEST(UnitServerUpload, RejectsWhatIsWrongWithOneLineNamingIt) {
  const auto scene = short_scene();
  const auto good = server::make_upload_files(scene, small_unit(2, scene));
  auto f = good;
  f.erase("frames.csv");
  expect_rejected(f, 2, "part frames.csv is missing");
  f = good;
  f["../../etc/passwd"] = "x";
  expect_rejected(f, 2, "unexpected part '../../etc/passwd'");
  f = good;
  f["truth.csv"] += "\xff\xfe";
  expect_rejected(f, 2, "truth.csv: byte");
  f = good;
  f["measurements.csv"] = "unit,frame\n2,0\n";
  expect_rejected(f, 2, "measurements.csv: expected the columns");
  expect_rejected(good, 1, "expected unit 1 only");
  f = good;
  f["scenario.toml"] = "[no_such_section]\nx = 1\n";
  expect_rejected(f, 2, "scenario.toml");
  f = good;
  f["units.csv"] = "unit,x_m,y_m,z_m,boresight_deg\n2,0,0,0,0\n";
  expect_rejected(f, 2, "units.csv: column x_m");
  const auto scene1 = short_scene({"multi.num_receivers=1"});
  auto one = server::make_upload_files(scene1, small_unit(0, scene1));
  expect_rejected(one, 5, "the scene has units 0 to 0");
}

TEST(UnitServerUpload, Utf8Validation) {
  EXPECT_EQ(server::invalid_utf8_offset("plain ascii"), std::string_view::npos);
  EXPECT_EQ(server::invalid_utf8_offset("\xc3\xa9t\xc3\xa9 \xe2\x82\xac \xf0\x9f\x93\xa1"), std::string_view::npos);
  EXPECT_EQ(server::invalid_utf8_offset("ab\xc0\xaf"), 2u);          // overlong '/'
  EXPECT_EQ(server::invalid_utf8_offset("ab\xed\xa0\x80"), 2u);      // a surrogate
  EXPECT_EQ(server::invalid_utf8_offset("abc\xe2\x82"), 3u);         // truncated
  EXPECT_EQ(server::invalid_utf8_offset("\x80"), 0u);                // a lone continuation byte
  EXPECT_TRUE(server::is_valid_run_name("semta_20261216T162908Z-f59cb97da4d2"));
  EXPECT_FALSE(server::is_valid_run_name("../x"));
  EXPECT_FALSE(server::is_valid_run_name(".."));
  EXPECT_FALSE(server::is_valid_run_name("a/b"));
  EXPECT_FALSE(server::is_valid_run_name(""));
  EXPECT_FALSE(server::is_valid_run_name(std::string(101, 'a')));
}

TEST(UnitServerStore, StoresOnceStartsProcessingOnceAndSurvivesReopening) {
  const auto dir = test::fresh_temp_dir("store");
  const auto scene = short_scene();
  std::vector<server::UploadFiles> files;
  for (int u = 0; u < 3; ++u) files.push_back(server::make_upload_files(scene, small_unit(u, scene)));
  {
    server::RunStore store(dir);
    auto a = store.put_upload("r1", 0, 3, files[0]);
    EXPECT_TRUE(a.stored);
    EXPECT_FALSE(a.start_processing);
    const auto blobs = store.blob_count();
    auto again = store.put_upload("r1", 0, 3, files[0]);
    EXPECT_FALSE(again.stored);
    EXPECT_EQ(store.blob_count(), blobs);
    EXPECT_THROW(store.put_upload("r1", 0, 3, files[1]), server::Conflict);
    EXPECT_TRUE(store.put_upload("r1", 1, 3, files[1]).stored);
    const auto last = store.put_upload("r1", 2, 3, files[2]);
    EXPECT_TRUE(last.start_processing);
    EXPECT_FALSE(store.put_upload("r1", 2, 3, files[2]).start_processing);  // a duplicate starts nothing
    EXPECT_FALSE(store.request_processing("r1"));                          // already processing
    EXPECT_EQ(store.run("r1")->status, "processing");
  }
  {
    server::RunStore store(dir);  // as after a crash: the run is resumed
    ASSERT_EQ(store.runs_processing(), std::vector<std::string>{"r1"});
    const auto up = store.uploads("r1");
    ASSERT_EQ(up.size(), 3u);
    EXPECT_EQ(up.at(1), files[1]);
    EXPECT_FALSE(store.finish_processing("r1", 3, {{"metrics.json", "{}"}}, true, "ok"));
    const auto r = store.run("r1");
    EXPECT_EQ(r->status, "processed");
    EXPECT_EQ(r->times_processed, 1);
    EXPECT_EQ(store.result("r1", "metrics.json"), std::optional<std::string>("{}"));
    EXPECT_FALSE(store.result("r1", "../semta.db"));
    EXPECT_THROW(store.request_processing("nope"), InputError);
    EXPECT_TRUE(store.create_run("r2", 2));
    EXPECT_FALSE(store.create_run("r2", 2));
    EXPECT_THROW(store.create_run("r2", 3), server::Conflict);
  }
  fs::remove_all(dir);
}

}  // namespace

namespace {

TEST(UnitServerClient, UrlsTokensAndRunNames) {
  using namespace semta;
  EXPECT_EQ(server::post_url("127.0.0.1:8470"), "http://127.0.0.1:8470");  // [simulation] server_IP
  EXPECT_EQ(server::post_url("http://h:1"), "http://h:1");
  EXPECT_THROW(server::PostClient("ftp://h:1", std::nullopt), InputError);
  EXPECT_THROW(server::PostClient("http://h:1/api", std::nullopt), InputError);
  const auto a = server::run_name_for("/x/semta_20261216T162908Z", "scene A");
  EXPECT_TRUE(server::is_valid_run_name(a)) << a;
  EXPECT_EQ(a.rfind("semta_20261216T162908Z-", 0), 0u);
  EXPECT_NE(a, server::run_name_for("/x/semta_20261216T162908Z", "scene B"));
  EXPECT_TRUE(server::is_valid_run_name(server::run_name_for("/x/.hidden dir", "s")));
}

}  // namespace
