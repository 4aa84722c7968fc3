#pragma once
// The target's reflectivity (the seed's TargetRCSModel).
//
// rcs_model = "model": an ensemble of n_sc point scatterers spread uniformly
// over a dim x dim horizontal square about the target centre (positions drawn
// from Philox, stream kScattererLayout), each of RCS ave_rcs / n_sc, so the
// coherent sum fluctuates with frequency and aspect while its expectation
// over aspect is ave_rcs. With specular_on, a specular term of a
// semi-cylindrical body is added at the centre: a lobe about broadside
// (line of sight normal to the body axis) that equals peak_rcs at
// broadside, ave_rcs at theta_ave and 0 dBsm at theta_zero. The lobe is the
// generalised Gaussian through those three points,
//   sigma_s(theta) = peak exp(-(|theta| / theta_0)^p),
//   p = ln(ln(peak) / ln(peak/ave)) / ln(theta_zero / theta_ave),
//   theta_0 = theta_ave / ln(peak/ave)^(1/p),
// a smooth envelope of a finite cylinder's sinc^2 specular lobe (Knott,
// Shaeffer and Tuley, "Radar Cross Section", 2nd ed., sec. 6.3).
// rcs_model = "constant": one point scatterer of ave_rcs at the centre.
//
// Body frame: x along the horizontal velocity (the nose), y to its left,
// z up. Phase convention: a scatterer at body offset o seen along the unit
// line-of-sight vector l (target to radar) returns exp(+j 4 pi f (o . l) / c)
// relative to the centre.
#include <Eigen/Core>
#include <complex>
#include <vector>

#include "core/philox.hpp"
#include "scenario/scene.hpp"

namespace semta::sim {

struct BodyScatterer {
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // body frame, m
  double amplitude = 0;                              // sqrt(RCS), m
};

struct RcsTables {
  std::vector<double> freq_hz;     // n_freq points over [freq[0], freq[1]]
  std::vector<double> aspect_deg;  // 0 (nose-on) to 360 - res_a, step res_a; 90 is broadside
  std::vector<double> rcs_m2;      // [aspect][freq], monostatic RCS of the whole model
};

class TargetRcsModel {
 public:
  // `target`: the target's index in the scene; its layout draws use it as
  // the counter's epoch word, so each target has its own ensemble and the
  // first (index 0) keeps the one-target scene's.
  TargetRcsModel(const scenario::RcsSetup& setup, PhiloxKey key, int target = 0);

  const std::vector<BodyScatterer>& scatterers() const { return scatterers_; }
  bool has_specular() const { return specular_; }
  double average_rcs_m2() const { return average_; }

  // Specular RCS (m^2) at `off_broadside_rad` from broadside.
  double specular_rcs(double off_broadside_rad) const;

  // Body-to-world rotation for a target moving with `velocity` (heading from
  // its horizontal part; along +y when it does not move).
  static Eigen::Matrix3d body_to_world(const Eigen::Vector3d& velocity);

  // Aspect of the line of sight from the target to the radar: its body-frame
  // azimuth in [0, 2 pi), 0 nose-on, pi/2 broadside on the left (the
  // aspect axis of RcsTables).
  static double aspect_rad(const Eigen::Vector3d& velocity, const Eigen::Vector3d& target_to_radar);

  // Angle from broadside of the line of sight l (body frame, unit vector).
  static double off_broadside(const Eigen::Vector3d& los_body);

  // Monostatic RCS at frequency f along the body-frame line of sight l.
  double rcs(double f_hz, const Eigen::Vector3d& los_body) const;

  // The seed's RCS characteristic for viewRCSFreq / viewRCSAng.
  RcsTables tabulate(const scenario::RcsSetup& setup) const;

 private:
  std::vector<BodyScatterer> scatterers_;
  bool specular_ = false;
  double average_ = 0;
  double peak_ = 0, theta0_ = 1, shape_ = 2;
};

}  // namespace semta::sim
