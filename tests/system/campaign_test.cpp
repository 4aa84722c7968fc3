// `semta campaign` as a user runs it: the campaign directory contract, the
// same rows whatever the jobs or shards, a bad point refused before any
// trial, a trial replayed alone, and SIGKILL at random moments losing nothing.
// Scenes are tiny (one unit, 0.2 s, fast_simulation) so the suite stays fast.
#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <set>
#include <thread>

#include "campaign/mpi_ranks.hpp"
#include "campaign/trial_fields.hpp"
#include "campaign/trial_store.hpp"
#include "support/cli.hpp"
#include "support/trials_table.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

const char* kTinyCampaign = R"(
[campaign]
name = "tiny"
trials = 4
seed = 11
fft = "fftw"
set = ["multi.num_receivers=1", "multi.simulation_time=0.2", "simulation.fast_simulation=true"]

[[sweep]]
key = "target.rcs.ave_rcs"
values = [5.0, 12.0]

[[fidelity]]
name = "full"

[[fidelity]]
name = "few_scatterers"
set = ["target.rcs.n_sc=4"]
)";

fs::path write_campaign(const fs::path& dir, const std::string& text) {
  const auto p = dir / "campaign_in.toml";
  std::ofstream(p) << text;
  return p;
}

using test::read_csv;
using test::Table;
using test::without_times;

std::size_t column(const Table& t, const std::string& name) {
  for (std::size_t i = 0; i < t[0].size(); ++i)
    if (t[0][i] == name) return i;
  ADD_FAILURE() << "no column " << name;
  return 0;
}

TEST(SystemCampaign, RowsAreTheSameWhateverJobsAndShards) {
  const auto dir = test::fresh_temp_dir("campaign");
  const auto file = write_campaign(dir, kTinyCampaign);
  const auto f = file.string(), d = dir.string();
  auto r = test::run_cli("campaign " + f + " --out " + d + "/j1 --jobs 1");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* name : {"campaign.toml", "trials.csv", "summary.csv", "summary.json"})
    EXPECT_TRUE(fs::exists(dir / "j1" / name)) << name;
  const auto j1 = read_csv(dir / "j1" / "trials.csv");
  ASSERT_EQ(j1.size(), 1u + 4 * 4);  // header + 4 points x 4 trials
  // Point-major order, then trial; the sweep value and fidelity in every row.
  EXPECT_EQ(j1[1][column(j1, "point")], "0");
  EXPECT_EQ(j1[5][column(j1, "point")], "1");
  EXPECT_EQ(j1[5][column(j1, "fidelity")], "few_scatterers");
  EXPECT_EQ(j1[16][column(j1, "target.rcs.ave_rcs")], "12.0");
  EXPECT_EQ(j1[16][column(j1, "trial")], "3");

  r = test::run_cli("campaign " + f + " --out " + d + "/j2 --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(without_times(read_csv(dir / "j2" / "trials.csv")), without_times(j1));

  for (int k = 1; k <= 3; ++k) {
    r = test::run_cli("campaign " + f + " --out " + d + "/s" + std::to_string(k) + " --shard " + std::to_string(k) + "/3");
    ASSERT_EQ(r.status, 0) << r.err;
  }
  EXPECT_EQ(read_csv(dir / "s2" / "trials.csv").size(), 1u + 5);  // tasks 1, 4, 7, 10, 13
  r = test::run_cli("campaign merge " + d + "/m " + d + "/s1 " + d + "/s2 " + d + "/s3");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(without_times(read_csv(dir / "m" / "trials.csv")), without_times(j1));
  EXPECT_EQ(without_times(read_csv(dir / "m" / "summary.csv")), without_times(read_csv(dir / "j1" / "summary.csv")));
  EXPECT_EQ(test::read_text(dir / "m" / "campaign.toml"), test::read_text(dir / "j1" / "campaign.toml"));

  // A merge with a shard missing, or one shard twice, is refused.
  r = test::run_cli("campaign merge " + d + "/m2 " + d + "/s1 " + d + "/s2");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("in none of the directories"), std::string::npos) << r.err;
  r = test::run_cli("campaign merge " + d + "/m3 " + d + "/s1 " + d + "/s2 " + d + "/s3 " + d + "/j1");
  EXPECT_EQ(r.status, 2);
  fs::remove_all(dir);
}

