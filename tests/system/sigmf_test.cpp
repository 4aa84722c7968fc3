// save_sigmf and `semta process`: a run's recordings processed again give the
// run's detections and tracks bit for bit (cf32 on the fp32 chain); bad
// recordings exit 2 with one line naming the file and field, writing nothing.
#include <gtest/gtest.h>

#include <cmath>
#include <algorithm>
#include <cstring>
#include <fstream>
#include <nlohmann/json.hpp>

#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;
using json = nlohmann::json;

const std::string kShort = " --set multi.simulation_time=0.3 --set simulation.timestampfile=false";

bool same_file(const fs::path& a, const fs::path& b) { return test::read_text(a) == test::read_text(b); }

TEST(SystemSigmf, ProcessReproducesTheRunsDetectionsAndTracksExactly) {
  const auto out = test::fresh_temp_dir("sigmf");
  const auto run = test::run_cli("run --out " + (out / "run").string() + kShort +
                                 " --set multi.num_receivers=2 --set simulation.save_sigmf=true");
  ASSERT_EQ(run.status, 0) << run.err;
  const auto rd = out / "run" / "semta";
  ASSERT_TRUE(fs::exists(rd / "semta_unit0.sigmf-data"));
  ASSERT_TRUE(fs::exists(rd / "semta_unit1.sigmf-meta"));
  const auto proc = test::run_cli("process " + (rd / "semta_unit0.sigmf-meta").string() + " " +
                                  (rd / "semta_unit1.sigmf-meta").string() + " --out " + (out / "proc").string());
  ASSERT_EQ(proc.status, 0) << proc.err;
  const auto pd = out / "proc" / "semta_process";
  // The run must have measured something, or identical files prove little.
  const auto detections = test::read_text(rd / "detections.csv");
  EXPECT_GT(std::count(detections.begin(), detections.end(), '\n'), 3);
  for (const char* f : {"detections.csv", "tracks.csv", "tracks_smoothed.csv", "tracks_multi.csv", "truth.csv",
                        "errors.csv", "units.csv"})
    EXPECT_TRUE(same_file(rd / f, pd / f)) << f << " differs between the run and semta process";
  // Truth-based errors from the annotations: the same RMSEs as the run's.
  const auto mr = json::parse(test::read_text(rd / "metrics.json")), mp = json::parse(test::read_text(pd / "metrics.json"));
  EXPECT_EQ(mr.at("units").at(0).at("errors"), mp.at("units").at(0).at("errors"));
  EXPECT_EQ(mr.at("multistatic").at("track"), mp.at("multistatic").at("track"));
  EXPECT_NE(proc.out.find("track RMSE position"), std::string::npos) << proc.out;
  fs::remove_all(out);
}

// The fixed-point chain records its ADC's codes (ci16_le with the ADC scale);
// `semta process` hands them to the same fixed-point chain, whose ADC makes
// the same codes again, so the detections and tracks are the run's bit for
// bit. Both rounding modes: truncation reads each code at its cell's centre.
TEST(SystemSigmf, FixedPointRecordsAdcCodesAndProcessReproducesTheRunExactly) {
  for (const char* rounding : {"nearest", "truncate"}) {
    SCOPED_TRACE(rounding);
    const auto out = test::fresh_temp_dir("sigmf-fxp");
    const auto run = test::run_cli("run --out " + (out / "run").string() + kShort +
                                   " --set multi.num_receivers=1 --set simulation.save_sigmf=true"
                                   " --set simulation.fixed_point=true --set fixed_point.rounding=" + rounding);
    ASSERT_EQ(run.status, 0) << run.err;
    const auto rd = out / "run" / "semta";
    const auto meta = json::parse(test::read_text(rd / "semta_unit0.sigmf-meta"));
    const auto& g = meta.at("global");
    EXPECT_EQ(g.at("core:datatype"), "ci16_le");
    EXPECT_EQ(g.at("semta:adc_bits"), 12);  // the default [fixed_point] adc_bits
    EXPECT_EQ(g.at("semta:adc_rounding"), rounding);
    EXPECT_GT(g.at("semta:adc_scale").get<double>(), 0);
    // 4 bytes a sample and channel (two int16), each code within the 12-bit ADC's range.
    const auto data = test::read_text(rd / "semta_unit0.sigmf-data");
    const std::size_t samples = data.size() / (4 * g.at("core:num_channels").get<std::size_t>());
    EXPECT_EQ(samples, meta.at("captures").size() * g.at("semta:pulses_per_cpi").get<std::size_t>() *
                           g.at("semta:samples_per_pri").get<std::size_t>());
    std::int16_t lo = 0, hi = 0;
    for (std::size_t i = 0; i + 2 <= data.size(); i += 2) {
      std::int16_t v;
      std::memcpy(&v, data.data() + i, 2);
      lo = std::min(lo, v), hi = std::max(hi, v);
    }
    EXPECT_GE(lo, -2048);
    EXPECT_LE(hi, 2047);
    EXPECT_GT(hi - lo, 16) << "the codes should span more than noise quantised to a few steps";
    const auto proc = test::run_cli("process " + (rd / "semta_unit0.sigmf-meta").string() + " --out " + (out / "proc").string());
    ASSERT_EQ(proc.status, 0) << proc.err;
    const auto pd = out / "proc" / "semta_process";
    const auto detections = test::read_text(rd / "detections.csv");
    EXPECT_GT(std::count(detections.begin(), detections.end(), '\n'), 3);
    for (const char* f : {"detections.csv", "tracks.csv", "truth.csv", "errors.csv"})
      EXPECT_TRUE(same_file(rd / f, pd / f)) << f << " differs between the fixed-point run and semta process";
    fs::remove_all(out);
  }
}

