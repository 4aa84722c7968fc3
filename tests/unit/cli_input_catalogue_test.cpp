// Catalogues of bad input outside the scene file, each case refused with one
// typed error naming the file, flag or field: campaign files (names that
// leave results/, sizes that cannot fit), trial records that do not prove
// which task and campaign they belong to, numeric flags that are not
// numbers, small files that are not small or not files, spool entries of the
// wrong shape, post URLs that cannot work and token files.
#include <gtest/gtest.h>
#include <sys/stat.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "campaign/campaign_file.hpp"
#include "campaign/trial_fields.hpp"
#include "campaign/trial_store.hpp"
#include "core/errors.hpp"
#include "core/numeric_text.hpp"
#include "core/small_file.hpp"
#include "server/post_client.hpp"
#include "server/post_server.hpp"
#include "support/cli.hpp"

namespace {
using namespace semta;
namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

std::string message_of(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "<no InputError>";
}

// ---- campaign files --------------------------------------------------------

struct BadCampaign {
  const char* name;
  std::string toml;
  std::vector<std::string> expected;
};

std::string big_sweep(int values, long long trials) {
  std::string t = "[campaign]\ntrials = " + std::to_string(trials) + "\n[[sweep]]\nkey = \"target.rcs.ave_rcs\"\nvalues = [";
  for (int i = 0; i < values; ++i) t += (i ? ", " : "") + std::to_string(i + 1);
  return t + "]\n";
}

const std::vector<BadCampaign>& campaign_catalogue() {
  static const std::vector<BadCampaign> c = {
      {"name_dotdot", "[campaign]\nname = \"..\"\ntrials = 1\n", {"c.toml:2", "campaign.name", "folder name"}},
      {"name_parent_path", "[campaign]\nname = \"../escape\"\ntrials = 1\n", {"campaign.name", "'/'", "../escape"}},
      {"name_absolute", "[campaign]\nname = \"/tmp/x\"\ntrials = 1\n", {"campaign.name"}},
      {"name_dot", "[campaign]\nname = \".\"\ntrials = 1\n", {"campaign.name"}},
      {"name_empty", "[campaign]\nname = \"\"\ntrials = 1\n", {"campaign.name"}},
      {"name_backslash", "[campaign]\nname = \"a\\\\b\"\ntrials = 1\n", {"campaign.name"}},
      {"name_control", "[campaign]\nname = \"a\\u0007b\"\ntrials = 1\n", {"campaign.name", "a?b"}},
      {"name_too_long", "[campaign]\nname = \"" + std::string(200, 'n') + "\"\ntrials = 1\n", {"campaign.name", "128"}},
      {"tasks_2000_values_x_1e7_trials", big_sweep(2000, 10'000'000),
       {"campaign.trials", "2000 point(s) x 10000000 trials", "at most 10000000"}},
      {"tasks_just_over", big_sweep(2, 5'000'001), {"campaign.trials", "at most 10000000"}},
      {"points_over", big_sweep(400, 1) + "[[sweep]]\nkey = \"radar.prf\"\nvalues = [" + [] {
         std::string v;
         for (int i = 0; i < 300; ++i) v += (i ? ", " : "") + std::to_string(1000 + i);
         return v;
       }() + "]\n",
       {"sweep", "more than 100000 points"}},
  };
  return c;
}

class UnitCampaignFileCatalogue : public ::testing::TestWithParam<std::size_t> {};

TEST_P(UnitCampaignFileCatalogue, RefusedWithOneClearLine) {
  const auto& bad = campaign_catalogue()[GetParam()];
  SCOPED_TRACE(bad.name);
  const auto msg = message_of([&] { (void)campaign::parse_campaign(bad.toml, "c.toml", "."); });
  EXPECT_EQ(msg.find('\n'), std::string::npos) << msg;
  for (const auto& e : bad.expected) EXPECT_NE(msg.find(e), std::string::npos) << msg << "\n  expected: " << e;
}

INSTANTIATE_TEST_SUITE_P(Unit, UnitCampaignFileCatalogue,
                         ::testing::Range<std::size_t>(0, campaign_catalogue().size()),
                         [](const auto& info) { return std::string(campaign_catalogue()[info.param].name); });

TEST(UnitCampaignFileBounds, TheLargestCampaignThatFitsParses) {
  const auto c = campaign::parse_campaign(big_sweep(2000, 5000), "c.toml", ".");
  EXPECT_EQ(campaign::task_count(c, campaign::campaign_points(c).size()), 10'000'000);
}

// A resume parses campaign.toml back: control characters in strings must survive the trip.
TEST(UnitCampaignFileBounds, ControlCharactersInStringsRoundTripThroughCampaignToml) {
  const auto c = campaign::parse_campaign(
      "[campaign]\ntrials = 1\nset = [\"simulation.filename=\\\"a\\tb\\\"\"]\n[[sweep]]\nkey = \"simulation.filename\"\n"
      "values = [\"x\\ny\", \"z\\u0001\"]\n",
      "c.toml", ".");
  const auto back = campaign::parse_campaign(campaign::write_campaign_toml(c), "campaign.toml", ".");
  EXPECT_EQ(back.overrides, c.overrides);
  ASSERT_EQ(back.sweep.size(), 1u);
  EXPECT_EQ(back.sweep[0].values, c.sweep[0].values);
}

TEST(UnitCampaignFileBounds, CampaignFileThatIsNotAFileIsRefused) {
  EXPECT_NE(message_of([] { (void)campaign::load_campaign_file("/dev/zero"); }).find("not a regular file"),
            std::string::npos);
  EXPECT_NE(message_of([] { (void)campaign::load_campaign_file("/"); }).find("not a regular file"), std::string::npos);
}

// ---- trial records ---------------------------------------------------------

class UnitTrialRecordCatalogue : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::fresh_temp_dir("records");
    c_ = campaign::parse_campaign(
        "[campaign]\nname = \"r\"\ntrials = 2\nseed = 5\n[[fidelity]]\nname = \"a\"\n[[fidelity]]\nname = \"b\"\n", "c.toml",
        ".");
    points_ = campaign::campaign_points(c_);
    store_.emplace(dir_, campaign::campaign_identity(c_));
    store_->create();
    for (long long t = 0; t < 4; ++t) store_->write(t, good(t));
  }
  void TearDown() override { fs::remove_all(dir_); }

  campaign::Fields good(long long t) const {
    auto f = campaign::id_fields(c_, points_[static_cast<std::size_t>(t / 2)], static_cast<int>(t % 2));
    f.push_back({"wall_s", "0.25"});
    f.push_back({"track_rmse_position_m", std::to_string(t + 1)});
    f.push_back({"u0_meas_samples", "12"});
    f.push_back({"time_device_cfar_s", "0.001"});
    f.push_back({"first_track_sim_s", ""});
    return f;
  }
  std::string text(long long t) const { return test::read_text(store_->path(t)); }
  std::string check(long long t) const { return store_->check(t, c_, points_); }

  fs::path dir_;
  campaign::Campaign c_;
  std::vector<campaign::Point> points_;
  std::optional<campaign::TrialStore> store_;
};

