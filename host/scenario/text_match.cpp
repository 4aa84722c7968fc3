#include "scenario/text_match.hpp"

#include <algorithm>
#include <cctype>
#include <limits>
#include <string_view>

namespace semta::scenario {

namespace {
// Optimal-string-alignment distance (Levenshtein plus adjacent transposition,
// so "pfr" is one edit from "prf"), or any value above `bound` once it must
// exceed it. Three rolling rows of the dynamic programme (row i needs rows
// i-1 and i-2 only), no per-call matrix of vectors. The cut-off: every cell
// of row i comes from row i-1 (+0 or +1), from row i-2 (+1) or from its left
// neighbour (+1, down to d[i][0] = i), so min(row i) >= min(min(row i-1),
// min(row i-2) + 1); once min(row i) > bound and min(row i-1) >= bound, every
// later row, and so the distance, exceeds the bound.
std::size_t osa_distance(std::string_view a, std::string_view b,
                         std::size_t bound = std::numeric_limits<std::size_t>::max() - 1) {
  const std::size_t n = a.size(), m = b.size();
  std::vector<std::size_t> rows(3 * (m + 1));
  std::size_t* before = rows.data();        // row i-2
  std::size_t* previous = before + m + 1;   // row i-1
  std::size_t* current = previous + m + 1;  // row i
  for (std::size_t j = 0; j <= m; ++j) previous[j] = j;
  std::size_t previous_min = 0;
  for (std::size_t i = 1; i <= n; ++i) {
    current[0] = i;
    std::size_t row_min = i;
    for (std::size_t j = 1; j <= m; ++j) {
      std::size_t d = std::min({previous[j] + 1, current[j - 1] + 1, previous[j - 1] + (a[i - 1] == b[j - 1] ? 0 : 1)});
      if (i > 1 && j > 1 && a[i - 1] == b[j - 2] && a[i - 2] == b[j - 1]) d = std::min(d, before[j - 2] + 1);
      current[j] = d;
      row_min = std::min(row_min, d);
    }
    if (row_min > bound && previous_min >= bound) return bound + 1;
    previous_min = row_min;
    std::swap(before, previous);  // rotate: i-1 becomes i-2, i becomes i-1
    std::swap(previous, current);
  }
  return previous[m];
}

std::string lower(const std::string& s) {
  std::string out = s;
  for (auto& ch : out) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
  return out;
}

// The case-insensitive part of edit_distance, 64 per edit: never more than
// edit_distance and at least 64 |len(a) - len(b)| (each missing character is an edit).
std::size_t distance_floor(std::size_t a_length, std::size_t b_length) {
  return 64 * (a_length > b_length ? a_length - b_length : b_length - a_length);
}
}  // namespace

// Case-insensitive distance, ties broken by the case-sensitive one.
std::size_t edit_distance(const std::string& a, const std::string& b) {
  return 64 * osa_distance(lower(a), lower(b)) + std::min<std::size_t>(63, osa_distance(a, b));
}

std::string unknown_key_message(const std::string& section, const std::string& key, const std::vector<KeySpec>& schema) {
  const KeySpec* best = nullptr;
  std::size_t best_d = 0;
  const std::size_t limit = 64 * std::max<std::size_t>(2, key.size() / 3) + 63;
  const std::string key_lower = lower(key);
  // A candidate whose distance cannot be below the best so far, or within
  // the limit, cannot be the suggestion: skipped before its (n x m)
  // alignment. The suggestion is the one the full search finds (the first
  // of the least distance, if within the limit), at a fraction of the cost.
  for (const auto& s : schema) {
    if (best && best_d == 0) break;  // an exact name (in another section): nothing comes closer
    const std::size_t penalty = s.section == section ? 0 : 32;
    std::size_t d = 0;  // right key, wrong section
    if (s.name != key) {
      // The case-insensitive edits that could still win: 64 e + penalty <= limit and < best_d.
      const std::size_t cap = std::min(limit, best ? best_d - 1 : limit);
      if (distance_floor(key.size(), s.name.size()) + penalty > cap) continue;
      const std::size_t edits = osa_distance(key_lower, lower(s.name), (cap - penalty) / 64);
      const std::size_t insensitive = 64 * edits + penalty;
      if (insensitive > cap) continue;
      d = insensitive + std::min<std::size_t>(63, osa_distance(key, s.name));
    }
    if (!best || d < best_d) {
      best = &s;
      best_d = d;
    }
  }
  std::string msg = "unknown key [" + section + "] " + key;
  if (best && best_d <= limit) {
    if (best->section == section) msg += " (did you mean " + best->name + "?)";
    else msg += " (did you mean [" + best->section + "] " + best->name + "?)";
  }
  return msg;
}

std::string unknown_section_message(const std::string& section) {
  const auto& names = section_names();
  const std::string* best = nullptr;
  std::size_t best_d = 0;
  for (const auto& n : names) {
    std::size_t d = edit_distance(section, n);
    if (!best || d < best_d) {
      best = &n;
      best_d = d;
    }
  }
  std::string msg = "unknown section [" + section + "]";
  if (best && best_d <= 64 * std::max<std::size_t>(2, section.size() / 3) + 63) msg += " (did you mean [" + *best + "]?)";
  else {
    msg += "; sections are";
    for (const auto& n : names) msg += " [" + n + "]";
  }
  return msg;
}

}  // namespace semta::scenario
