#pragma once
// Runs the tasks of a campaign (or of one shard of it) into a campaign
// directory: campaign.toml, records/, then trials.csv and the summaries.
//
// Slices: shard K of N (1-based) owns the tasks with task % N == K - 1; an MPI
// rank r of P is shard r + 1 of P. With jobs = J the owned tasks not yet
// recorded are dealt to J worker processes round-robin; each worker has its
// own device session (context, programs, FFT plans and buffers built once
// per scene shape) and records each trial before starting the next. Every
// trial depends only on (scene, seed, trial) and the FFT backend, which is
// fixed for the whole campaign before the first trial, so the records are the
// same whatever J, N or P.
#include <atomic>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "campaign/campaign_file.hpp"
#include "campaign/trial_store.hpp"
#include "engine/run.hpp"

namespace semta::campaign {

struct Shard {
  int index = 1, count = 1;  // K/N, 1 <= K <= N
};
Shard parse_shard(const std::string& text);  // "K/N"; InputError otherwise
std::vector<long long> shard_tasks(long long tasks, const Shard& shard);

struct RunProgress {
  long long done = 0, total = 0;  // tasks of this slice: recorded so far / all
  long long ran = 0;              // recorded by this invocation
  long long task = -1;            // the task just recorded
  double elapsed_s = 0;
};

struct RunnerOptions {
  int jobs = 1;
  int pocl_threads = 0;  // POCL_MAX_PTHREAD_COUNT per worker; 0 leaves the environment alone
  // Trials of one point advanced together, their CPIs one device batch
  // (engine::Session::run_batch); a worker with batch > 1 runs its tasks
  // point by point. The records are the same whatever the batch.
  int batch = 1;
  Shard shard;
  const std::atomic<bool>* interrupted = nullptr;
  std::function<void(const RunProgress&)> progress;  // after every recorded trial (from this process)
};

// Resolves campaign.fft = "auto" to the backend a plain run of point 0 uses on the
// campaign's device, measured in a child process (so that the parent never
// holds OpenCL state across fork) or in this process when `in_process`.
std::string resolve_fft(const Campaign& c, const scenario::Scene& point0, bool in_process);

// Runs the owned tasks without a record. Returns the number of tasks still
// missing (0 unless interrupted). Throws what a trial throws.
long long run_campaign_tasks(const Campaign& c, const std::vector<Point>& points, const TrialStore& store,
                             const RunnerOptions& options);

// Runs every task of the campaign in this process on one device session,
// in task order, handing each trial's report to `visit` instead of a trial
// store (semta calibrate reads the per-frame data). Throws what a trial throws.
using TrialVisitor = std::function<void(const Point& point, int trial, const engine::RunReport& report)>;
void visit_campaign_trials(const Campaign& c, const std::vector<Point>& points, const TrialVisitor& visit,
                           const std::atomic<bool>* interrupted = nullptr,
                           const std::function<void(const RunProgress&)>& progress = {});

}  // namespace semta::campaign
