// The program under hostile input outside the scene file, as a user runs it:
// numeric flags that are not numbers, small files that never end, output
// folders that cannot be made, post URLs that cannot work, campaign names
// that leave results/, campaigns too large to fit, trial records that do not
// prove themselves on resume and merge, spool entries of the wrong shape and
// a recording that shrinks while it is read. Each bad input exits 2 with one
// line naming the flag, file or field and writes nothing; a bad record or
// spool entry is a warning, set aside, and never blocks the run.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

#include "campaign/trial_fields.hpp"
#include "campaign/trial_store.hpp"
#include "core/errors.hpp"
#include "io/sigmf_reader.hpp"
#include "io/sigmf_writer.hpp"
#include "support/cli.hpp"
#include "support/trials_table.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;
using test::run_cli;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// Exit 2, one line on stderr holding every `expected`.
void expect_one_line(const test::CliResult& r, const std::string& what, const std::vector<std::string>& expected) {
  EXPECT_EQ(r.status, 2) << what << "\n" << r.err;
  EXPECT_EQ(r.err_lines(), 1) << what << "\n" << r.err;
  for (const auto& e : expected) EXPECT_NE(r.err.find(e), std::string::npos) << what << ": " << r.err;
}

TEST(SystemCliHardening, NumericFlagsThatAreNotNumbersExitTwoNamingTheFlag) {
  const auto dir = test::fresh_temp_dir("flags");
  const std::string cal = "calibrate --out " + (dir / "cal").string();
  const std::string camp = "campaign " + (dir / "none.toml").string() + " --out " + (dir / "camp").string();
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"serve --data " + (dir / "data").string() + " --max-body-mb nan", "--max-body-mb nan"},
      {"serve --data " + (dir / "data").string() + " --max-body-mb inf", "--max-body-mb inf"},
      {"serve --data " + (dir / "data").string() + " --max-body-mb -1", "--max-body-mb -1"},
      {camp + " --batch 0", "--batch 0: expected 1 to 256"},
      {camp + " --batch nan", "--batch nan"},
      {camp + " --jobs 0", "--jobs 0"},
      {camp + " --jobs -2", "--jobs -2"},
      {camp + " --jobs 1e3", "--jobs 1e3"},
      {camp + " --pocl-threads -3", "--pocl-threads -3"},
      {camp + " --pocl-threads +4", "--pocl-threads +4"},
      {camp + " --shard +1/2", "--shard +1/2"},
      {camp + " --shard 1/99999999999", "--shard 1/99999999999"},
      {cal + " --trials 0", "--trials 0"},
      {cal + " --seed -1", "--seed -1"},
      {cal + " --seed 4294967296", "--seed 4294967296"},
      {cal + " --seconds nan", "--seconds nan"},
      {cal + " --seconds inf", "--seconds inf"},
      {cal + " --ranges 2000 --ranges -5", "--ranges -5"},
      {"run --seed nan --out " + (dir / "run").string(), "--seed nan"},
      {"run --seed -1 --out " + (dir / "run").string(), "--seed -1"},
  };
  for (const auto& [args, named] : cases) {
    const auto r = run_cli(args, "timeout 60");
    expect_one_line(r, args, {named});
  }
  for (const char* d : {"data", "cal", "camp", "run"}) EXPECT_FALSE(fs::exists(dir / d)) << d;
  fs::remove_all(dir);
}

TEST(SystemCliHardening, TokenFileThatNeverEndsIsRefusedAtOnce) {
  const auto dir = test::fresh_temp_dir("token");
  fs::create_directories(dir / "run");
  for (const std::string args : {"post " + (dir / "run").string() + " http://127.0.0.1:1 --token-file /dev/zero",
                                 "serve --data " + (dir / "data").string() + " --token-file /dev/zero"}) {
    const auto r = run_cli(args, "timeout 20");
    expect_one_line(r, args, {"/dev/zero", "not a regular file", "token file"});
  }
  EXPECT_FALSE(fs::exists(dir / "data"));
  fs::remove_all(dir);
}

TEST(SystemCliHardening, PostUrlsThatCannotWorkAreRefusedBeforeTheRun) {
  const auto out = test::fresh_temp_dir("post-url");
  for (const std::string url : {"http://127.0.0.1:99999", "'http://a b:8470'", "http://:8470", "http://127.0.0.1:x"}) {
    const auto r = run_cli("run --post " + url + " --out " + out.string(), "timeout 60");
    expect_one_line(r, url, {"post URL"});
  }
  EXPECT_TRUE(fs::is_empty(out));
  fs::remove_all(out);
}

// A recording of a short one-unit run (90 MB), shared by the tests below
// and removed when the test program ends.
struct SharedRecording {
  fs::path dir = test::fresh_temp_dir("cli-hardening-rec");
  fs::path meta = dir / "semta" / "semta_unit0.sigmf-meta";
  SharedRecording() {
    const auto r = run_cli("run --out " + dir.string() +
                           " --set multi.simulation_time=0.3 --set simulation.timestampfile=false"
                           " --set multi.num_receivers=1 --set simulation.save_sigmf=true");
    EXPECT_EQ(r.status, 0) << r.err;
  }
  ~SharedRecording() {
    std::error_code ec;
    fs::remove_all(dir, ec);
  }
};

