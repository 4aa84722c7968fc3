#pragma once
// The detection-level simulator of no-simulation mode (the seed's
// SimulateDetections and SimulateAxes): per frame and unit, the
// measurements the waveform-level chain would have produced, drawn from the
// curves `semta calibrate` measured instead of simulated and processed.
//
//   effective SNR  S_e = S_truth + 10 log10(sigma(f_c, aspect) / ave_rcs)
//                        + 20 log10(g_e(theta) |F_tx(u)| |w^H a(u)| / N)
//       S_truth is truth.csv's radar-equation SNR (ave_rcs, beam on target);
//       sigma is the RCS model's coherent sum at the frame's aspect (so the
//       target fluctuates as in the waveform run); g_e the two-way element
//       factor, F_tx the transmit array factor and w^H a / N the receive sum
//       beam of EchoModel, all at the beam's steering (its loss at the offset).
//   detection      with probability Pd_i(S_e) (i: search M-of-N or track
//                  incoherent), and only inside the tested range window
//   measured SNR   S_m = S_e + gain_i(S_e) + spread_i(S_e) n    (n ~ N(0,1))
//   errors         range  R + offset(R) + g + sqrt(var_R(S_m) - s_g^2) n   (range offset curve: the raw
//                         centroid bias; g the frame's range glint, drawn by the caller as the
//                         frame-correlated sequence of variance s_g^2 = VarianceModel::range_glint_var
//                         that the tracker models, engine/range_glint_sequence.hpp; range_glint_var_m2
//                         set on every measurement as the chain's estimator sets it)
//                  radial velocity v + sqrt(var_v(S_m)) n, wrapped into the Doppler axis
//                  angle  theta + sqrt(var_theta(S_m, steer)) n (monopulse; else the steering, not valid)
//                  with VarianceModel's variances of the measured-error curves, the angle std
//                  times the calibrated factor at the steering offset (angle_offset.csv) and
//                  the integration's (angle_integration.csv: the curve pools both).
//   axes           (SimulateAxes) range bins c/(2 f_s), Doppler bins lambda prf/(2 n_p); a
//                  one-cell cluster's centroid is its cell, so a measurement with one cell
//                  (calibrated mean cells below 1.5) lies on the bin grid, as in the chain,
//                  before the LFM range-Doppler coupling is removed.
//   false          Poisson(rate_i) per frame (false_measurements.csv), uniform over the range gate and the Doppler
//                  axis (one cell each), angle uniform over the main beam, at the calibrated
//                  mean false SNR.
// Random numbers: Philox (seed, trial) with counter (block, frame, unit,
// kDetectionDraws): a trial replays alone and trial t draws the same numbers
// at every fidelity point. Blocks 0 and 1: the (first) target; 2 to 2 + 63: the false
// measurements; kRangeGlintBlock (+ k for target k): the range glint's innovation;
// kMoreTargetsBlock on: the other targets'.
#include <optional>
#include <span>
#include <vector>

#include "core/philox.hpp"
#include "measure/measurement.hpp"
#include "sim/array.hpp"
#include "sim/detection_curves.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/range_offset_curve.hpp"
#include "sim/rcs_model.hpp"
#include "sim/trajectory.hpp"
#include "sim/truth.hpp"
#include "sim/variance_model.hpp"

namespace semta::sim {

// The effective SNR of a frame (above), shared by the simulator and the
// calibration that measures Pd against it.
class EffectiveSnr {
 public:
  EffectiveSnr(const RadarParameters& radar, const Trajectory& trajectory, const TargetRcsModel& rcs,
               double ave_rcs_m2);
  double operator()(const RadarUnit& unit, const TruthRow& truth, double steer_rad) const;
  // The beam term alone, dB (<= 0 up to phase quantisation).
  double beam_gain_db(double target_angle_rad, double steer_rad) const;

 private:
  const RadarParameters& radar_;
  const Trajectory& trajectory_;
  const TargetRcsModel& rcs_;
  UniformLinearArray array_;
  double ave_rcs_m2_;
};

// One target of a frame: its truth, its effective SNR model and its range glint (m).
struct TargetInFrame {
  const TruthRow* truth = nullptr;
  const EffectiveSnr* snr = nullptr;
  double range_glint_m = 0;
};

struct FrameDraw {
  CurveIntegration integration = CurveIntegration::search;
  double steer_rad = 0;
  bool monopulse = true;  // the plan's: n_ant >= 2
  double range_glint_m = 0;  // g above (0: the range error is white)
};

class DetectionSimulator {
 public:
  // Philox block of the range glint sequence's innovations (above the false measurements' blocks).
  static constexpr std::uint32_t kRangeGlintBlock = 1u << 16;  // + target index (several targets)
  // Philox blocks of target k >= 1's draws: kMoreTargetsBlock + 2 (k - 1) and the next.
  static constexpr std::uint32_t kMoreTargetsBlock = 1u << 17;

  DetectionSimulator(const RadarParameters& radar, EffectiveSnr snr, DetectionCurves curves, VarianceModel variance,
                     std::optional<RangeOffsetCurve> raw_offset, bool range_off, PhiloxKey key);

  // The frame's measurements in the order: the target's (if detected), then
  // the false ones.
  std::vector<measure::Measurement> frame(const RadarUnit& unit, const TruthRow& truth, const FrameDraw& draw) const;
  // Several targets (the first is the one-target frame's, drawing the same
  // numbers): one measurement per resolution cell that holds targets, those
  // in one cell merged (detection_simulator.cpp), then the false ones.
  // draw.range_glint_m is unused: each target brings its own.
  std::vector<measure::Measurement> frame(const RadarUnit& unit, std::span<const TargetInFrame> targets,
                                          const FrameDraw& draw) const;
  double effective_snr_db(const RadarUnit& unit, const TruthRow& truth, double steer_rad) const {
    return snr_(unit, truth, steer_rad);
  }
  // s_g^2, the variance of FrameDraw::range_glint_m.
  double range_glint_var() const { return variance_.range_glint_var(); }

 private:
  measure::Measurement finish(measure::Measurement m, double snr_db, double steer, bool monopulse) const;
  std::optional<measure::Measurement> target_draw(const RadarUnit& unit, const TruthRow& truth, double s_e,
                                                  const PhiloxBlock& b0, const PhiloxBlock& b1, const FrameDraw& draw,
                                                  double range_glint_m) const;

  RadarParameters radar_;
  EffectiveSnr snr_;
  DetectionCurves curves_;
  VarianceModel variance_;
  std::optional<RangeOffsetCurve> raw_offset_;
  bool range_off_;
  PhiloxKey key_;
};

}  // namespace semta::sim