TEST_F(UnitTrialRecordCatalogue, GoodRecordsPass) {
  for (long long t = 0; t < 4; ++t) EXPECT_EQ(check(t), "") << t;
  EXPECT_TRUE(store_->audit(c_, points_).empty());
}

TEST_F(UnitTrialRecordCatalogue, RecordCopiedUnderAnotherTaskIsRefused) {
  write(store_->path(1), text(0));
  EXPECT_NE(check(1).find("another task"), std::string::npos) << check(1);
  // The same with the first line made to fit: the columns still say task 0.
  auto t = text(0);
  t.replace(t.find("task 0"), 6, "task 1");
  write(store_->path(1), t);
  EXPECT_NE(check(1).find("trial = \"0\", expected \"1\""), std::string::npos) << check(1);
}

TEST_F(UnitTrialRecordCatalogue, RecordOfAnotherCampaignIsRefused) {
  const campaign::TrialStore other(dir_ / "other", "0123456789abcdef");
  other.create();
  other.write(0, good(0));
  write(store_->path(0), test::read_text(other.path(0)));
  EXPECT_NE(check(0).find("another campaign"), std::string::npos) << check(0);
}

TEST_F(UnitTrialRecordCatalogue, ForeignColumnsAreRefused) {
  auto f = good(2);
  f.push_back({"injected", "1"});
  store_->write(2, f);
  EXPECT_NE(check(2).find("\"injected\" is not one semta writes"), std::string::npos) << check(2);
  f = good(2);
  f.push_back({"wall_s", "3"});
  store_->write(2, f);
  EXPECT_NE(check(2).find("wall_s twice"), std::string::npos) << check(2);
  f = good(2);
  f[f.size() - 2].value = "=cmd()";
  store_->write(2, f);
  EXPECT_NE(check(2).find("expected a number"), std::string::npos) << check(2);
}

