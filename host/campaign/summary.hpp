#pragma once
// trials.csv, summary.csv and summary.json of a campaign directory, made from
// its trial records alone, so that a run, a resumed run and a merge of shards
// with the same records write the same files (but for the measured times).
//
// summary (per point): trials; for every quantity its number of defined
// values n, mean, and the half-width of the 95% confidence interval of the
// mean, t_{0.975, n-1} s / sqrt(n) (Student t, s the sample standard
// deviation); for wall_s and time_setup_s the median and the quartiles
// (q25, q75) of the trials; for the other time_* columns the mean.
// Memory: the records are read twice (columns, then rows) and only the
// per-point accumulators and the run times of each point are held.
#include <filesystem>
#include <vector>

#include "campaign/campaign_file.hpp"
#include "campaign/trial_store.hpp"

namespace semta::campaign {

// t_{0.975, df}: the two-sided 95% quantile of Student's t.
double student_t_975(int df);

// Writes trials.csv, summary.csv and summary.json into `dir` (atomically)
// from the records of `tasks` (ascending).
void write_tables(const std::filesystem::path& dir, const Campaign& c, const std::vector<Point>& points,
                  const TrialStore& store, const std::vector<long long>& tasks);

}  // namespace semta::campaign
