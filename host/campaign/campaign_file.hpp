#pragma once
// A Monte Carlo campaign (docs: scenarios/campaigns/README.md): a base scene,
// overrides for every point, sweep axes whose product is run, named fidelity
// points (override sets), trials per point and a seed.
//
// Points are numbered sweep-major: the first axis varies slowest and the
// fidelity fastest, so point p = ((i_1 * n_2 + i_2) ... ) * n_fid + f. Tasks
// (point, trial) are numbered point-major: task = point * trials + trial.
// Trial t of every point runs with [simulation] seed = campaign seed and
// trial = t, so the Philox key (seed, t) gives every point the same target and
// noise draws (common random numbers) and one trial replays alone.
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "scenario/scene.hpp"

namespace semta::campaign {

struct SweepAxis {
  std::string key;                  // section.key, as --set takes it
  std::vector<std::string> values;  // TOML value text, e.g. "5.0" or "\"double\""
};

struct Fidelity {
  std::string name;
  std::vector<std::string> overrides;
};

struct Campaign {
  std::string name;
  std::string scene = "default";  // "default" (built-in) or an absolute path
  std::vector<std::string> overrides;
  std::vector<SweepAxis> sweep;
  std::vector<Fidelity> fidelity;  // at least one ("base" when the file names none)
  int trials = 1;
  std::uint32_t seed = 1;
  std::string fft = "auto";  // vkfft, clfft, fftw, or auto: a plain run's choice, resolved once before the first trial
  std::string device;        // --device of every trial (empty: the default device)
  // Trials of a point advanced together on one device batch (--batch): how
  // the campaign runs, not what it computes (every trial's numbers are the
  // same whatever the batch), so write_campaign_toml leaves it out and a
  // campaign may resume with another batch.
  int batch = 1;
};
inline constexpr int kMaxCampaignBatch = 256;
// Bounds a campaign must fit, checked when the file is parsed (before any
// folder or file is written): points = product of the sweep axes' lengths
// times the fidelity points; tasks = points x trials. The task bound keeps
// every record name nine digits (records/000000000.csv) and the per-task
// bookkeeping of a run or merge within a few hundred MB; at the fastest
// trial seen (~1 ms) it is already hours of device time.
inline constexpr long long kMaxCampaignPoints = 100'000;
inline constexpr long long kMaxCampaignTasks = 10'000'000;
// Every point holds its own list of --set overrides (campaign_points), so
// points x overrides per point is bounded as well.
inline constexpr long long kMaxCampaignOverrides = 2'000'000;
inline constexpr std::size_t kMaxCampaignFileBytes = 1 << 20;
inline constexpr std::size_t kMaxCampaignNameBytes = 128;

struct Point {
  int index = 0;
  std::string fidelity;
  std::vector<std::string> sweep_values;  // one per axis, TOML text
  std::vector<std::string> overrides;     // base, sweep, fidelity, campaign-owned keys (no seed/trial)
};

// Throws ConfigError naming the file, key and expectation.
Campaign load_campaign_file(const std::filesystem::path& file);
Campaign parse_campaign(const std::string& toml_text, const std::string& source_name,
                        const std::filesystem::path& base_dir);

// The resolved campaign.toml of a campaign directory (parses back to `c`).
std::string write_campaign_toml(const Campaign& c);

std::vector<Point> campaign_points(const Campaign& c);
inline long long task_count(const Campaign& c, std::size_t points) {
  return static_cast<long long>(points) * c.trials;
}

// The --set overrides of one trial: the point's and simulation.seed / .trial.
std::vector<std::string> trial_overrides(const Campaign& c, const Point& p, int trial);

// Loads the scene of one trial (ConfigError naming the point on a bad key).
scenario::Scene trial_scene(const Campaign& c, const Point& p, int trial);

// Loads every point's scene (trial 0); the first bad one throws ConfigError
// naming the point. Returns the scenes.
std::vector<scenario::Scene> validate_points(const Campaign& c, const std::vector<Point>& points);

// `semta run ...` that replays one trial alone.
std::string replay_command(const Campaign& c, const Point& p, int trial);

}  // namespace semta::campaign