TEST_F(UnitTrialRecordCatalogue, HeaderOnlyBinaryEmptyAndOldRecordsAreRefused) {
  const auto t = text(3);
  write(store_->path(3), t.substr(0, t.find('\n', t.find('\n') + 1) + 1));  // proof and header
  EXPECT_NE(check(3).find("a header and one row"), std::string::npos) << check(3);
  write(store_->path(3), std::string("\x7f" "ELF\x02\x01\x01\0\0\0", 10));
  EXPECT_NE(check(3).find("control characters"), std::string::npos) << check(3);
  write(store_->path(3), "");
  EXPECT_NE(check(3).find("not a trial record"), std::string::npos) << check(3);
  write(store_->path(3), t.substr(t.find('\n') + 1));  // no proof line
  EXPECT_NE(check(3).find("not a trial record"), std::string::npos) << check(3);
  write(store_->path(3), std::string(campaign::kMaxTrialRecordBytes + 1, 'x'));
  EXPECT_NE(check(3).find("larger than"), std::string::npos) << check(3);
}

TEST_F(UnitTrialRecordCatalogue, AuditNamesFilesThatAreNoTaskAndSetsThemAside) {
  write(store_->dir() / "000000000000000000000000000001.csv", text(0));
  write(store_->dir() / "000000007.csv", text(0));  // task 7 of a 4-task campaign
  write(store_->path(1), text(0));
  const auto rejected = store_->audit(c_, points_);
  ASSERT_EQ(rejected.size(), 3u);
  EXPECT_NE(rejected[0].reason.find("not a record name"), std::string::npos) << rejected[0].reason;
  EXPECT_NE(rejected[1].reason.find("another task"), std::string::npos) << rejected[1].reason;
  EXPECT_NE(rejected[2].reason.find("not in the campaign"), std::string::npos) << rejected[2].reason;
  for (const auto& r : rejected) {
    const auto dest = store_->set_aside(r.file);
    EXPECT_TRUE(fs::exists(dest));
    EXPECT_FALSE(fs::exists(r.file));
  }
  EXPECT_EQ(store_->done(), (std::set<long long>{0, 2, 3}));
  EXPECT_TRUE(store_->audit(c_, points_).empty());
}

// ---- numeric flags ---------------------------------------------------------

TEST(UnitNumericFlags, IntegersAreDigitsInRange) {
  for (const char* bad : {"nan", "inf", "-3", "+3", "0", "257", "1e2", " 1", "1 ", "0x10", "", "1.0",
                          "99999999999999999999999"})
    EXPECT_NE(integer_text_error(bad, 1, 256), "") << bad;
  for (const char* good : {"1", "256", "007"}) EXPECT_EQ(integer_text_error(good, 1, 256), "") << good;
  EXPECT_EQ(integer_text_error("0", 1, 256), "expected 1 to 256 (an integer)");
}

TEST(UnitNumericFlags, RealsAreFinitePlainNumbersInRange) {
  for (const char* bad : {"nan", "NaN", "inf", "-inf", "infinity", "-1", "+1", "1e999", "0x1p3", ".", "1e", "e5",
                          "", " 1", "1,5", "0", "5000"})
    EXPECT_NE(real_text_error(bad, 0.001, 4096), "") << bad;
  for (const char* good : {"64", "0.5", ".5", "1e3", "1E-2", "4096"})
    EXPECT_EQ(real_text_error(good, 0.001, 4096), "") << good;
}

// ---- small files -----------------------------------------------------------

TEST(UnitSmallFile, OnlyRegularFilesWithinTheBoundAreRead) {
  const auto dir = test::fresh_temp_dir("small-file");
  const SmallFile kind{"token file", 16};
  EXPECT_NE(message_of([&] { (void)read_small_file("/dev/zero", kind); }).find("/dev/zero: not a regular file"),
            std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_small_file(dir, kind); }).find("not a regular file"), std::string::npos);
  const auto fifo = dir / "fifo";
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  EXPECT_NE(message_of([&] { (void)read_small_file(fifo, kind); }).find("not a regular file"), std::string::npos);
  write(dir / "big", std::string(17, 'x'));
  EXPECT_NE(message_of([&] { (void)read_small_file(dir / "big", kind); }).find("larger than 16 bytes"), std::string::npos);
  EXPECT_NE(message_of([&] { (void)read_small_file(dir / "missing", kind); }).find("cannot open the token file"),
            std::string::npos);
  write(dir / "ok", std::string(16, 'y'));
  EXPECT_EQ(read_small_file(dir / "ok", kind), std::string(16, 'y'));
  EXPECT_THROW((void)read_small_file(dir / "big", {"record", 16, false}), IoError);
  fs::remove_all(dir);
}

