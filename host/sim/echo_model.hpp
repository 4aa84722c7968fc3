#pragma once
// The channel (the seed's RadarSimulation): for each pulse of a CPI, the
// two-way delay, carrier Doppler and complex amplitude of every scatterer's
// return, from the true geometry at that pulse.
//
// What is held constant within a pulse: the envelope delay and the
// amplitude (the target moves 2 v t_p / c ~ 1e-12 s of delay during a 10 us
// pulse); the carrier Doppler is kept as a frequency offset within the pulse.
// Between pulses and CPIs the target moves: every pulse has its own geometry.
// The delay is evaluated at the bounce time t_tx + R/c (one fixed-point step
// of the light-time equation; the residual is v^2 R / c^2, far below 1e-15 s).
//
// Received baseband return of scatterer s for a pulse transmitted at fast
// time 0 (x(t) sampled at t_n = n / f_s within the PRI):
//   x_s(t) = A_s exp(-j 2 pi f_c tau_s) exp(j 2 pi f_D,s t) u(t - tau_s),
//   u(t)   = exp(j pi k (t - t_p/2)^2) for 0 <= t < t_p (up-chirp, k = bw / t_p),
// with A_s from the radar equation (per element: P_t G_t (G_r / N) lambda^2
// sigma_s / ((4 pi)^3 R_tx^2 R_rx^2)), the two-way element pattern and the
// transmit array factor toward the scatterer.
#include <complex>
#include <vector>

#include "sim/array.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "sim/rcs_model.hpp"
#include "sim/scene_target.hpp"
#include "sim/trajectory.hpp"

namespace semta::sim {

struct ScattererReturn {
  double delay_s = 0;           // two-way envelope delay from the transmit instant
  double doppler_hz = 0;        // carrier Doppler f_D = -(2/lambda) dR/dt (positive closing)
  std::complex<double> amplitude = 0;  // sqrt(W) at the element (per-element) or phase centre (factorised)
};

struct CpiEcho {
  int tables = 1;      // n_ant on the per-element path, 1 factorised
  int pulses = 0;
  int scatterers = 0;
  std::vector<ScattererReturn> returns;  // [table][pulse][scatterer]
  // Factorised path: per pulse and beamformed channel, the beam response to
  // the target centre times the pattern terms, [pulse][channel]. The channel
  // signal is gain x (synthesised phase-centre echo).
  std::vector<std::complex<double>> channel_gains;
  // Factorised path: per pulse and element, steering vector times the pattern
  // terms, [pulse][element]; the element signal is gain x echo. Used only to
  // materialise the element cube.
  std::vector<std::complex<double>> element_gains;
  const ScattererReturn& at(int table, int pulse, int s) const {
    return returns[(static_cast<std::size_t>(table) * pulses + pulse) * scatterers + s];
  }
};

// Several targets: their scatterers follow one another in the table (the
// first target's first, each target's specular term after its ensemble), so
// the device sums them all in the same launch and its cost grows with the
// total count alone. The factorised path steers its one gain per pulse
// toward the first target's centre, so it holds one target; the plan picks
// per-element synthesis for several.
class EchoModel {
 public:
  EchoModel(const RadarParameters& radar, const Trajectory& trajectory, const TargetRcsModel& rcs,
            bool per_element);
  EchoModel(const RadarParameters& radar, const std::vector<SceneTarget>& targets, bool per_element);

  // The returns of one CPI whose first pulse leaves at `t0_s`, with the
  // transmit and receive beams steered to `steer_rad` (cone angle).
  CpiEcho cpi(const RadarUnit& unit, double t0_s, double steer_rad) const;

  int scatterers() const;
  const UniformLinearArray& array() const { return array_; }

 private:
  struct Source {
    const Trajectory* trajectory;
    const TargetRcsModel* rcs;
  };
  static int scatterers_of(const TargetRcsModel& rcs);

  const RadarParameters& radar_;
  std::vector<Source> sources_;
  UniformLinearArray array_;
  bool per_element_;
};

}  // namespace semta::sim
