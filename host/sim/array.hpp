#pragma once
// The unit's uniform linear array (the seed's PhasedSetup): element positions,
// steering vectors, phase-quantised beam weights, sum/difference beams, the
// element pattern and the basis that ties element noise to beam noise.
//
// Elements lie on the array axis at d_e = (e - (N-1)/2) d from the phase
// centre. A plane wave from cone angle theta (u = sin theta) reaches element
// e with phase exp(+j k d_e u), k = 2 pi / lambda (the steering vector).
// Beamforming forms y = w^H x. The sum weights steer to u_s,
// w_e = exp(j q(k d_e u_s)) with q() rounding to the phase shifters' 2^bits
// levels; the difference weights are d_e = j s_e w_e with s_e = -1 on the
// left half, +1 on the right half (0 for the centre element of an odd
// array), which makes the monopulse ratio Re(delta/sum) real and positive
// for targets toward the array axis: Re(delta/sum) ~ (pi N d / (2 lambda)) (u - u_s).
#include <complex>
#include <vector>

#include "sim/radar_parameters.hpp"

namespace semta::sim {

using cdouble = std::complex<double>;

class UniformLinearArray {
 public:
  explicit UniformLinearArray(const RadarParameters& radar);

  int elements() const { return static_cast<int>(positions_.size()); }
  double position(int e) const { return positions_[static_cast<std::size_t>(e)]; }  // m along the axis
  double wavenumber() const { return k_; }

  // exp(j k d_e u) for every element.
  std::vector<cdouble> steering_vector(double sin_angle) const;

  // Phase-quantised sum-beam weights for a beam steered to `steer_rad`.
  std::vector<cdouble> sum_weights(double steer_rad) const;
  // Difference-beam weights j s_e w_e from the sum weights.
  std::vector<cdouble> difference_weights(const std::vector<cdouble>& sum) const;

  // The electrical boresight of the monopulse for a beam steered to
  // steer_rad: the sine u_0 near sin(steer) where Re(delta / sum) of the
  // phase-quantised weights vanishes. With ideal phases u_0 = sin(steer);
  // phase_bits rounding moves both beams by a deterministic amount that
  // depends on the steering (6 bits, 8 elements: up to a few mrad), which an
  // angle read as sin(steer) + mono_coeff Re(delta/sum) would carry as a bias
  // that no filter averages away. Secant iterations on the ratio, which is
  // linear in u near the axis; returns sin(steer) if they do not converge.
  double monopulse_axis_sin(double steer_rad) const;

  // Element power pattern cos(theta), zero behind the array. The two-way
  // element amplitude factor (transmit and receive) is therefore cos(theta).
  static double element_power_pattern(double angle_rad);

  // Normalised transmit array factor toward u for a transmit beam with the
  // sum weights w: (1/N) sum_e conj(w_e) exp(j k d_e u) (1 at the steering
  // angle without quantisation).
  cdouble transmit_factor(const std::vector<cdouble>& sum_weights, double sin_angle) const;

  // y = w^H a: beam response to a unit plane wave from u.
  static cdouble beam_response(const std::vector<cdouble>& weights, const std::vector<cdouble>& steering);

  // Orthonormal basis B (column-major N x N) whose first column is w/|w|
  // and second d/|d| (Gram-Schmidt with the standard basis, in double).
  // Element noise n = B g with g ~ CN(0, sigma^2 I) is white (B unitary), and
  // its sum and difference beams are |w| g_0 and |d| g_1: the beamformer can
  // draw the beam noise directly and the element cube, when it is saved,
  // uses the same g.
  std::vector<cdouble> noise_basis(const std::vector<cdouble>& sum, const std::vector<cdouble>& diff) const;

 private:
  std::vector<double> positions_;
  double k_;
  int phase_bits_;
};

}  // namespace semta::sim
