#pragma once
// One row of trials.csv: the fields of a finished trial, by column name.
//
// Column families (the names are the contract; scripts and figures read them):
//   point, fidelity, <sweep key>..., trial, seed     which trial
//   wall_s, time_setup_s, time_<stage>_s              measured times: only these names start with
//                                                     wall_ or time_, and only these differ between
//                                                     two runs of the same campaign
//   track_*, meas_*, continuity, ...                  pooled over the units
//   u<N>_track_*, u<N>_meas_*, u<N>_continuity, ...   per unit N
//   multi_*                                           the multistatic result, when RunReport carries it
//   gospa_*, ospa_m, siap_* (and u<N>_, multi_ ones)  tracking metrics (metrics/tracking_metrics.hpp):
//                                                     run means; unprefixed, the mean over the units
// An empty field is a quantity that does not exist for the trial (an RMSE
// with no samples, no first track). New quantities are new names: the
// runner and the merge take the union of the names they find, so adding a
// family here changes nothing else.
#include <string>
#include <utility>
#include <vector>

#include "campaign/campaign_file.hpp"
#include "engine/run.hpp"

namespace semta::campaign {

struct Field {
  std::string name;
  std::string value;  // CSV text; empty: not defined for this trial
};
using Fields = std::vector<Field>;

Fields trial_fields(const Campaign& c, const Point& p, int trial, const engine::RunReport& report);

// The identifying columns, in order (point, fidelity, sweep keys, trial, seed).
std::vector<std::string> id_columns(const Campaign& c);
// Their values for one trial: the first fields of its row.
Fields id_fields(const Campaign& c, const Point& p, int trial);
// Whether trial_fields writes a column of this name (the families above).
bool is_trial_column(const std::string& name);

// Measured-time columns (wall_*, time_*): the only ones that vary between runs.
inline bool is_measured_time(const std::string& column) {
  return column.rfind("wall_", 0) == 0 || column.rfind("time_", 0) == 0;
}

std::string format_number(double v);

// The predictions next to the measured detection rate and range error of an SNR sweep.
double albersheim_pd(double snr_db, double pfa);
double crb_range_std_m(double snr_db, const sim::RadarParameters& radar);

}  // namespace semta::campaign
