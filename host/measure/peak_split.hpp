#pragma once
// Splitting of detection clusters at their local maxima (radar.cluster_split =
// "peaks"): two targets a few range bins apart give cells that touch, so the
// Hoshen-Kopelman labelling (clustering.hpp) makes one cluster of them and the
// centroid one measurement between them. A plot extractor resolves them at
// the peaks of the power surface (Richards, "Fundamentals of Radar Signal
// Processing", 2nd ed., sec. 6.2: peak detection after the detector; the
// watershed of Vincent & Soille, "Watersheds in digital spaces", IEEE PAMI
// 13(6), 1991, here by steepest ascent):
//   1. a cell is a peak when no 8-neighbour in the detection list is larger
//      (range does not wrap, Doppler does, as in the Clusterer); equal powers
//      are ordered by list entry, the earlier one larger, so a plateau is one
//      peak and the result is deterministic;
//   2. every other cell moves to its largest neighbour, and so climbs to one
//      peak: its basin;
//   3. basins that touch merge unless the saddle between them (the highest
//      pass: over touching cell pairs of the two, the lower cell's power) is
//      at least saddle_db below the lower of their two peaks. The pairs are
//      taken from the highest saddle down and merged sets keep their largest
//      peak, so a chain of shallow ripples on one target's mainlobe folds into
//      one part (the persistence order of the watershed's saddles).
// Each part then gives its own measurement through the CentroidEstimator.
// Why a saddle depth, and why 1 dB by default: on one target the sampled
// compressed pulse falls monotonically from its peak down the mainlobe
// (hamming window, two samples per resolution cell: -1.75 dB half a cell
// off, -7.4 dB one cell off), so a spurious peak inside a cluster is a noise
// ripple, of the order of the power's fluctuation at the cell's SNR (about
// 4.34 sqrt(2 / SNR) dB rms: 0.6 dB at 20 dB, 0.25 dB at 28 dB). Two equal
// targets 1.5 resolution cells apart (3 bins) dip only about 1 dB between
// their peaks on average over their relative phase (|0.82 + 0.43 e^{i phi}|^2
// against 1 at the sampled saddle), 2 cells apart (4 bins) 4.4 dB; a depth
// of 1 dB keeps the targets whose echoes dip and merges the ripples of a
// strong mainlobe. Sidelobes are not handled: a target strong enough for
// its -42.7 dB hamming sidelobes to be detected gives them their own
// clusters without the split, and their own parts with it.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "dsp/detected_cell.hpp"
#include "measure/clustering.hpp"

namespace semta::measure {

// Splits labellings; owns its scratch (valid until the next split), like the
// Clusterer. Not thread-safe: one per thread.
class PeakSplitter {
 public:
  // saddle_db >= 0: the depth of the saddle below the lower peak that keeps
  // two peaks apart (0: every local maximum is a part of its own). Throws
  // semta::Error when it is negative or not finite.
  explicit PeakSplitter(double saddle_db);

  // cells: the detected cells sorted strictly ascending by cell index, as the
  // Clusterer takes them, on the n_doppler x n_range map. The parts refine
  // the Hoshen-Kopelman clusters (neighbours are the same 8-connected cells),
  // labelled 0..count-1 in order of their first cell in the list.
  ClusterLabels split(std::span<const dsp::DetectedCell> cells, std::size_t n_doppler, std::size_t n_range);

 private:
  struct Pass {
    double saddle = 0;        // the lower power of the touching pair
    std::uint32_t lower = 0;  // list entry of that lower cell (orders equal saddles)
    std::uint32_t a = 0, b = 0;  // the two basins
  };

  bool above(std::size_t i, std::size_t j) const;  // cell i is larger than cell j in the total order
  template <class Visit>
  void for_each_neighbour(std::span<const dsp::DetectedCell> cells, std::size_t i, std::size_t n_doppler,
                          std::size_t n_range, Visit visit) const;
  std::uint32_t find(std::uint32_t b);

  double ratio_;                     // 10^(saddle_db / 10)
  std::vector<double> power_;        // usable power per entry (0 when not finite or not positive)
  std::vector<std::uint32_t> up_;    // steepest-ascent neighbour (itself at a peak)
  std::vector<std::uint32_t> order_;  // entries from the largest down
  std::vector<std::uint32_t> basin_;  // basin of each entry
  std::vector<double> peak_;          // peak power of each basin (of each union-find root)
  std::vector<std::uint32_t> parent_;  // union-find over basins
  std::vector<Pass> passes_;
  std::vector<std::uint32_t> part_of_root_;
  std::vector<std::uint32_t> label_;
};

}  // namespace semta::measure
