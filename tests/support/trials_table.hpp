#pragma once
// A campaign's trials.csv as a table of cells, and the same table without
// its measured-time columns (they differ between runs that must otherwise
// agree: jobs, shards, batches, resumes).
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "campaign/trial_fields.hpp"
#include "campaign/trial_store.hpp"

namespace semta::test {

using Table = std::vector<std::vector<std::string>>;

inline Table read_csv(const std::filesystem::path& p) {
  Table t;
  std::ifstream in(p);
  std::string line;
  while (std::getline(in, line)) t.push_back(campaign::parse_csv_line(line));
  return t;
}

// The table without its measured-time columns (wall_*, time_*); a row
// shorter than the header shows "<missing>" in the cells it lacks.
inline Table without_times(const Table& t) {
  if (t.empty()) return t;
  std::vector<std::size_t> keep;
  for (std::size_t i = 0; i < t[0].size(); ++i) {
    const auto& c = t[0][i];
    const bool timed = campaign::is_measured_time(c) || c.rfind("wall_s_", 0) == 0 || c.rfind("time_", 0) == 0;
    if (!timed) keep.push_back(i);
  }
  Table out;
  for (const auto& row : t) {
    std::vector<std::string> r;
    for (auto i : keep) r.push_back(i < row.size() ? row[i] : "<missing>");
    out.push_back(r);
  }
  return out;
}

}  // namespace semta::test