TEST(SystemSigmf, RecordingsAreOnlyWrittenWhenAsked) {
  const auto out = test::fresh_temp_dir("sigmf");
  const auto run = test::run_cli("run --out " + out.string() + kShort + " --set multi.num_receivers=1");
  ASSERT_EQ(run.status, 0) << run.err;
  for (const auto& e : fs::directory_iterator(out / "semta"))
    EXPECT_EQ(e.path().string().find(".sigmf"), std::string::npos) << e.path();
  const auto plan = test::run_cli("plan --set simulation.save_sigmf=false");
  EXPECT_NE(plan.out.find("save_sigmf = false: the beams stay on the device"), std::string::npos) << plan.out;
  fs::remove_all(out);
}

TEST(SystemSigmf, ProcessPlanSaysTheSteeringIsWhatWasRecorded) {
  const auto out = test::fresh_temp_dir("sigmf");
  ASSERT_EQ(test::run_cli("run --out " + out.string() + " --set multi.simulation_time=0.1 --set multi.num_receivers=1"
                          " --set simulation.timestampfile=false --set simulation.save_sigmf=true").status, 0);
  const auto plan = test::run_cli("process --plan " + (out / "semta" / "semta_unit0.sigmf-meta").string());
  ASSERT_EQ(plan.status, 0) << plan.err;
  EXPECT_NE(plan.out.find("each frame's steering is what was recorded (no feedback loop)"), std::string::npos) << plan.out;
  EXPECT_EQ(plan.out.find("echo signal"), std::string::npos) << "a recorded chain allocates no synthesis buffers";
  fs::remove_all(out);
}

// One short recording, corrupted one way per case.
class SystemSigmfBadInput : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    dir_ = new fs::path(test::fresh_temp_dir("sigmf-bad"));
    const auto r = test::run_cli("run --out " + dir_->string() + " --set multi.simulation_time=0.1"
                                 " --set multi.num_receivers=1 --set simulation.timestampfile=false"
                                 " --set simulation.save_sigmf=true");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  static void TearDownTestSuite() {
    fs::remove_all(*dir_);
    delete dir_;
  }
  // A copy of the good recording as case/rec.sigmf-*, meta and data edited.
  fs::path copy(const std::string& name) {
    const auto d = *dir_ / name;
    fs::create_directories(d);
    fs::copy_file(*dir_ / "semta" / "semta_unit0.sigmf-meta", d / "rec.sigmf-meta", fs::copy_options::overwrite_existing);
    fs::copy_file(*dir_ / "semta" / "semta_unit0.sigmf-data", d / "rec.sigmf-data", fs::copy_options::overwrite_existing);
    return d / "rec.sigmf-meta";
  }
  static json read_meta(const fs::path& p) { return json::parse(test::read_text(p)); }
  static void write_meta(const fs::path& p, const json& j) { std::ofstream(p) << j.dump(); }
  // Exit 2, one line naming the file and `words`, and no output directory.
  void expect_refused(const fs::path& meta, const std::vector<std::string>& words) {
    const auto out = meta.parent_path() / "out";
    const auto r = test::run_cli("process " + meta.string() + " --out " + out.string());
    EXPECT_EQ(r.status, 2) << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(meta.parent_path().filename().string() + "/rec.sigmf-"), std::string::npos) << r.err;
    for (const auto& w : words) EXPECT_NE(r.err.find(w), std::string::npos) << "missing '" << w << "' in " << r.err;
    EXPECT_FALSE(fs::exists(out)) << "something was written for " << r.err;
  }
  static fs::path* dir_;
};
fs::path* SystemSigmfBadInput::dir_ = nullptr;

TEST_F(SystemSigmfBadInput, TheGoodCopyIsProcessed) {
  const auto meta = copy("good");
  const auto r = test::run_cli("process " + meta.string() + " --out " + (meta.parent_path() / "out").string());
  EXPECT_EQ(r.status, 0) << r.err;
}

TEST_F(SystemSigmfBadInput, TruncatedData) {
  const auto meta = copy("truncated");
  const auto data = meta.parent_path() / "rec.sigmf-data";
  fs::resize_file(data, fs::file_size(data) / 2 / 16 * 16);
  expect_refused(meta, {"captures[", "expected them inside the dataset", "truncated"});
}

