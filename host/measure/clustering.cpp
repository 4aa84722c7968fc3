#include "measure/clustering.hpp"

#include <algorithm>
#include <cstdint>
#include <string>

#include "core/errors.hpp"
#include "measure/run_sweep.hpp"
#include "measure/union_find.hpp"

namespace semta::measure {
namespace {

using run_sweep::RunEdge;

// Maps hold at most 2^32 cells: every cell index then fits DetectedCell::cell.
constexpr std::uint64_t kMaxMapCells = std::uint64_t{1} << 32;

[[noreturn]] void throw_unsorted(std::size_t entry, std::uint64_t cell, std::uint64_t previous) {
  throw Error("Clusterer: detection list not sorted strictly ascending: entry " + std::to_string(entry) +
              " has cell " + std::to_string(cell) + " after cell " + std::to_string(previous));
}

[[noreturn]] void throw_outside(std::size_t entry, std::uint64_t cell, std::uint64_t map_cells) {
  throw Error("Clusterer: entry " + std::to_string(entry) + " has cell " + std::to_string(cell) +
              " outside the map of " + std::to_string(map_cells) + " cells");
}

// Unites along one row pair's edges in sweep order: the a run (row j) is
// non-decreasing and a new one is still a singleton, because a row's runs
// take part in no union before their own pair. The root of the held a run's
// set lives in a register, so a union is one find (of the b run) and a link
// of the larger root under the smaller; a pair already in one set stores into
// the spare slot instead of branching.
void unite_along_edges(const RunEdge* edges, const RunEdge* edges_end, std::uint32_t* parent, std::uint32_t spare) {
  // No run id reaches 2^32 - 1 (a map of at most 2^32 cells has fewer runs),
  // so the first edge always finds a new a run.
  std::uint32_t held = UINT32_MAX;
  std::uint32_t ri = 0;  // root of the held a run's set
  for (const RunEdge* e = edges; e != edges_end; ++e) {
    const std::uint32_t i = run_sweep::edge_a(*e);
    // Masks, not selects: the compiler turns selects on these coin flips into
    // mispredicted branches.
    const std::uint32_t fresh = 0u - static_cast<std::uint32_t>(i != held);
    ri = (i & fresh) | (ri & ~fresh);
    held = i;
    const std::uint32_t rt = union_find::find_shallow(parent, run_sweep::edge_b(*e));
    const std::uint32_t lo = rt < ri ? rt : ri;
    const std::uint32_t hi = rt < ri ? ri : rt;
    const std::uint32_t joined = 0u - static_cast<std::uint32_t>(rt == ri);
    parent[(hi & ~joined) | (spare & joined)] = lo;
    parent[i] = lo;  // path compression for the next row pair, where i is a b run
    ri = lo;
  }
}

}  // namespace

ClusterLabels Clusterer::label(std::span<const dsp::DetectedCell> cells, std::size_t n_doppler,
                               std::size_t n_range) {
  const dsp::DetectedCell* list = cells.data();
  return label_list(cells.size(), [list](std::size_t i) { return list[i].cell; }, n_doppler, n_range);
}

ClusterLabels Clusterer::label(std::span<const std::uint32_t> cells, std::size_t n_doppler, std::size_t n_range) {
  const std::uint32_t* list = cells.data();
  return label_list(cells.size(), [list](std::size_t i) { return list[i]; }, n_doppler, n_range);
}

void Clusterer::grow(std::size_t cells, std::size_t n_doppler) {
  // Only ever grow: shrinking and regrowing would zero-fill memory every frame.
  if (cell_label_.size() < cells) {
    run_first_.resize(cells);
    run_last_.resize(cells);
    parent_.resize(cells + 1);  // + the spare slot of unite_along_edges
    run_label_.resize(cells);
    cell_label_.resize(cells);
  }
  const std::size_t rows = std::min(cells, n_doppler);
  if (row_first_run_.size() < rows + 1) {
    row_doppler_.resize(rows);
    row_first_run_.resize(rows + 1);
    pair_row_.resize(rows);
    pair_edge_first_.resize(rows);
    pair_edges_.resize(rows);
  }
}

template <class CellIndex>
ClusterLabels Clusterer::label_list(std::size_t n, CellIndex cell_index, std::size_t n_doppler,
                                    std::size_t n_range) {
  if (n_doppler == 0 || n_range == 0 || n_doppler > kMaxMapCells / n_range)
    throw Error("Clusterer: map of " + std::to_string(n_doppler) + " x " + std::to_string(n_range) +
                " cells is empty or larger than 2^32 cells");
  const std::uint64_t map_cells = std::uint64_t{n_doppler} * n_range;
  grow(n, n_doppler);
  cut_runs(n, cell_index, map_cells, n_range);
  unite_adjacent_rows();
  unite_doppler_wrap(n_doppler);
  const std::uint32_t clusters = flatten();
  // Each cell takes its run's label.
  std::uint32_t* cell_label = cell_label_.data();
  const std::uint32_t* run_label = run_label_.data();
  for (std::size_t i = 0; i < n; ++i) cell_label[i] = run_label[cell_label[i]];
  return ClusterLabels{std::span<const std::uint32_t>(cell_label, n), clusters};
}

template <class CellIndex>
void Clusterer::cut_runs(std::size_t n, CellIndex cell_index, std::uint64_t map_cells, std::uint64_t row_cells) {
  // Runs never cross a row boundary (range does not wrap). Within a row the
  // loop has no data-dependent branch: a cell continues the run when it
  // follows the previous cell, and the run's span (its first bin is its last
  // minus its length so far) is stored on every cell, the last store winning.
  // Order is checked with a flag; the offending entry is looked for only when
  // it is set. Each cell records its run id, to become its label.
  std::uint32_t* first = run_first_.data();
  std::uint32_t* last = run_last_.data();
  std::uint32_t* cell_run = cell_label_.data();
  std::uint64_t row_base = 0;
  std::uint64_t row_end = 0;  // first cell past the current row: the first cell opens a row
  std::uint64_t previous = 0;
  std::uint32_t runs = 0;
  std::uint32_t rows = 0;
  std::uint32_t length = 0;  // cells of the current run before this one
  std::uint64_t unordered = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const std::uint64_t c = cell_index(k);
    if (c >= row_end) [[unlikely]] {
      // c > previous here: previous lies in the current row, below row_end.
      if (c >= map_cells) throw_outside(k, c, map_cells);
      const std::uint64_t row = c / row_cells;
      row_base = row * row_cells;
      row_end = row_base + row_cells;
      row_doppler_[rows] = static_cast<std::uint32_t>(row);
      row_first_run_[rows] = runs;
      ++rows;
      ++runs;
      length = 0;
    } else {
      // gap = 0: the cell continues the run; gap < 0 (top bit set): out of
      // order. Arithmetic rather than selects, which the compiler would turn
      // into branches mispredicted on every coin flip of a random map.
      const std::uint64_t gap = c - previous - 1;
      unordered |= gap;
      const auto opens = static_cast<std::uint32_t>(gap != 0);
      runs += opens;
      length = (length + 1) & (opens - 1);
    }
    const auto column = static_cast<std::uint32_t>(c - row_base);
    first[runs - 1] = column - length;
    last[runs - 1] = column;
    cell_run[k] = runs - 1;
    previous = c;
  }
  if (unordered >> 63) [[unlikely]]
    for (std::size_t k = 1; k < n; ++k)
      if (cell_index(k) <= cell_index(k - 1)) throw_unsorted(k, cell_index(k), cell_index(k - 1));
  runs_ = runs;
  rows_ = rows;
  row_first_run_[rows] = runs;
  std::uint32_t* parent = parent_.data();
  for (std::uint32_t r = 0; r < runs; ++r) parent[r] = r;
}

