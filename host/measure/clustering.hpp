#pragma once
// Connected-component labelling of a frame's binary detection map (the seed's
// Detection.m: "the Hoshen-Kopelman algorithm is used to determine all
// connected components of the binary detection data cube").
//
// The map is the range x Doppler plane of the power cube (core/cube_layout.hpp:
// row = Doppler bin, column = range bin, cell = doppler * n_range + range).
// Connectivity is 8-neighbour. The Doppler axis is circular (the FFT's
// frequency axis wraps: row n_doppler-1 neighbours row 0); range does not wrap.
//
// The input is the sparse list of detected cells sorted by cell index, as the
// device returns it, so the cost follows the number of detected cells, never
// the map size. Method: a run-based two-scan labelling (He, Chao & Suzuki,
// "A run-based two-scan labeling algorithm", IEEE Trans. Image Process. 17(5),
// 2008), which is Hoshen-Kopelman (Phys. Rev. B 14, 3438, 1976) with maximal
// horizontal runs of detected cells as the provisional clusters:
//   1. one pass over the list cuts it into runs (consecutive cells of a row);
//   2. for each pair of non-empty neighbouring rows, a sweep of their two
//      sorted run lists (run_sweep.hpp) lists the touching runs; sweeps of
//      different row pairs are independent and run four at a time;
//   3. row pair by row pair, the touching runs are united (union_find.hpp),
//      then the last row's runs with row 0's (the Doppler wrap);
//   4. the union-find forest is flattened into compact labels 0..K-1 in order
//      of first appearance in the list, and each cell takes its run's label.
// Union-find links the larger root under the smaller one and finds with path
// halving. Keeping every root the smallest index of its set is what makes the
// flattening a single ascending pass with no finds (Wu, Otoo & Suzuki,
// "Optimizing two-pass connected-component labeling algorithms", Pattern Anal.
// Appl. 12, 2009: FLATTEN) and the labels deterministic. Union by rank would
// break that invariant; on raster-ordered image graphs linking by index with
// path compression is already near-linear (Wu et al. 2009; Fiorio &
// Gustedt, "Two linear time Union-Find strategies for image processing",
// Theor. Comput. Sci. 154, 1996), and on the benchmark maps 95-98% of the
// finds stop after one link (union_find.hpp).
// The inner loops avoid branches on the map's content (run continuation,
// sweep advance, root tests), which on random maps the predictor misses half
// the time; bench/detect_bench.cpp measures the throughput.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dsp/detected_cell.hpp"

namespace semta::measure {

// Labels of one labelling, a view into the Clusterer's storage: valid until
// the Clusterer labels the next list or is destroyed.
struct ClusterLabels {
  std::span<const std::uint32_t> label;  // label[i] is the cluster of list entry i: 0..count-1
  std::uint32_t count = 0;               // clusters; numbered in order of their first cell in the list
};

// Labels detection lists; owns its scratch so that labelling frame after frame
// allocates nothing once the buffers have grown to the largest list seen.
// Not thread-safe: use one Clusterer per thread.
class Clusterer {
 public:
  // cells: detected cells sorted strictly ascending by cell index, every
  // index < n_doppler * n_range (throws semta::Error otherwise: a list that
  // breaks this is a bug upstream). The map may hold at most 2^32 cells so
  // that every index fits the uint32 cell index.
  ClusterLabels label(std::span<const dsp::DetectedCell> cells, std::size_t n_doppler, std::size_t n_range);
  ClusterLabels label(std::span<const std::uint32_t> cells, std::size_t n_doppler, std::size_t n_range);

 private:
  template <class CellIndex>
  ClusterLabels label_list(std::size_t n, CellIndex cell_index, std::size_t n_doppler, std::size_t n_range);

  void grow(std::size_t cells, std::size_t n_doppler);
  template <class CellIndex>
  void cut_runs(std::size_t n, CellIndex cell_index, std::uint64_t map_cells, std::uint64_t row_cells);
  void unite_adjacent_rows();
  void sweep_row_pairs(std::uint32_t pairs);
  void unite_doppler_wrap(std::uint64_t n_doppler);
  std::uint32_t flatten();

  // Runs (structure of arrays, index = run id in list order). All buffers
  // only grow; nothing is allocated per call once they fit the largest list.
  std::vector<std::uint32_t> run_first_;  // first range bin of the run
  std::vector<std::uint32_t> run_last_;   // last range bin of the run (inclusive)
  std::vector<std::uint32_t> parent_;     // union-find forest over runs; parent_[r] <= r always
  std::vector<std::uint32_t> run_label_;  // compact label of each run after flattening
  // Non-empty rows in ascending order: Doppler bin and first run id; an extra
  // entry closes the last row (its first run = number of runs).
  std::vector<std::uint32_t> row_doppler_;
  std::vector<std::uint32_t> row_first_run_;
  // Pairs of non-empty rows on neighbouring Doppler bins: the later row's
  // index in the row list, where its edges start, and how many there are.
  std::vector<std::uint32_t> pair_row_;
  std::vector<std::size_t> pair_edge_first_;
  std::vector<std::uint32_t> pair_edges_;
  // Edges: touching (run of row j, run of row j - 1), row pair by row pair,
  // packed as run of row j | run of row j - 1 << 32.
  std::vector<std::uint64_t> edges_;
  // Per list entry: its run id while labelling, then its cluster label.
  std::vector<std::uint32_t> cell_label_;
  std::uint32_t runs_ = 0;
  std::uint32_t rows_ = 0;
};

}  // namespace semta::measure