TEST_F(SystemSigmfBadInput, SizeNotAWholeNumberOfSamples) {
  const auto meta = copy("partial");
  const auto data = meta.parent_path() / "rec.sigmf-data";
  fs::resize_file(data, fs::file_size(data) + 3);
  expect_refused(meta, {"rec.sigmf-data", "whole number of 16-byte samples"});
}

TEST_F(SystemSigmfBadInput, UnknownBigEndianAndRealDatatypes) {
  for (const auto& [type, word] : std::vector<std::pair<std::string, std::string>>{
           {"cf32_be", "big-endian"}, {"cq32_le", "unknown"}, {"rf32_le", "real"}, {"cu16_le", "unsigned"}}) {
    const auto meta = copy("type_" + type);
    auto j = read_meta(meta);
    j["global"]["core:datatype"] = type;
    write_meta(meta, j);
    expect_refused(meta, {"core:datatype", word});
  }
}

TEST_F(SystemSigmfBadInput, MissingRequiredFields) {
  for (const auto& [where, key] : std::vector<std::pair<std::string, std::string>>{
           {"global", "core:sample_rate"}, {"global", "core:datatype"}, {"global", "semta:scene"},
           {"global", "semta:unit"}, {"capture", "semta:steer_angle_rad"}, {"capture", "core:sample_start"}}) {
    const auto meta = copy("missing_" + key.substr(key.find(':') + 1));
    auto j = read_meta(meta);
    if (where == "global") j["global"].erase(key);
    else j["captures"][4].erase(key);  // the first CPI of frame 1: the frame's fields
    write_meta(meta, j);
    expect_refused(meta, {key, "required field missing"});
  }
}

TEST_F(SystemSigmfBadInput, CapturePastTheEnd) {
  const auto meta = copy("past_end");
  auto j = read_meta(meta);
  auto& last = j["captures"].back();
  last["core:sample_start"] = last["core:sample_start"].get<std::uint64_t>() + 1000;
  write_meta(meta, j);
  expect_refused(meta, {"captures[" + std::to_string(j["captures"].size() - 1) + "]", "inside the dataset"});
}

TEST_F(SystemSigmfBadInput, NanAndInfSamples) {
  for (const float bad : {std::nanf(""), INFINITY}) {
    const auto meta = copy(std::isnan(bad) ? "nan" : "inf");
    std::fstream data(meta.parent_path() / "rec.sigmf-data", std::ios::in | std::ios::out | std::ios::binary);
    data.seekp(8 * 12345 + 4);  // sample 6172, channel 1, imaginary part
    data.write(reinterpret_cast<const char*>(&bad), 4);
    data.close();
    expect_refused(meta, {"rec.sigmf-data", "sample 6172 channel 1", std::isnan(bad) ? "NaN" : "inf", "expected finite"});
  }
}

TEST_F(SystemSigmfBadInput, MetadataThatContradictsItself) {
  {  // the pulse length in samples is not t_p times the sample rate
    const auto meta = copy("pulse");
    auto j = read_meta(meta);
    j["global"]["semta:pulse_samples"] = j["global"]["semta:pulse_samples"].get<int>() * 2;
    write_meta(meta, j);
    expect_refused(meta, {"semta:pulse_samples", "ceil(t_p * core:sample_rate)"});
  }
  {  // the scene's sample rate is not the core one
    const auto meta = copy("rate");
    auto j = read_meta(meta);
    j["global"]["core:sample_rate"] = 2.5e7;
    write_meta(meta, j);
    expect_refused(meta, {"semta:scene.radar.f_s", "core:sample_rate = 25000000", "contradict"});
  }
  {  // a carrier frequency that is not the scene's
    const auto meta = copy("frequency");
    auto j = read_meta(meta);
    j["captures"][1]["core:frequency"] = 9e9;
    write_meta(meta, j);
    expect_refused(meta, {"captures[1].core:frequency", "contradict"});
  }
  {  // a later CPI of a frame steered elsewhere than its first
    const auto meta = copy("steering");
    auto j = read_meta(meta);
    j["captures"][5]["semta:steer_angle_rad"] = 0.25;
    write_meta(meta, j);
    expect_refused(meta, {"captures[5].semta:steer_angle_rad", "of the frame's first CPI"});
  }
  {  // channels against n_ant
    const auto meta = copy("channels");
    auto j = read_meta(meta);
    j["global"]["core:num_channels"] = 1;
    write_meta(meta, j);
    expect_refused(meta, {"core:num_channels", "2 (sum, difference)"});
  }
}

TEST_F(SystemSigmfBadInput, NotJson) {
  const auto meta = copy("not_json");
  std::ofstream(meta) << "{\"global\": {\"core:datatype\": ";
  expect_refused(meta, {"expected SigMF metadata (JSON)"});
}

}  // namespace