void Clusterer::unite_adjacent_rows() {
  // Row pairs (j - 1, j) on neighbouring Doppler bins, each with an edge
  // segment as long as its sweep can be (one step per run of the two rows).
  std::uint32_t pairs = 0;
  std::size_t capacity = 0;
  for (std::uint32_t j = 1; j < rows_; ++j)
    if (row_doppler_[j] == row_doppler_[j - 1] + 1) {
      pair_row_[pairs] = j;
      pair_edge_first_[pairs] = capacity;
      capacity += row_first_run_[j + 1] - row_first_run_[j - 1];
      ++pairs;
    }
  if (edges_.size() < capacity) edges_.resize(capacity);
  sweep_row_pairs(pairs);
  // Unions in row order: a row's runs are singletons until its own pair.
  for (std::uint32_t p = 0; p < pairs; ++p) {
    const RunEdge* first = edges_.data() + pair_edge_first_[p];
    unite_along_edges(first, first + pair_edges_[p], parent_.data(), runs_);
  }
}

void Clusterer::sweep_row_pairs(std::uint32_t pairs) {
  constexpr std::size_t kLanes = 4;  // run_sweep::run_four
  const run_sweep::RunBins runs{run_first_.data(), run_last_.data()};
  auto open = [&](run_sweep::Sweep& s, std::uint32_t p) {
    const std::uint32_t j = pair_row_[p];
    s.i = row_first_run_[j];
    s.a_last = row_first_run_[j + 1];
    s.t = row_first_run_[j - 1];
    s.b_last = row_first_run_[j];
    s.out = edges_.data() + pair_edge_first_[p];
  };
  auto close = [&](const run_sweep::Sweep& s, std::uint32_t p) {
    pair_edges_[p] = static_cast<std::uint32_t>(s.out - (edges_.data() + pair_edge_first_[p]));
  };

  std::uint32_t next = 0;
  if (pairs >= kLanes) {
    // kLanes sweeps side by side; a finished one takes the next row pair,
    // until none is left.
    run_sweep::Sweep lanes[kLanes];
    std::uint32_t lane_pair[kLanes];
    bool lane_done[kLanes] = {};
    for (std::size_t k = 0; k < kLanes; ++k) {
      lane_pair[k] = next;
      open(lanes[k], next++);
    }
    for (bool all_live = true; all_live;) {
      std::uint32_t steps = lanes[0].safe_steps();
      for (const auto& s : lanes) steps = std::min(steps, s.safe_steps());
      run_sweep::run_four(runs, lanes[0], lanes[1], lanes[2], lanes[3], steps);
      for (std::size_t k = 0; k < kLanes; ++k) {
        if (lanes[k].live()) continue;
        close(lanes[k], lane_pair[k]);
        if (next < pairs) {
          lane_pair[k] = next;
          open(lanes[k], next++);
        } else {
          lane_done[k] = true;
          all_live = false;
        }
      }
    }
    for (std::size_t k = 0; k < kLanes; ++k)
      if (!lane_done[k]) {
        run_sweep::run_to_end(runs, lanes[k]);
        close(lanes[k], lane_pair[k]);
      }
  }
  for (; next < pairs; ++next) {
    run_sweep::Sweep s;
    open(s, next);
    run_sweep::run_to_end(runs, s);
    close(s, next);
  }
}

