#include "measure/peak_split.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

#include "core/errors.hpp"

namespace semta::measure {
namespace {

double usable_power(double power) { return std::isfinite(power) && power > 0 ? power : 0.0; }

// List entry of cell c, or n when it is not detected.
std::size_t detected_entry_of(std::span<const dsp::DetectedCell> cells, std::uint64_t c) {
  const auto it = std::lower_bound(cells.begin(), cells.end(), c,
                                   [](const dsp::DetectedCell& d, std::uint64_t v) { return d.cell < v; });
  return it != cells.end() && it->cell == c ? static_cast<std::size_t>(it - cells.begin()) : cells.size();
}

}  // namespace

PeakSplitter::PeakSplitter(double saddle_db) {
  if (!std::isfinite(saddle_db) || saddle_db < 0)
    throw Error("PeakSplitter: saddle depth " + std::to_string(saddle_db) + " dB is not finite and >= 0");
  ratio_ = std::pow(10.0, saddle_db / 10.0);
}

bool PeakSplitter::above(std::size_t i, std::size_t j) const {
  return power_[i] > power_[j] || (power_[i] == power_[j] && i < j);
}

template <class Visit>
void PeakSplitter::for_each_neighbour(std::span<const dsp::DetectedCell> cells, std::size_t i, std::size_t n_doppler,
                                      std::size_t n_range, Visit visit) const {
  const std::uint64_t c = cells[i].cell;
  const std::uint64_t d = c / n_range;
  const std::uint64_t r = c - d * n_range;
  // Neighbouring rows on the circular Doppler axis, each once and never the
  // cell's own (with 1 or 2 rows they coincide).
  std::uint64_t rows[3] = {d, 0, 0};
  std::size_t n_rows = 1;
  if (n_doppler >= 2) rows[n_rows++] = (d + 1) % n_doppler;
  if (n_doppler >= 3) rows[n_rows++] = (d + n_doppler - 1) % n_doppler;
  for (std::size_t k = 0; k < n_rows; ++k)
    for (int dr = -1; dr <= 1; ++dr) {
      if (k == 0 && dr == 0) continue;
      if ((dr < 0 && r == 0) || (dr > 0 && r + 1 == n_range)) continue;  // range does not wrap
      const std::size_t j = detected_entry_of(cells, rows[k] * n_range + r + dr);
      if (j < cells.size()) visit(j);
    }
}

std::uint32_t PeakSplitter::find(std::uint32_t b) {
  while (parent_[b] != b) {
    parent_[b] = parent_[parent_[b]];
    b = parent_[b];
  }
  return b;
}

ClusterLabels PeakSplitter::split(std::span<const dsp::DetectedCell> cells, std::size_t n_doppler,
                                  std::size_t n_range) {
  const std::size_t n = cells.size();
  if (n_doppler == 0 || n_range == 0) throw Error("PeakSplitter: empty map");
  for (std::size_t i = 0; i < n; ++i) {
    if (i > 0 && cells[i].cell <= cells[i - 1].cell)
      throw Error("PeakSplitter: detection list not sorted strictly ascending at entry " + std::to_string(i));
    if (cells[i].cell >= std::uint64_t{n_doppler} * n_range)
      throw Error("PeakSplitter: entry " + std::to_string(i) + " lies outside the map");
  }
  power_.resize(n);
  up_.resize(n);
  basin_.resize(n);
  label_.resize(n);
  for (std::size_t i = 0; i < n; ++i) power_[i] = usable_power(cells[i].power);

  // 1-2. Steepest ascent, then basins from the largest cell down: a cell's
  // uphill neighbour is larger, so its basin is known when the cell is met.
  for (std::size_t i = 0; i < n; ++i) {
    std::size_t best = i;
    for_each_neighbour(cells, i, n_doppler, n_range, [&](std::size_t j) {
      if (above(j, best)) best = j;
    });
    up_[i] = static_cast<std::uint32_t>(best);
  }
  order_.resize(n);
  std::iota(order_.begin(), order_.end(), 0u);
  std::sort(order_.begin(), order_.end(), [this](std::uint32_t a, std::uint32_t b) { return above(a, b); });
  peak_.clear();
  for (const std::uint32_t i : order_) {
    if (up_[i] == i) {
      basin_[i] = static_cast<std::uint32_t>(peak_.size());
      peak_.push_back(power_[i]);
    } else {
      basin_[i] = basin_[up_[i]];
    }
  }

  // 3. The passes between touching basins, highest first; each pair of cells
  // once (j > i).
  passes_.clear();
  for (std::size_t i = 0; i < n; ++i)
    for_each_neighbour(cells, i, n_doppler, n_range, [&](std::size_t j) {
      if (j <= i || basin_[i] == basin_[j]) return;
      const std::size_t low = above(i, j) ? j : i;
      passes_.push_back({power_[low], static_cast<std::uint32_t>(low), basin_[i], basin_[j]});
    });
  std::sort(passes_.begin(), passes_.end(), [this](const Pass& x, const Pass& y) {
    if (x.lower != y.lower) return above(x.lower, y.lower);
    return x.a != y.a ? x.a < y.a : x.b < y.b;
  });
  parent_.resize(peak_.size());
  std::iota(parent_.begin(), parent_.end(), 0u);
  for (const Pass& p : passes_) {
    const std::uint32_t a = find(p.a);
    const std::uint32_t b = find(p.b);
    if (a == b) continue;
    // Kept apart when saddle * ratio <= lower peak: the saddle lies at least
    // saddle_db below it.
    if (p.saddle * ratio_ <= std::min(peak_[a], peak_[b])) continue;
    const std::uint32_t lo = std::min(a, b), hi = std::max(a, b);
    parent_[hi] = lo;
    peak_[lo] = std::max(peak_[a], peak_[b]);
  }

  // Compact labels in order of each part's first cell in the list.
  part_of_root_.assign(peak_.size(), UINT32_MAX);
  std::uint32_t parts = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::uint32_t& part = part_of_root_[find(basin_[i])];
    if (part == UINT32_MAX) part = parts++;
    label_[i] = part;
  }
  return ClusterLabels{std::span<const std::uint32_t>(label_.data(), n), parts};
}

}  // namespace semta::measure
