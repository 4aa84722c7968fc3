#include "measure/estimator.hpp"

#include "core/constants.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <limits>
#include <string>

#include "core/errors.hpp"
#include "measure/monopulse.hpp"

namespace semta::measure {
namespace {

constexpr double kSmallestNormal = std::numeric_limits<double>::min();

// A power usable as a centroid weight: finite and positive, else 0.
double usable(double power) { return std::isfinite(power) && power > 0 ? power : 0.0; }

// 10 log10 of a power held at the smallest normal double: finite for any input.
double finite_db(double power) {
  return 10.0 * std::log10(std::isfinite(power) && power >= kSmallestNormal ? power : kSmallestNormal);
}

}  // namespace

CentroidEstimator::CentroidEstimator(const sim::RadarParameters& radar, sim::VarianceModel variance,
                                     std::optional<sim::RangeOffsetCurve> range_offset)
    : radar_(radar), array_(radar), variance_(std::move(variance)), range_offset_(std::move(range_offset)) {
  if (radar_.n_p < 1 || radar_.samples_per_pri < 1)
    throw Error("CentroidEstimator: the radar needs n_p >= 1 Doppler and samples_per_pri >= 1 range bins");
}

std::vector<Measurement> CentroidEstimator::estimate(std::span<const dsp::DetectedCell> cells,
                                                     const ClusterLabels& clusters, const BeamState& beam,
                                                     const FrameStamp& stamp) {
  if (clusters.label.size() != cells.size())
    throw Error("CentroidEstimator: " + std::to_string(clusters.label.size()) + " labels for " +
                std::to_string(cells.size()) + " detected cells");
  if (!std::isfinite(beam.steer_angle_rad)) throw Error("CentroidEstimator: steering angle is not finite");
  // A single-channel radar has no difference channel, whatever the frame says.
  const bool monopulse = beam.monopulse && radar_.n_ant >= 2 && std::isfinite(radar_.mono_coeff);
  accumulate(cells, clusters, monopulse);
  std::vector<Measurement> out;
  out.reserve(clusters.count);
  for (std::uint32_t k = 0; k < clusters.count; ++k) out.push_back(measure(sums_[k], cells, beam, monopulse, stamp));
  return out;
}

void CentroidEstimator::accumulate(std::span<const dsp::DetectedCell> cells, const ClusterLabels& clusters,
                                   bool monopulse) {
  const auto n_p = static_cast<std::uint32_t>(radar_.n_p);
  const auto n_s = static_cast<std::uint32_t>(radar_.samples_per_pri);
  const std::uint64_t map_cells = std::uint64_t{n_p} * n_s;
  sums_.assign(clusters.count, ClusterSums{});

  // Pass 1: size, first Doppler bin and peaks of each cluster; weights are
  // relative to the peaks, which are known only after the whole list.
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    const std::uint32_t l = clusters.label[i];
    if (l >= clusters.count)
      throw Error("CentroidEstimator: label " + std::to_string(l) + " of entry " + std::to_string(i) +
                  " is not below the cluster count " + std::to_string(clusters.count));
    if (c.cell >= map_cells)
      throw Error("CentroidEstimator: cell " + std::to_string(c.cell) + " lies outside the " + std::to_string(n_p) +
                  " x " + std::to_string(n_s) + " map");
    ClusterSums& s = sums_[l];
    if (s.cells == 0) {
      s.first_doppler = c.cell / n_s;
      s.peak_entry = i;
    }
    ++s.cells;
    const double p = usable(c.power);
    if (p > s.peak_power) {
      s.peak_power = p;
      s.peak_entry = i;
    }
    if (monopulse && monopulse_defined(c) && c.power > s.monopulse_peak) s.monopulse_peak = c.power;
  }

  // Pass 2: the weighted sums.
  const auto n_p64 = static_cast<std::int64_t>(n_p);  // 2 * offset is compared with it: offsets end in (-n_p/2, n_p/2]
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto& c = cells[i];
    ClusterSums& s = sums_[clusters.label[i]];
    const double w = s.peak_power > 0 ? usable(c.power) / s.peak_power : 1.0;
    const std::uint32_t doppler = c.cell / n_s;
    const std::uint32_t range = c.cell - doppler * n_s;
    std::int64_t offset = std::int64_t{doppler} - std::int64_t{s.first_doppler};
    if (2 * offset > n_p64)
      offset -= n_p;
    else if (2 * offset <= -n_p64)
      offset += n_p;
    s.weight += w;
    s.weighted_range += w * range;
    s.weighted_doppler += w * static_cast<double>(offset);
    if (monopulse && monopulse_defined(c)) {
      s.monopulse_power += c.power / s.monopulse_peak;
      s.monopulse_cross += c.cross / s.monopulse_peak;
    }
  }
}

Measurement CentroidEstimator::measure(const ClusterSums& s, std::span<const dsp::DetectedCell> cells,
                                       const BeamState& beam, bool monopulse, const FrameStamp& stamp) const {
  Measurement m;
  m.unit = stamp.unit;
  m.frame = stamp.frame;
  m.time_s = stamp.time_s;
  m.cells = s.cells > static_cast<std::uint32_t>(INT_MAX) ? INT_MAX : static_cast<int>(s.cells);

  // s.weight >= 1: the peak cell has w = 1, and equal weights are 1 each.
  const double range_bin = s.weighted_range / s.weight;
  m.range_m = radar_.range_of_bin(range_bin);

  const double n_p = radar_.n_p;
  double doppler_bin = std::fmod(s.first_doppler + s.weighted_doppler / s.weight, n_p);
  if (doppler_bin < 0) doppler_bin += n_p;
  if (doppler_bin >= n_p) doppler_bin = 0;  // -tiny + n_p rounds to n_p: that is bin 0
  m.radial_velocity_mps = radar_.velocity_of_bin(doppler_bin);
  // Range-Doppler coupling of the LFM: an up-chirp shifted by f_D compresses
  // at delay tau - f_D / k, so a return with radial velocity v (f_D = -2 v /
  // lambda) appears c v / (lambda k) farther (Richards, "Fundamentals of Radar
  // Signal Processing", 2nd ed., sec. 4.6.6). The measured velocity removes it.
  m.range_m -= kSpeedOfLight * m.radial_velocity_mps / (radar_.lambda * radar_.chirp_rate);
  // The empirical residual (range_off), measured on coupling-corrected ranges.
  if (range_offset_) m.range_m = range_offset_->corrected_range_m(m.range_m);

  m.angle_rad = beam.steer_angle_rad;
  m.angle_valid = false;
  if (monopulse && s.monopulse_power > 0) {
    const double ratio = s.monopulse_cross / s.monopulse_power;
    const double angle = monopulse_angle_about(array_.monopulse_axis_sin(beam.steer_angle_rad), radar_.mono_coeff, ratio);
    if (std::isfinite(angle)) {
      m.angle_rad = angle;
      m.angle_valid = true;
    }
  }

  m.power_db = finite_db(s.peak_power);
  m.snr_db = m.power_db - finite_db(cells[s.peak_entry].noise);

  m.range_var_m2 = variance_.range_var(m.snr_db);
  m.range_glint_var_m2 = std::min(variance_.range_glint_var(), m.range_var_m2);
  m.radial_velocity_var = variance_.velocity_var(m.snr_db);
  m.angle_var_rad2 =
      m.angle_valid ? variance_.angle_var(m.snr_db, beam.steer_angle_rad) : variance_.angle_var_without_monopulse();
  return m;
}

}  // namespace semta::measure
