// semta campaign CAMPAIGN.toml: Monte Carlo trials over sweep x fidelity
// points into a campaign directory (scenarios/campaigns/README.md),
// resumable, sliced by --shard or MPI ranks; semta campaign merge OUT
// DIR...: shard outputs -> one campaign.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "campaign/campaign_file.hpp"
#include "campaign/mpi_ranks.hpp"
#include "campaign/runner.hpp"
#include "campaign/summary.hpp"
#include "campaign/trial_store.hpp"
#include "cli/text_format.hpp"
#include "cli/alert.hpp"
#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "core/small_file.hpp"
#include "io/run_directory.hpp"
#include "scenario/loader.hpp"

namespace semta::cli {
namespace {

namespace fs = std::filesystem;
using namespace semta::campaign;

// Set by SIGINT/SIGTERM (a handler can only reach a global); the trial loop polls it.
std::atomic<bool> g_campaign_interrupted{false};
extern "C" void on_campaign_signal(int) { g_campaign_interrupted.store(true); }

class CampaignSignals {
 public:
  CampaignSignals() {
    struct sigaction sa {};
    sa.sa_handler = on_campaign_signal;
    sigemptyset(&sa.sa_mask);
    sigaction(SIGINT, &sa, &old_int_);
    sigaction(SIGTERM, &sa, &old_term_);
  }
  ~CampaignSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// campaign.toml, summary.json and records: files of a campaign directory, each small.
std::string read_text(const fs::path& p) { return read_small_file(p, {"campaign directory's file", 64u << 20}); }

// Points and trials done, trials per second and ETA, redrawn in place on a terminal.
class CampaignProgress {
 public:
  CampaignProgress(const Campaign& c, std::size_t points, const TrialStore& store, bool terminal)
      : trials_(c.trials), remaining_(points, c.trials), terminal_(terminal) {
    for (const long long t : store.done())
      if (static_cast<std::size_t>(t / c.trials) < points) --remaining_[static_cast<std::size_t>(t / c.trials)];
  }
  void update(const RunProgress& p) {
    if (p.task >= 0) --remaining_[static_cast<std::size_t>(p.task / trials_)];
    if (!terminal_) return;
    std::size_t points_done = 0;
    for (const int r : remaining_) points_done += r <= 0;
    const double rate = p.elapsed_s > 0 ? p.ran / p.elapsed_s : 0;
    const double eta = rate > 0 ? (p.total - p.done) / rate : 0;
    std::fprintf(stderr, "\rcampaign: points %zu/%zu  trials %lld/%lld  %.2f trials/s  ETA %.0f s   ", points_done,
                 remaining_.size(), p.done, p.total, rate, eta);
    std::fflush(stderr);
    drawn_ = true;
  }
  void finish() {
    if (drawn_) std::fprintf(stderr, "\n");
    drawn_ = false;
  }