// Batched trials (--batch, campaign.batch): 5 trials per point, so batches
// of 4 leave a partial one; the rows are those of the unbatched campaign,
// every column but the measured times. The batch is how the campaign runs,
// not what it is: campaign.toml is the same and a resume may change it.
TEST(SystemCampaign, BatchedAndUnbatchedTrialsAreTheSame) {
  const auto dir = test::fresh_temp_dir("campaign");
  std::string text = kTinyCampaign;
  text.replace(text.find("trials = 4"), 10, "trials = 5");
  const auto f = write_campaign(dir, text).string(), d = dir.string();
  auto r = test::run_cli("campaign " + f + " --out " + d + "/b1 --jobs 1 --batch 1");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto b1 = read_csv(dir / "b1" / "trials.csv");
  ASSERT_EQ(b1.size(), 1u + 4 * 5);
  r = test::run_cli("campaign " + f + " --out " + d + "/b4 --jobs 1 --batch 4");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto b4 = read_csv(dir / "b4" / "trials.csv");
  EXPECT_EQ(without_times(b4), without_times(b1));
  EXPECT_EQ(test::read_text(dir / "b4" / "campaign.toml"), test::read_text(dir / "b1" / "campaign.toml"));
  // What a trial cost is reported batched too: the same time columns (each
  // trial charged its share of the launches made for the whole batch,
  // DeviceTimer::share_with), with the batched stages' device time in every row.
  EXPECT_EQ(b4.front(), b1.front());
  for (const char* batched_stage : {"time_device_synthesize_echo_s", "time_device_beamform_factorised_s",
                                    "time_device_spectrum_multiply_s", "time_device_power_cross_s"}) {
    const auto c = column(b4, batched_stage);
    for (std::size_t row = 1; row < b4.size(); ++row)
      EXPECT_GT(std::stod(b4[row][c]), 0.0) << batched_stage << ", trial row " << row;
  }

  // The campaign-file key, with two workers each batching its own tasks.
  std::string keyed = text;
  keyed.replace(keyed.find("trials = 5"), 10, "trials = 5\nbatch = 3");
  const auto fk = write_campaign(dir, keyed).string();
  r = test::run_cli("campaign " + fk + " --out " + d + "/k3 --jobs 2");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(without_times(read_csv(dir / "k3" / "trials.csv")), without_times(b1));

  // Bad input: one line, exit status 2.
  r = test::run_cli("campaign " + f + " --out " + d + "/bad --batch 100000");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("--batch 100000: expected 1 to"), std::string::npos) << r.err;
  std::string zero = text;
  zero.replace(zero.find("trials = 5"), 10, "trials = 5\nbatch = 0");
  r = test::run_cli("campaign " + write_campaign(dir, zero).string() + " --out " + d + "/bad0");
  EXPECT_EQ(r.status, 2);
  EXPECT_NE(r.err.find("campaign.batch"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "bad0" / "campaign.toml"));
  fs::remove_all(dir);
}

TEST(SystemCampaign, CommonRandomNumbersAndReplay) {
  const auto dir = test::fresh_temp_dir("campaign");
  const auto file = write_campaign(dir, kTinyCampaign);
  auto r = test::run_cli("campaign " + file.string() + " --out " + (dir / "c").string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto t = read_csv(dir / "c" / "trials.csv");
  const auto rmse = column(t, "u0_meas_rmse_range_m");
  // Different trials draw different noise: their errors differ.
  EXPECT_NE(t[1][rmse], t[2][rmse]);

  // Trial 2 of point 3 replayed alone as a plain `semta run` gives the same errors.
  const auto summary = nlohmann::json::parse(test::read_text(dir / "c" / "summary.json"));
  std::string cmd = summary["points"][3]["replay_trial_0"].get<std::string>();
  ASSERT_EQ(cmd.rfind("semta run", 0), 0u) << cmd;
  const auto at = cmd.find("simulation.trial=0");
  ASSERT_NE(at, std::string::npos);
  cmd.replace(at, 18, "simulation.trial=2");
  r = test::run_cli(cmd.substr(6) + " --out " + (dir / "replay").string() +
                    " --set simulation.timestampfile=false --set simulation.filename=replay");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto m = nlohmann::json::parse(test::read_text(dir / "replay" / "replay" / "metrics.json"));
  const auto& e = m["units"][0]["errors"];
  const auto& row = t[1 + 3 * 4 + 2];
  ASSERT_EQ(row[column(t, "point")], "3");
  ASSERT_EQ(row[column(t, "trial")], "2");
  EXPECT_EQ(std::stod(row[column(t, "u0_track_rmse_position_m")]), e["track"]["rmse_position_m"].get<double>());
  EXPECT_EQ(std::stod(row[rmse]), e["measurement"]["rmse_range_m"].get<double>());
  EXPECT_EQ(std::stod(row[column(t, "u0_continuity")]), e["continuity"].get<double>());
  fs::remove_all(dir);
}

// With several units every row carries the multistatic result (multi_*),
// the same numbers the replayed run writes into metrics.json's multistatic block.
TEST(SystemCampaign, MultistaticColumnsMatchTheReplayedRun) {
  const auto dir = test::fresh_temp_dir("campaign");
  std::string text = kTinyCampaign;
  const std::string one_unit = "\"multi.num_receivers=1\", \"multi.simulation_time=0.2\"";
  text.replace(text.find(one_unit), one_unit.size(), "\"multi.num_receivers=2\", \"multi.simulation_time=1.0\"");
  text.replace(text.find("trials = 4"), 10, "trials = 1");
  text.replace(text.find("values = [5.0, 12.0]"), 20, "values = [12.0]");
  const auto r = test::run_cli("campaign " + write_campaign(dir, text).string() + " --out " + (dir / "c").string());
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("multistatic"), std::string::npos) << r.out;
  const auto t = read_csv(dir / "c" / "trials.csv");
  ASSERT_EQ(t.size(), 1u + 2);
  const auto summary = nlohmann::json::parse(test::read_text(dir / "c" / "summary.json"));
  const std::string cmd = summary["points"][0]["replay_trial_0"].get<std::string>();
  const auto replay = test::run_cli(cmd.substr(6) + " --out " + (dir / "replay").string() +
                                    " --set simulation.timestampfile=false --set simulation.filename=replay");
  ASSERT_EQ(replay.status, 0) << replay.err;
  const auto m = nlohmann::json::parse(test::read_text(dir / "replay" / "replay" / "metrics.json"))["multistatic"];
  ASSERT_TRUE(m.is_object());
  const auto& row = t[1];
  ASSERT_GT(m["track"]["samples"].get<int>(), 0);
  EXPECT_EQ(std::stoi(row[column(t, "multi_track_samples")]), m["track"]["samples"].get<int>());
  EXPECT_EQ(std::stod(row[column(t, "multi_track_rmse_position_m")]), m["track"]["rmse_position_m"].get<double>());
  EXPECT_EQ(std::stod(row[column(t, "multi_track_nees_state")]), m["track"]["nees"]["mean_state"].get<double>());
  EXPECT_EQ(std::stod(row[column(t, "multi_continuity")]), m["continuity"].get<double>());
  EXPECT_TRUE(summary["points"][0]["metrics"].contains("multi_track_rmse_position_m"));
  fs::remove_all(dir);
}

