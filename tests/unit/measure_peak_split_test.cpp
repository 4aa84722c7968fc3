// PeakSplitter on synthetic clusters: one peak stays one part, two peaks 3
// range bins apart with a deep enough saddle are two, a plateau or a shallow
// saddle stays one, the Doppler wrap joins like the Clusterer's, and the parts
// always refine the Hoshen-Kopelman clusters.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>
#include <set>
#include <vector>

#include "core/errors.hpp"
#include "measure/clustering.hpp"
#include "measure/peak_split.hpp"

namespace {

using semta::dsp::DetectedCell;
using semta::measure::ClusterLabels;
using semta::measure::PeakSplitter;

constexpr std::size_t kDoppler = 16;
constexpr std::size_t kRange = 64;
constexpr double kSaddleDb = 3.0;

// Amplitude of the Hamming-weighted compressed pulse at u resolution cells
// from its peak: 0.54 sinc(u) + 0.23 (sinc(u - 1) + sinc(u + 1)).
double hamming_response(double u) {
  auto sinc = [](double x) { return std::abs(x) < 1e-12 ? 1.0 : std::sin(M_PI * x) / (M_PI * x); };
  return 0.54 * sinc(u) + 0.23 * (sinc(u - 1) + sinc(u + 1));
}

// The cells of a map whose power is the incoherent sum of point targets
// (doppler, range, peak power), range sampled twice per resolution cell as
// the default radar's f_s = 2 bw, Doppler once, kept where the power exceeds
// floor (the detector), sorted by cell.
struct Target {
  double doppler, range, power;
};
std::vector<DetectedCell> map_of(const std::vector<Target>& targets, double floor) {
  std::vector<DetectedCell> cells;
  for (std::size_t d = 0; d < kDoppler; ++d)
    for (std::size_t r = 0; r < kRange; ++r) {
      double p = 0;
      for (const auto& t : targets) {
        const double h = hamming_response((static_cast<double>(r) - t.range) / 2.0) *
                         hamming_response(static_cast<double>(d) - t.doppler) / (0.54 * 0.54);
        p += t.power * h * h;
      }
      if (p > floor) cells.push_back({static_cast<std::uint32_t>(d * kRange + r), p, 0.0, 1.0});
    }
  return cells;
}

// Cells of one row from a list of powers starting at range bin first.
std::vector<DetectedCell> row_of(std::size_t doppler, std::size_t first, const std::vector<double>& powers) {
  std::vector<DetectedCell> cells;
  for (std::size_t k = 0; k < powers.size(); ++k)
    cells.push_back({static_cast<std::uint32_t>(doppler * kRange + first + k), powers[k], 0.0, 1.0});
  return cells;
}

TEST(UnitPeakSplit, OnePeakStaysOne) {
  PeakSplitter split(kSaddleDb);
  // On a bin, between bins, and strong (every cell down to -40 dB detected; the
  // -42.7 dB Hamming sidelobes are not).
  for (const Target t : {Target{5, 20, 1e3}, Target{5.5, 20.5, 1e3}, Target{7.3, 30.25, 1e4}}) {
    const auto cells = map_of({t}, 1.0);
    ASSERT_GT(cells.size(), 6u);
    EXPECT_EQ(split.split(cells, kDoppler, kRange).count, 1u) << t.doppler << " " << t.range;
  }
}

TEST(UnitPeakSplit, TwoPeaksThreeBinsApartSplitAtTheSaddle) {
  // One row: peaks at bins 12 and 15, the saddle 4 dB below the lower one.
  const auto cells = row_of(0, 10, {0.1, 0.6, 1.0, 0.4, 0.4, 0.9, 0.5});
  PeakSplitter split(kSaddleDb);
  const ClusterLabels parts = split.split(cells, kDoppler, kRange);
  ASSERT_EQ(parts.count, 2u);
  // Each cell goes to the peak it climbs to: bins 10-13 and 14-16.
  EXPECT_EQ(std::vector<std::uint32_t>(parts.label.begin(), parts.label.end()),
            (std::vector<std::uint32_t>{0, 0, 0, 0, 1, 1, 1}));
  // The Clusterer sees one cluster.
  semta::measure::Clusterer hk;
  EXPECT_EQ(hk.label(cells, kDoppler, kRange).count, 1u);
}

TEST(UnitPeakSplit, TwoTargetsInOneDopplerBinSplitThreeRangeBinsApart) {
  // Two equal targets 3 and 4 bins apart, sampled on the bins; incoherent sum,
  // every cell within 30 dB of the peak detected, so the clusters touch.
  PeakSplitter split(0.5);
  for (double gap : {3.0, 4.0}) {
    const auto cells = map_of({{6, 20, 1e3}, {6, 20 + gap, 1e3}}, 1.0);
    semta::measure::Clusterer hk;
    ASSERT_EQ(hk.label(cells, kDoppler, kRange).count, 1u) << gap;
    EXPECT_EQ(split.split(cells, kDoppler, kRange).count, 2u) << gap;
  }
  // 4 bins apart the saddle lies 4.4 dB below the peaks: split at 3 dB too.
  PeakSplitter at_three(kSaddleDb);
  EXPECT_EQ(at_three.split(map_of({{6, 20, 1e3}, {6, 24, 1e3}}, 1.0), kDoppler, kRange).count, 2u);
}

TEST(UnitPeakSplit, PlateauStaysOne) {
  PeakSplitter split(0.0);  // even with no saddle depth required
  const auto cells = row_of(3, 5, {2.0, 2.0, 2.0, 2.0, 2.0});
  EXPECT_EQ(split.split(cells, kDoppler, kRange).count, 1u);
  // A block of equal cells on three rows.
  std::vector<DetectedCell> block;
  for (std::size_t d = 2; d < 5; ++d)
    for (const auto& c : row_of(d, 8, {1.0, 1.0, 1.0, 1.0})) block.push_back(c);
  EXPECT_EQ(split.split(block, kDoppler, kRange).count, 1u);
}

TEST(UnitPeakSplit, ShallowSaddleStaysOne) {
  // Peaks 1.0 and 0.8 over a saddle of 0.5: 2.0 dB below the lower peak.
  const auto cells = row_of(0, 10, {0.2, 1.0, 0.5, 0.8, 0.3});
  EXPECT_EQ(PeakSplitter(kSaddleDb).split(cells, kDoppler, kRange).count, 1u);
  EXPECT_EQ(PeakSplitter(2.0).split(cells, kDoppler, kRange).count, 2u);  // exactly at the depth: apart
  EXPECT_EQ(PeakSplitter(1.9).split(cells, kDoppler, kRange).count, 2u);
  // A chain of shallow ripples folds into one part even when the outer peaks
  // are far apart: 1.0 - 0.7 - 0.9 - 0.7 - 1.0, each dip < 3 dB.
  const auto ripples = row_of(1, 20, {1.0, 0.7, 0.9, 0.7, 1.0});
  EXPECT_EQ(PeakSplitter(kSaddleDb).split(ripples, kDoppler, kRange).count, 1u);
}

TEST(UnitPeakSplit, DopplerWrapJoinsAndSplitsLikeOneMap) {
  // One target centred on the wrap (row 0 and row kDoppler - 1): one part.
  const auto cells = map_of({{-0.2, 30, 1e3}, {kDoppler - 0.2, 30, 1e3}}, 1.0);  // the image keeps it periodic
  EXPECT_EQ(PeakSplitter(kSaddleDb).split(cells, kDoppler, kRange).count, 1u);
}

TEST(UnitPeakSplit, PartsRefineTheClusters) {
  std::mt19937 rng(7);
  std::bernoulli_distribution hit(0.45);
  std::uniform_real_distribution<double> power(0.5, 50.0);
  std::vector<DetectedCell> cells;
  for (std::size_t c = 0; c < kDoppler * kRange; ++c)
    if (hit(rng)) cells.push_back({static_cast<std::uint32_t>(c), power(rng), 0.0, 1.0});
  semta::measure::Clusterer hk;
  const auto clusters = hk.label(cells, kDoppler, kRange);
  const std::vector<std::uint32_t> cluster(clusters.label.begin(), clusters.label.end());
  PeakSplitter fine(kSaddleDb);
  const auto parts = fine.split(cells, kDoppler, kRange);
  EXPECT_GT(parts.count, clusters.count);
  std::map<std::uint32_t, std::set<std::uint32_t>> clusters_of_part;
  for (std::size_t i = 0; i < cells.size(); ++i) clusters_of_part[parts.label[i]].insert(cluster[i]);
  for (const auto& [part, of] : clusters_of_part) EXPECT_EQ(of.size(), 1u) << part;
  // Labels in order of first appearance: the first cell opens part 0, and a
  // new label is always the next number.
  std::uint32_t next = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    ASSERT_LE(parts.label[i], next);
    if (parts.label[i] == next) ++next;
  }
  // With a depth no saddle reaches, the parts are the clusters.
  PeakSplitter coarse(100.0);
  const auto same = coarse.split(cells, kDoppler, kRange);
  EXPECT_EQ(same.count, clusters.count);
  EXPECT_EQ(std::vector<std::uint32_t>(same.label.begin(), same.label.end()), cluster);
}

TEST(UnitPeakSplit, RejectsBadInput) {
  EXPECT_THROW(PeakSplitter(-1.0), semta::Error);
  EXPECT_THROW(PeakSplitter(std::nan("")), semta::Error);
  PeakSplitter split(kSaddleDb);
  std::vector<DetectedCell> unsorted = {{5, 1, 0, 1}, {4, 1, 0, 1}};
  EXPECT_THROW(split.split(unsorted, kDoppler, kRange), semta::Error);
  std::vector<DetectedCell> outside = {{static_cast<std::uint32_t>(kDoppler * kRange), 1, 0, 1}};
  EXPECT_THROW(split.split(outside, kDoppler, kRange), semta::Error);
  EXPECT_EQ(split.split({}, kDoppler, kRange).count, 0u);
}

}  // namespace