 private:
  int trials_;
  std::vector<int> remaining_;
  bool terminal_, drawn_ = false;
};

// "-" where a figure has no samples (an RMSE of no trial).
std::string fixed_or_dash(double v, int digits) { return std::isfinite(v) ? fixed_decimals(v, digits) : "-"; }

// Per point: run time per trial and the pooled track RMSE with its CI, from summary.json.
std::string summary_text(const fs::path& dir) {
  const auto j = nlohmann::json::parse(read_text(dir / "summary.json"));
  std::ostringstream os;
  os << "point  fidelity          sweep                      trials  wall/trial (median)  setup/trial  "
        "track RMSE position (95% CI)\n";
  for (const auto& p : j["points"]) {
    std::string sweep;
    for (const auto& [k, v] : p["sweep"].items()) sweep += (sweep.empty() ? "" : " ") + k + "=" + v.dump();
    const auto& m = p["metrics"];
    const auto rmse_text = [&m](const char* column) -> std::string {
      if (!m.contains(column)) return "-";
      const auto& r = m[column];
      return fixed_or_dash(r["mean"].get<double>(), 2) + " +- " +
             (r["ci95"].is_null() ? std::string("-") : fixed_or_dash(r["ci95"].get<double>(), 2)) + " m";
    };
    const std::string rmse = rmse_text("track_rmse_position_m");
    // The multistatic track, where the point has more than one unit.
    const std::string multi =
        m.contains("multi_track_rmse_position_m") ? "   multistatic " + rmse_text("multi_track_rmse_position_m") : "";
    const auto& w = p["run_time"]["wall_s"]["median"];
    // The session's per-trial overhead: 0 but for the first trial of each shape in each worker.
    const auto& setup = p["run_time"]["time_setup_s"]["median"];
    os << std::setw(5) << p["point"].get<int>() << "  " << std::left << std::setw(16)
       << p["fidelity"].get<std::string>() << "  " << std::setw(25) << (sweep.empty() ? "-" : sweep) << std::right
       << std::setw(8) << p["trials"].get<long long>() << std::setw(19)
       << (w.is_null() ? std::string("-") : fixed_or_dash(w.get<double>(), 3) + " s") << std::setw(13)
       << (setup.is_null() ? std::string("-") : fixed_or_dash(setup.get<double>(), 4) + " s") << "  " << rmse << multi << "\n";
  }
  return os.str();
}

void alert_once(const Campaign& c, const fs::path& dir, const std::string& summary) {
  const auto base = c.scene == "default" ? scenario::load_default_scene(c.overrides)
                                         : scenario::load_scene_file(c.scene, c.overrides);
  if (!base.simulation.send_alert) return;
  send_alert({base.simulation.alert_address, "semta campaign finished: " + c.name + " -> " + dir.string(), summary,
              base.simulation.attach_zip ? dir : fs::path()},
             std::cerr);
}

}  // namespace

int run_campaign(const CampaignCliOptions& o) {
  const MpiRanks& mpi = MpiRanks::instance();
  fs::path file = o.campaign_file;
  if (file.empty() && o.resume.empty()) throw InputError("semta campaign: expected CAMPAIGN.toml (or --resume DIR)");
  if (file.empty()) file = fs::path(o.resume) / "campaign.toml";
  if (!o.resume.empty() && !o.out.empty() && fs::path(o.out) != fs::path(o.resume))
    throw InputError("--out and --resume name different folders (--resume DIR continues DIR)");
  if (o.jobs < 1) throw InputError("--jobs " + std::to_string(o.jobs) + ": expected 1 or more");
  if (o.batch < 0 || o.batch > kMaxCampaignBatch)
    throw InputError("--batch " + std::to_string(o.batch) + ": expected 1 to " + std::to_string(kMaxCampaignBatch));
  Shard shard = o.shard.empty() ? Shard{} : parse_shard(o.shard);
  int jobs = o.jobs;
  if (mpi.size() > 1) {
    if (!o.shard.empty()) throw InputError("--shard and mpirun both slice the campaign: use one of them");
    shard = Shard{mpi.rank() + 1, mpi.size()};
    jobs = 1;  // ranks are the parallelism; OpenMPI does not survive fork
  }

  Campaign c = load_campaign_file(file);
  const auto points = campaign_points(c);
  const auto scenes = validate_points(c, points);  // a bad point fails here, before any trial
  const fs::path dir = !o.resume.empty() ? fs::path(o.resume) : !o.out.empty() ? fs::path(o.out) : fs::path("results") / c.name;
  io::check_output_folder(dir, !o.out.empty() ? "--out" : !o.resume.empty() ? "--resume" : "campaign.name");
  const TrialStore folder(dir);

  // A campaign killed before it wrote campaign.toml has nothing to resume: with the file given, it starts anew.
  const bool resuming = !o.resume.empty() && (fs::exists(dir / "campaign.toml") || o.campaign_file.empty());
  if (resuming) {
    if (!fs::exists(dir / "campaign.toml"))
      throw InputError(dir.string() + ": no campaign.toml (expected a campaign directory to resume)");
    const auto stored_text = read_text(dir / "campaign.toml");
    const auto stored = parse_campaign(stored_text, (dir / "campaign.toml").string(), dir);
    if (c.fft == "auto") c.fft = stored.fft;  // the backend chosen when the campaign started
    if (write_campaign_toml(c) != stored_text)
      throw InputError(file.string() + ": not the campaign in " + (dir / "campaign.toml").string() +
                       " (resume with the same campaign file, or without one)");
    if (mpi.rank() == 0) {
      folder.create();
      folder.remove_temporaries();
    }
  } else if (mpi.rank() == 0) {
    if (fs::exists(dir / "campaign.toml"))
      throw InputError(dir.string() + ": already holds a campaign (--resume " + dir.string() +
                       " continues it; or choose another --out)");
    c.fft = resolve_fft(c, scenes.front(), mpi.size() > 1);
    folder.create();
    write_file_durable(dir / "campaign.toml", write_campaign_toml(c));
  }
  c.fft = mpi.broadcast(c.fft);
  const TrialStore store(dir, campaign_identity(c));
  // What is on disk proves itself before it counts as done: a record that is
  // not its task's (copied, foreign, cut short) is set aside and run again.
  if (resuming && mpi.rank() == 0)
    for (const auto& r : store.audit(c, points)) {
      const auto dest = store.set_aside(r.file);
      std::cerr << "semta campaign: warning: " << r.file.string() << ": " << r.reason << "; set aside as "
                << dest.string() << " and run again\n";
    }
  mpi.barrier();

  const bool terminal = ::isatty(STDERR_FILENO) != 0;
  if (mpi.rank() == 0)
    std::cerr << "semta campaign: " << c.name << ": " << points.size() << " point(s) x " << c.trials
              << " trial(s) -> " << dir.string() << "\n  replay one trial: " << replay_command(c, points.front(), 0)
              << "\n";
  CampaignSignals signals;
  g_campaign_interrupted.store(false);
  CampaignProgress progress(c, points.size(), store, terminal && mpi.rank() == 0);
  RunnerOptions ro;
  ro.jobs = jobs;
  ro.pocl_threads = o.pocl_threads;
  ro.batch = o.batch > 0 ? o.batch : c.batch;
  ro.shard = shard;
  ro.interrupted = &g_campaign_interrupted;
  ro.progress = [&](const RunProgress& p) { progress.update(p); };
  const long long missing = run_campaign_tasks(c, points, store, ro);
  progress.finish();
  if (missing > 0 || g_campaign_interrupted.load()) {
    std::cerr << "semta: interrupted; every finished trial is recorded in " << store.dir().string()
              << ". Continue with: semta campaign --resume " << dir.string() << "\n";
    return 130;
  }
  mpi.barrier();
  if (mpi.rank() != 0) return 0;

  // A shard's tables hold its own tasks; an unsharded run (or rank 0 of an MPI run) all of them.
  const auto tasks = shard_tasks(task_count(c, points.size()), mpi.size() > 1 ? Shard{} : shard);
  for (const long long t : tasks)
    if (!fs::exists(store.path(t))) throw IoError(store.path(t).string() + ": missing after the run (rerun with --resume)");
  write_tables(dir, c, points, store, tasks);
  const auto summary = summary_text(dir);
  std::cout << "semta campaign: " << c.name << " -> " << dir.string()
            << (shard.count > 1 && mpi.size() == 1 ? " (shard " + o.shard + "; semta campaign merge joins the shards)" : "")
            << "\n"
            << summary;
  alert_once(c, dir, summary);
  return 0;
}

int run_campaign_merge(const std::string& out, const std::vector<std::string>& dirs) {
  if (dirs.empty()) throw InputError("semta campaign merge: expected OUT and at least one shard directory");
  const fs::path out_dir(out);
  std::error_code ec;
  if (fs::exists(out_dir) && !(fs::is_directory(out_dir) && fs::is_empty(out_dir, ec)))
    throw InputError(out + ": already exists (choose a new OUT; merge writes a campaign directory of its own)");
  // Everything is checked before anything is written: the folders, their
  // campaign.toml, every record and the cover of the tasks.
  std::vector<fs::path> seen;
  const auto out_canonical = fs::weakly_canonical(out_dir);
  for (const auto& d : dirs) {
    const auto canonical = fs::weakly_canonical(d);
    if (canonical == out_canonical) throw InputError(d + ": is OUT as well (merge into a new directory)");
    if (std::find(seen.begin(), seen.end(), canonical) != seen.end())
      throw InputError(d + ": given twice (each shard directory once)");
    seen.push_back(canonical);
  }
  std::string text;
  for (const auto& d : dirs) {
    const fs::path p = fs::path(d) / "campaign.toml";
    if (!fs::exists(p)) throw InputError(d + ": no campaign.toml (expected a campaign or shard directory)");
    const auto t = read_text(p);
    if (text.empty()) text = t;
    else if (t != text) throw InputError(d + ": a different campaign from " + dirs.front() + " (campaign.toml differs)");
  }
  const Campaign c = parse_campaign(text, (fs::path(dirs.front()) / "campaign.toml").string(), dirs.front());
  const auto points = campaign_points(c);
  const long long total = task_count(c, points.size());
  const auto id = campaign_identity(c);
  std::vector<int> owner(static_cast<std::size_t>(total), -1);  // index into dirs
  for (std::size_t i = 0; i < dirs.size(); ++i) {
    const TrialStore shard(dirs[i], id);
    for (const auto& f : shard.record_files()) {
      const long long t = record_task(f.filename().string());
      if (t < 0 || t >= total)
        throw InputError(f.string() + ": not a record of this campaign (expected records/000000000.csv to " +
                         shard.path(total - 1).filename().string() + ")");
      if (const auto why = shard.check(t, c, points); !why.empty()) throw InputError(f.string() + ": " + why);
      auto& o = owner[static_cast<std::size_t>(t)];
      if (o >= 0)
        throw InputError("task " + std::to_string(t) + " is in both " + dirs[static_cast<std::size_t>(o)] + " and " +
                         dirs[i] + " (overlapping shards)");
      o = static_cast<int>(i);
    }
  }
  long long missing = 0, first_missing = -1;
  for (long long t = 0; t < total; ++t)
    if (owner[static_cast<std::size_t>(t)] < 0) {
      if (first_missing < 0) first_missing = t;
      ++missing;
    }
  if (missing > 0)
    throw InputError("semta campaign merge: " + std::to_string(missing) + " of " + std::to_string(total) +
                     " trials are in none of the directories (the first: task " + std::to_string(first_missing) +
                     "; a shard is missing or unfinished: --resume it)");

  // Written beside OUT under a temporary name and renamed into place, so an
  // OUT that exists is a whole merge.
  const auto parent = out_dir.has_parent_path() ? out_dir.parent_path() : fs::path(".");
  const auto staging = parent / ("." + out_dir.filename().string() + ".merge-tmp-" + std::to_string(::getpid()));
  try {
    fs::remove_all(staging);
    const TrialStore merged(staging, id);
    merged.create();
    for (long long t = 0; t < total; ++t) {
      const TrialStore shard(dirs[static_cast<std::size_t>(owner[static_cast<std::size_t>(t)])], id);
      write_file_durable(merged.path(t), read_text(shard.path(t)));
    }
    write_file_durable(staging / "campaign.toml", text);
    write_tables(staging, c, points, merged, shard_tasks(total, Shard{}));
    if (fs::exists(out_dir)) fs::remove(out_dir);  // the empty folder checked above
    fs::rename(staging, out_dir);
  } catch (const fs::filesystem_error& e) {
    fs::remove_all(staging, ec);
    throw IoError(out + ": cannot write the merged campaign: " + e.code().message());
  } catch (...) {
    fs::remove_all(staging, ec);
    throw;
  }
  std::cout << "semta campaign merge: " << dirs.size() << " directories -> " << out << "\n" << summary_text(out_dir);
  return 0;
}

}  // namespace semta::cli