const fs::path& recording() {
  static const SharedRecording shared;
  return shared.meta;
}

TEST(SystemCliHardening, OutputFolderThatCannotBeMadeIsAUserError) {
  const auto dir = test::fresh_temp_dir("out-file");
  write(dir / "a_file", "x");
  for (const auto& out : {dir / "a_file", dir / "a_file" / "below"}) {
    auto r = run_cli("run --set multi.simulation_time=0.3 --out " + out.string(), "timeout 120");
    expect_one_line(r, "run --out " + out.string(), {"--out", out.string()});
    r = run_cli("process " + recording().string() + " --out " + out.string(), "timeout 120");
    expect_one_line(r, "process --out " + out.string(), {"--out", out.string()});
  }
  EXPECT_EQ(test::read_text(dir / "a_file"), "x");
  fs::remove_all(dir);
}

// mmap'ed, a dataset truncated under the reader killed the process with
// SIGBUS; read with pread, it is an error naming the file.
TEST(SystemCliHardening, RecordingThatShrinksWhileReadIsAnErrorNamingTheFile) {
  const auto dir = test::fresh_temp_dir("shrink");
  const auto meta = dir / recording().filename();
  fs::copy_file(recording(), meta);
  fs::copy_file(io::sigmf_data_path(recording()), io::sigmf_data_path(meta));
  io::SigmfRecording rec(meta, {});
  std::vector<unsigned char> beams;
  rec.read_cpi(0, 0, beams);  // whole: reads
  fs::resize_file(io::sigmf_data_path(meta), 0);
  try {
    rec.read_cpi(rec.frames().size() - 1, 0, beams);
    ADD_FAILURE() << "a truncated dataset was read";
  } catch (const InputError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find(io::sigmf_data_path(meta).string()), std::string::npos) << m;
    EXPECT_NE(m.find("changed while it was read"), std::string::npos) << m;
  }
  fs::remove_all(dir);
}

// The same through the program: truncated at whatever moment of `semta
// process` (before the dataset is opened or while its CPIs are read), the
// answer is exit 2 and a line naming the dataset, never a signal.
TEST(SystemCliHardening, ProcessOfARecordingTruncatedMidwayExitsTwo) {
  const auto dir = test::fresh_temp_dir("shrink-cli");
  const auto meta = dir / recording().filename();
  for (const char* delay : {"0.05", "0.3", "0.8"}) {
    fs::copy_file(recording(), meta, fs::copy_options::overwrite_existing);
    fs::copy_file(io::sigmf_data_path(recording()), io::sigmf_data_path(meta), fs::copy_options::overwrite_existing);
    fs::remove_all(dir / "out");
    // In a subshell, so that run_cli's redirections take the background process's output.
    const auto r = run_cli("process " + meta.string() + " --out " + (dir / "out").string() + " & sleep " + delay +
                               "; truncate -s 0 " + io::sigmf_data_path(meta).string() + "; wait $! )",
                           "(");
    if (r.status == 0) continue;  // finished before the truncation: nothing to see at this delay
    EXPECT_EQ(r.status, 2) << delay << "\n" << r.err;
    EXPECT_EQ(r.err_lines(), 1) << r.err;
    EXPECT_NE(r.err.find(io::sigmf_data_path(meta).filename().string()), std::string::npos) << r.err;
  }
  fs::remove_all(dir);
}

const char* kCampaign = R"(
[campaign]
name = "hard"
trials = 4
seed = 3
fft = "fftw"
set = ["multi.num_receivers=1", "multi.simulation_time=0.2", "simulation.fast_simulation=true"]
)";

// trials.csv without its measured-time columns, which differ between runs.
test::Table rows_without_times(const fs::path& p) { return test::without_times(test::read_csv(p)); }

TEST(SystemCliHardening, CampaignNameOutsideResultsAndSizesThatCannotFitAreRefusedFirst) {
  const auto dir = test::fresh_temp_dir("camp-refused");
  fs::create_directories(dir / "work");
  write(dir / "work" / "escape.toml", "[campaign]\nname = \"../escape\"\ntrials = 1\n");
  auto r = run_cli("campaign escape.toml", "cd " + (dir / "work").string() + " && timeout 60");
  expect_one_line(r, "name ../escape", {"escape.toml:2", "campaign.name", "../escape"});
  EXPECT_FALSE(fs::exists(dir / "work" / "results"));
  EXPECT_FALSE(fs::exists(dir / "escape"));

  std::string big = "[campaign]\ntrials = 10000000\n[[sweep]]\nkey = \"target.rcs.ave_rcs\"\nvalues = [";
  for (int i = 0; i < 2000; ++i) big += (i ? ", " : "") + std::to_string(i + 1);
  write(dir / "big.toml", big + "]\n");
  r = run_cli("campaign " + (dir / "big.toml").string() + " --out " + (dir / "big").string(), "timeout 60");
  expect_one_line(r, "2000 x 1e7", {"big.toml", "campaign.trials", "2000 point(s) x 10000000 trials"});
  EXPECT_FALSE(fs::exists(dir / "big"));
  fs::remove_all(dir);
}

