#pragma once
// Coordinate estimation of each cluster of detected cells (the seed's
// Detection.m: "Coordinate estimation is performed using a power-weighted
// centroid method ... and an estimation of the target's angle-of-arrival is
// computed by taking a power-weighted average of the amplitude monopulse
// value in each bin of detection").
//
// Per cluster, with w_i = power_i / peak power:
//   range bin      r = sum(w_i r_i) / sum(w_i)
//   Doppler bin    d = d_0 + sum(w_i wrap(d_i - d_0)) / sum(w_i), wrapped into [0, n_p):
//                  the Doppler axis is circular, so offsets are taken from the
//                  cluster's first cell d_0 into (-n_p/2, n_p/2] before averaging
//   range_m        r * range_bin_m, less the LFM range-Doppler coupling c v / (lambda k) of the
//                  measured velocity, minus the range offset curve's offset there when one is given
//   velocity       RadarParameters::velocity_of_bin(d)
//   angle          amplitude monopulse (monopulse.hpp) over the cells where it is defined, about
//                  the quantised beams' electrical axis (UniformLinearArray::monopulse_axis_sin);
//                  none defined, or no monopulse this frame: angle = steer, angle_valid = false
//   power_db       10 log10(peak power); snr_db = 10 log10(peak power / noise at the peak cell)
//   variances      VarianceModel at snr_db (angle: the beam-uniform variance when not valid)
// Weights are relative to the peak so that no sum can overflow; a cluster
// whose powers are all zero (or not finite) gets equal weights. Powers and
// noises that are zero, negative or not finite are held at the smallest
// normal double in the dB values, so that every output is finite whatever the
// input (power_db >= -3076.5 dB).
//
// Measurements come out in cluster-label order (Clusterer: order of each
// cluster's first cell in the list), so the output is deterministic.
#include <optional>
#include <span>
#include <vector>

#include "measure/clustering.hpp"
#include "measure/measurement.hpp"
#include "sim/range_offset_curve.hpp"
#include "sim/variance_model.hpp"
#include "dsp/detected_cell.hpp"
#include "sim/array.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::measure {

// The beam of the frame the detections come from.
struct BeamState {
  double steer_angle_rad = 0;  // steering from broadside, the angle convention of Measurement
  bool monopulse = true;       // a difference channel was formed (false: angle_valid = false)
};

// Where the measurements belong.
struct FrameStamp {
  int unit = 0;
  int frame = 0;
  double time_s = 0;
};

class CentroidEstimator {
 public:
  // range_offset: the centroid correction of range_off; nullopt: none.
  // Throws semta::Error when the radar has no range or Doppler bins.
  CentroidEstimator(const sim::RadarParameters& radar, sim::VarianceModel variance,
                    std::optional<sim::RangeOffsetCurve> range_offset = std::nullopt);

  // cells: the frame's detection list; clusters: its labelling by a
  // Clusterer on the same map (n_p x samples_per_pri). Throws semta::Error
  // when the two disagree in length, a label is out of range, a cell lies
  // outside the map or the steering is not finite.
  std::vector<Measurement> estimate(std::span<const dsp::DetectedCell> cells, const ClusterLabels& clusters,
                                    const BeamState& beam, const FrameStamp& stamp);

 private:
  struct ClusterSums {
    std::uint32_t cells = 0;
    std::uint32_t first_doppler = 0;  // d_0: Doppler bin of the cluster's first cell
    std::size_t peak_entry = 0;       // list entry of the peak power
    double peak_power = 0;            // largest usable power (0: none)
    double monopulse_peak = 0;        // largest power among cells with a defined monopulse value
    double weight = 0;                // sum w_i
    double weighted_range = 0;        // sum w_i r_i
    double weighted_doppler = 0;      // sum w_i wrap(d_i - d_0)
    double monopulse_power = 0;       // sum power_i / monopulse_peak over defined cells
    double monopulse_cross = 0;       // sum cross_i / monopulse_peak over defined cells
  };

  void accumulate(std::span<const dsp::DetectedCell> cells, const ClusterLabels& clusters, bool monopulse);
  Measurement measure(const ClusterSums& sums, std::span<const dsp::DetectedCell> cells, const BeamState& beam,
                      bool monopulse, const FrameStamp& stamp) const;

  sim::RadarParameters radar_;
  sim::UniformLinearArray array_;  // the monopulse axis of the quantised beams (monopulse_axis_sin)
  sim::VarianceModel variance_;
  std::optional<sim::RangeOffsetCurve> range_offset_;
  std::vector<ClusterSums> sums_;  // scratch, reused frame to frame
};

}  // namespace semta::measure