void Clusterer::unite_doppler_wrap(std::uint64_t n_doppler) {
  // With two rows the wrap joins rows already joined as neighbours; with one
  // there is no other row.
  if (n_doppler < 3 || rows_ < 2) return;
  if (row_doppler_[0] != 0 || row_doppler_[rows_ - 1] != n_doppler - 1) return;
  // The last row as a, row 0 as b; both rows' sets have settled, so this is
  // a general union of two finds, edge by edge.
  run_sweep::Sweep s;
  s.i = row_first_run_[rows_ - 1];
  s.a_last = row_first_run_[rows_];
  s.t = row_first_run_[0];
  s.b_last = row_first_run_[1];
  while (s.live()) {
    RunEdge edge = 0;
    s.out = &edge;
    run_sweep::step({run_first_.data(), run_last_.data()}, s.i, s.t, s.out);
    if (s.out != &edge) union_find::unite(parent_.data(), run_sweep::edge_a(edge), run_sweep::edge_b(edge));
  }
}

std::uint32_t Clusterer::flatten() {
  // parent_[r] <= r with the root the smallest run of its set: ascending, a
  // run's parent already holds the set's final label (Wu et al. 2009,
  // FLATTEN). Without a branch: at densities near the percolation threshold
  // whether a run is a root is a coin flip. A root reads its own entry, not
  // yet written, and discards it.
  const std::uint32_t* parent = parent_.data();
  std::uint32_t* run_label = run_label_.data();
  std::uint32_t clusters = 0;
  for (std::uint32_t r = 0; r < runs_; ++r) {
    const std::uint32_t p = parent[r];
    const std::uint32_t inherited = run_label[p];
    const auto is_root = static_cast<std::uint32_t>(p == r);
    run_label[r] = is_root ? clusters : inherited;
    clusters += is_root;
  }
  return clusters;
}

}  // namespace semta::measure