TEST(UnitSmallFile, TokenFileReadableByOthersIsWarnedAbout) {
  const auto dir = test::fresh_temp_dir("token");
  const auto tok = dir / "token";
  write(tok, "  secret \nsecond line\n");
  ASSERT_EQ(::chmod(tok.c_str(), 0644), 0);
  testing::internal::CaptureStderr();
  EXPECT_EQ(server::read_token_file(tok), "secret");
  auto err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("warning: " + tok.string() + ": the token file can be read by other users"), std::string::npos)
      << err;
  ASSERT_EQ(::chmod(tok.c_str(), 0600), 0);
  testing::internal::CaptureStderr();
  EXPECT_EQ(server::read_token_file(tok), "secret");
  err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err, "");
  EXPECT_THROW((void)server::read_token_file("/dev/zero"), InputError);
  fs::remove_all(dir);
}

// ---- spool entries ---------------------------------------------------------

struct BadSpool {
  const char* name;
  std::string json;
  std::string expected;
};

TEST(UnitSpoolEntryCatalogue, WrongShapesAreInputErrorsNamingTheFile) {
  const auto dir = test::fresh_temp_dir("spool-entries");
  const std::vector<BadSpool> cases = {
      {"empty_object", "{}", "expected an object of \"run\", \"unit\" and \"files\""},
      {"array", "[1,2]", "expected an object"},
      {"string_unit", R"({"run":"r-1","unit":"0","files":{"a":"b"}})", "unit: expected a unit index"},
      {"negative_unit", R"({"run":"r-1","unit":-1,"files":{"a":"b"}})", "unit: expected a unit index"},
      {"unit_of_another_file", R"({"run":"r-1","unit":3,"files":{"a":"b"}})", "not the unit of its file name"},
      {"run_not_a_string", R"({"run":5,"unit":0,"files":{"a":"b"}})", "run: expected the run's name"},
      {"run_with_slash", R"({"run":"../x","unit":0,"files":{"a":"b"}})", "run: expected letters"},
      {"files_not_texts", R"({"run":"r-1","unit":0,"files":{"a":1}})", "files.a: expected the file's text"},
      {"files_empty", R"({"run":"r-1","unit":0,"files":{}})", "files: expected an object"},
      {"extra_key", R"({"run":"r-1","unit":0,"files":{"a":"b"},"x":1})", "expected an object"},
      {"not_json", "{\"run\":", "not JSON"},
      {"null", "null", "expected an object"},
  };
  for (const auto& c : cases) {
    SCOPED_TRACE(c.name);
    const auto p = dir / "unit_0.json";
    write(p, c.json);
    const auto msg = message_of([&] { (void)server::read_spool_entry(p); });
    EXPECT_NE(msg.find(p.string() + ": "), std::string::npos) << msg;
    EXPECT_NE(msg.find(c.expected), std::string::npos) << msg;
  }
  write(dir / "unit_0.json", R"({"run":"r-1","unit":0,"files":{"a":"b"}})");
  const auto e = server::read_spool_entry(dir / "unit_0.json");
  EXPECT_EQ(e.run, "r-1");
  EXPECT_EQ(e.files.at("a"), "b");
  fs::remove_all(dir);
}

TEST(UnitSpoolEntryCatalogue, ABadEntryIsSetAsideAndNeverSent) {
  const auto run = test::fresh_temp_dir("spool-run");
  fs::create_directories(run / "spool");
  write(run / "spool" / "unit_0.json", "{}");
  // Port 1: nothing listens; a bad entry must not even be tried.
  const server::PostClient client("http://127.0.0.1:1", std::nullopt, {1, std::chrono::milliseconds(1), 1.0,
                                                                         std::chrono::milliseconds(1)});
  std::ostringstream log;
  const auto rep = server::flush_spool(run, client, log);
  EXPECT_EQ(rep.rejected, 1);
  EXPECT_EQ(rep.kept, 0);
  EXPECT_TRUE(fs::exists(run / "spool" / "rejected" / "unit_0.json"));
  EXPECT_TRUE(server::Spool(run).pending().empty());
  EXPECT_NE(log.str().find("warning: " + (run / "spool" / "unit_0.json").string()), std::string::npos) << log.str();
  fs::remove_all(run);
}

// ---- post URLs -------------------------------------------------------------

TEST(UnitPostUrlCatalogue, UrlsThatCannotWorkAreRefused) {
  for (const char* bad : {"http://127.0.0.1:99999", "http://127.0.0.1:0", "http://127.0.0.1:", "http://127.0.0.1:8x",
                          "http://a b:8470", "http://:8470", "http://", "http://user@host:1", "http://[::1:8470",
                          "http://::1:8470", "ftp://host:1", "http://host:1/path"})
    EXPECT_THROW(server::PostClient(bad, std::nullopt), InputError) << bad;
  for (const char* good : {"http://127.0.0.1:8470", "http://[::1]:8470", "http://localhost", "https://example.org:443"})
    EXPECT_NO_THROW(server::PostClient(good, std::nullopt)) << good;
}

}  // namespace