TEST(SystemCampaign, BadPointFailsBeforeAnyTrial) {
  const auto dir = test::fresh_temp_dir("campaign");
  std::string text = kTinyCampaign;
  text.replace(text.find("values = [5.0, 12.0]"), 20, "values = [5.0, 12.0, 300.0]");  // 300 dBsm: out of bounds
  const auto file = write_campaign(dir, text);
  const auto r = test::run_cli("campaign " + file.string() + " --out " + (dir / "c").string());
  EXPECT_EQ(r.status, 2);
  EXPECT_EQ(r.err_lines(), 1) << r.err;
  EXPECT_NE(r.err.find("point 4 (fidelity full, target.rcs.ave_rcs=300.0)"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "c"));

  std::string unknown = kTinyCampaign;
  unknown.replace(unknown.find("trials = 4"), 10, "trials = 4\nrepeats = 2");
  const auto r2 = test::run_cli("campaign " + write_campaign(dir, unknown).string() + " --out " + (dir / "c").string());
  EXPECT_EQ(r2.status, 2);
  EXPECT_NE(r2.err.find("campaign.repeats: unknown key"), std::string::npos) << r2.err;
  fs::remove_all(dir);
}

// send_alert in the campaign's overrides: one mail when the campaign ends
// (with 2 workers), not one per trial.
TEST(SystemCampaign, AlertFiresOnceAtTheEnd) {
  const auto dir = test::fresh_temp_dir("campaign");
  const auto fake = dir / "sendmail", mail = dir / "mail.txt";
  std::ofstream(fake) << "#!/bin/sh\ncat >> " << mail.string() << "\necho '--end of mail--' >> " << mail.string() << "\n";
  fs::permissions(fake, fs::perms::owner_all);
  std::string text = kTinyCampaign;
  text.replace(text.find("set = [\"multi.num_receivers=1\""), 7,
               "set = [\"simulation.send_alert=true\", \"simulation.alert_address=ops@example.org\", ");
  const auto r = test::run_cli("campaign " + write_campaign(dir, text).string() + " --out " + (dir / "c").string() +
                                   " --jobs 2",
                               "SEMTA_SENDMAIL=" + fake.string());
  ASSERT_EQ(r.status, 0) << r.err;
  const auto got = test::read_text(mail);
  EXPECT_NE(got.find("Subject: semta campaign finished: tiny"), std::string::npos) << got;
  EXPECT_NE(got.find("track RMSE position"), std::string::npos);
  std::size_t mails = 0;
  for (auto at = got.find("--end of mail--"); at != std::string::npos; at = got.find("--end of mail--", at + 1)) ++mails;
  EXPECT_EQ(mails, 1u);
  fs::remove_all(dir);
}