TEST(SystemCliHardening, ResumeSetsAsideRecordsThatDoNotProveThemselvesAndRunsThemAgain) {
  const auto dir = test::fresh_temp_dir("camp-resume");
  write(dir / "c.toml", kCampaign);
  const auto out = dir / "c";
  auto r = run_cli("campaign " + (dir / "c.toml").string() + " --out " + out.string() + " --jobs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto original = rows_without_times(out / "trials.csv");
  ASSERT_EQ(original.size(), 5u);
  const auto rec = [&](int t) { return out / "records" / ("00000000" + std::to_string(t) + ".csv"); };
  const auto r0 = test::read_text(rec(0)), r2 = test::read_text(rec(2));
  write(rec(1), r0);                                            // copied under another task's name
  auto foreign = r2;                                            // a column semta never writes
  foreign.insert(foreign.find('\n', foreign.find('\n') + 1), ",injected");
  foreign.insert(foreign.size() - 1, ",1");
  write(rec(2), foreign);
  write(rec(3), r0.substr(0, r0.find('\n', r0.find('\n') + 1) + 1));  // header only
  write(rec(0), std::string("\x7f" "ELF\x02\x01\x01\0\0\0\xff\xfe", 12));  // binary
  write(out / "records" / "000000000000000000000000000001.csv", r0);      // a 30-digit name
  fs::remove(out / "trials.csv");

  r = run_cli("campaign --resume " + out.string() + " --jobs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const auto& f : {rec(0), rec(1), rec(2), rec(3), out / "records" / "000000000000000000000000000001.csv"})
    EXPECT_NE(r.err.find("warning: " + f.string()), std::string::npos) << f << "\n" << r.err;
  EXPECT_EQ(rows_without_times(out / "trials.csv"), original);
  EXPECT_EQ(fs::exists(out / "records" / "rejected" / "000000003.csv"), true);

  // The set-aside records are gone for good: the next resume warns of nothing and runs nothing.
  r = run_cli("campaign --resume " + out.string() + " --jobs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(r.err.find("warning"), std::string::npos) << r.err;
  EXPECT_EQ(rows_without_times(out / "trials.csv"), original);
  fs::remove_all(dir);
}

TEST(SystemCliHardening, MergeValidatesEveryShardBeforeItWritesAnything) {
  const auto dir = test::fresh_temp_dir("camp-merge");
  write(dir / "c.toml", kCampaign);
  for (const char* k : {"1", "2"}) {
    const auto r = run_cli("campaign " + (dir / "c.toml").string() + " --out " + (dir / ("s" + std::string(k))).string() +
                           " --shard " + k + "/2 --jobs 1");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  const auto s1 = (dir / "s1").string(), s2 = (dir / "s2").string();
  const auto refused = [&](const std::string& args, const std::vector<std::string>& expected) {
    const auto out = dir / "out";
    const auto r = run_cli("campaign merge " + out.string() + " " + args);
    expect_one_line(r, args, expected);
    EXPECT_FALSE(fs::exists(out)) << args;
  };
  refused(s1 + " " + s1, {s1, "given twice"});
  refused(s1, {"in none of the directories"});
  // A record copied from one shard into the other: both hold task 0.
  fs::copy_file(dir / "s1" / "records" / "000000000.csv", dir / "s2" / "records" / "000000000.csv");
  refused(s1 + " " + s2, {"task 0 is in both"});
  // A record of another task under task 0's name.
  fs::copy_file(dir / "s2" / "records" / "000000001.csv", dir / "s2" / "records" / "000000000.csv",
                fs::copy_options::overwrite_existing);
  refused(s2 + " " + s1, {"000000000.csv", "another task"});
  fs::remove(dir / "s2" / "records" / "000000000.csv");

  const auto r = run_cli("campaign merge " + (dir / "out").string() + " " + s1 + " " + s2);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(rows_without_times(dir / "out" / "trials.csv").size(), 5u);
  fs::remove_all(dir);
}

// One bad spool entry in an earlier run's folder made every later
// `semta run --post` fail with an internal error and an empty run directory.
TEST(SystemCliHardening, SpoolEntryOfTheWrongShapeNeverBlocksALaterRun) {
  const auto parent = test::fresh_temp_dir("spool-shape");
  fs::create_directories(parent / "earlier" / "spool");
  const auto bad = parent / "earlier" / "spool" / "unit_0.json";
  write(bad, "{}");
  const auto r = run_cli("run --out " + parent.string() +
                         " --set multi.simulation_time=0.3 --set multi.num_receivers=1"
                         " --set simulation.timestampfile=false --post http://127.0.0.1:1",
                         "timeout 300");
  EXPECT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.err.find("warning: " + bad.string()), std::string::npos) << r.err;
  EXPECT_TRUE(fs::exists(parent / "semta" / "detections.csv"));
  EXPECT_TRUE(fs::exists(parent / "earlier" / "spool" / "rejected" / "unit_0.json"));
  fs::remove_all(parent);
}

}  // namespace