// mpirun -n 2: each rank runs half the tasks into one directory; rank 0
// writes the tables, equal to a one-process run's but for the measured times.
TEST(SystemCampaign, MpiRanksGiveTheSameRows) {
  if (!campaign::mpi_built()) GTEST_SKIP() << "built without MPI (scripts/setup.sh installs libopenmpi-dev)";
  if (std::system("command -v mpirun >/dev/null 2>&1") != 0) GTEST_SKIP() << "no mpirun";
  const auto dir = test::fresh_temp_dir("campaign");
  const auto file = write_campaign(dir, kTinyCampaign);
  auto r = test::run_cli("campaign " + file.string() + " --out " + (dir / "one").string());
  ASSERT_EQ(r.status, 0) << r.err;
  // Under LeakSanitizer (the asan preset) OpenMPI's allocations at MPI_Init are
  // never freed, and their call stacks run through MCA plugins that MPI_Finalize
  // has dlclose'd: the fast unwinder stops at that unknown module, so the
  // suppressions for libmpi/libopen-pal (scripts/lsan.supp) cannot match. The
  // slow unwinder walks on to the libmpi frames; it is set for the ranks only,
  // as it would slow every allocation of the rest of the suite.
  const char* lsan = std::getenv("LSAN_OPTIONS");
  const std::string env = lsan ? "LSAN_OPTIONS='" + std::string(lsan) + ":fast_unwind_on_malloc=0' " : "";
  const std::string cmd = env + "mpirun -n 2 --allow-run-as-root --oversubscribe " + std::string(test::kSemtaBinary) +
                          " campaign " + file.string() + " --out " + (dir / "mpi").string() + " >" +
                          (dir / "mpi.txt").string() + " 2>&1";
  ASSERT_EQ(std::system(cmd.c_str()), 0) << test::read_text(dir / "mpi.txt");
  EXPECT_EQ(without_times(read_csv(dir / "mpi" / "trials.csv")), without_times(read_csv(dir / "one" / "trials.csv")));
  fs::remove_all(dir);
}

pid_t spawn(const std::vector<std::string>& args) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    std::vector<char*> argv;
    for (const auto& a : args) argv.push_back(const_cast<char*>(a.c_str()));
    argv.push_back(nullptr);
    std::freopen("/dev/null", "w", stdout);
    std::freopen("/dev/null", "w", stderr);
    ::execv(argv[0], argv.data());
    ::_exit(127);
  }
  return pid;
}

// SIGKILL at 10 moments drawn from a fixed seed (uniform 0.05..0.8 s after each
// start, so kills land in start-up, mid-trial and mid-record alike), resuming
// each time (with 1 and 2 jobs in turn): the final trials.csv equals an
// uninterrupted run's in every column but the measured times, and every task
// has exactly one row.
TEST(SystemCampaign, SigkillAtRandomMomentsLosesNothing) {
  const auto dir = test::fresh_temp_dir("campaign");
  std::string text = kTinyCampaign;
  text.replace(text.find("trials = 4"), 10, "trials = 6");
  const auto file = write_campaign(dir, text);
  auto r = test::run_cli("campaign " + file.string() + " --out " + (dir / "ref").string());
  ASSERT_EQ(r.status, 0) << r.err;

  const std::string bin = test::kSemtaBinary, out = (dir / "killed").string();
  std::mt19937 rng(20261216);
  std::uniform_real_distribution<double> delay_s(0.05, 0.8);
  int killed = 0;
  for (int k = 0; k < 10; ++k) {
    const pid_t pid = spawn({bin, "campaign", file.string(), "--resume", out, "--jobs", k % 2 ? "2" : "1"});
    std::this_thread::sleep_for(std::chrono::duration<double>(delay_s(rng)));
    killed += ::kill(pid, SIGKILL) == 0;
    int status = 0;
    ::waitpid(pid, &status, 0);
    std::this_thread::sleep_for(std::chrono::milliseconds(50));  // the workers follow their parent (PDEATHSIG)
  }
  EXPECT_GE(killed, 5);  // most kills landed on a running campaign
  r = test::run_cli("campaign " + file.string() + " --resume " + out);
  ASSERT_EQ(r.status, 0) << r.err;
  const auto got = read_csv(dir / "killed" / "trials.csv");
  ASSERT_EQ(got.size(), 1u + 4 * 6);
  std::set<std::string> keys;
  for (std::size_t i = 1; i < got.size(); ++i)
    keys.insert(got[i][column(got, "point")] + "/" + got[i][column(got, "trial")]);
  EXPECT_EQ(keys.size(), 24u);
  EXPECT_EQ(without_times(got), without_times(read_csv(dir / "ref" / "trials.csv")));
  for (const auto& e : fs::directory_iterator(dir / "killed" / "records"))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << e.path();
  fs::remove_all(dir);
}

}  // namespace
