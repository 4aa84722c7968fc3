#include "sim/echo_model.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"
#include "core/errors.hpp"

namespace semta::sim {
namespace {

struct PointAtBounce {
  Eigen::Vector3d position;
  Eigen::Vector3d velocity;
  Eigen::Matrix3d body_to_world;
};

}  // namespace

EchoModel::EchoModel(const RadarParameters& radar, const Trajectory& trajectory, const TargetRcsModel& rcs,
                     bool per_element)
    : radar_(radar), sources_{{&trajectory, &rcs}}, array_(radar), per_element_(per_element) {}

EchoModel::EchoModel(const RadarParameters& radar, const std::vector<SceneTarget>& targets, bool per_element)
    : radar_(radar), array_(radar), per_element_(per_element) {
  for (const auto& t : targets) sources_.push_back({&t.trajectory, &t.rcs});
  if (sources_.empty()) throw Error("EchoModel: a scene without a target");
  if (sources_.size() > 1 && !per_element_)
    throw Error("EchoModel: factorised synthesis steers toward one target; " + std::to_string(sources_.size()) +
                " targets need per-element synthesis");
}

int EchoModel::scatterers_of(const TargetRcsModel& rcs) {
  return static_cast<int>(rcs.scatterers().size()) + (rcs.has_specular() ? 1 : 0);
}

int EchoModel::scatterers() const {
  int n = 0;
  for (const auto& src : sources_) n += scatterers_of(*src.rcs);
  return n;
}

CpiEcho EchoModel::cpi(const RadarUnit& unit, double t0, double steer_rad) const {
  const int n_ant = radar_.n_ant;
  CpiEcho echo;
  echo.tables = per_element_ ? n_ant : 1;
  echo.pulses = radar_.n_p;
  echo.scatterers = scatterers();
  echo.returns.resize(static_cast<std::size_t>(echo.tables) * echo.pulses * echo.scatterers);
  if (!per_element_) {
    echo.channel_gains.resize(static_cast<std::size_t>(echo.pulses) * radar_.channels);
    echo.element_gains.resize(static_cast<std::size_t>(echo.pulses) * n_ant);
  }

  const auto w_sum = array_.sum_weights(steer_rad);
  const auto w_diff = array_.difference_weights(w_sum);
  const Eigen::Vector3d axis = unit.array_axis();
  // Radar-equation amplitude constant, per element: P_t G_t (G_r/N) lambda^2 / (4 pi)^3.
  const double power_constant = radar_.tx_power_w * radar_.tx_gain * (radar_.rx_gain / n_ant) * radar_.lambda *
                                radar_.lambda / std::pow(4 * kPi, 3);

  for (int p = 0; p < radar_.n_p; ++p) {
    const double t_tx = t0 + p * radar_.pri;
    int first_scatterer = 0;  // of this target in the table
    for (std::size_t j = 0; j < sources_.size(); ++j) {
      const Trajectory& trajectory = *sources_[j].trajectory;
      const TargetRcsModel& rcs = *sources_[j].rcs;
      const auto& body = rcs.scatterers();
      const int own = scatterers_of(rcs);
      // Target at the bounce time of its centre.
      const double r0 = (trajectory.at(t_tx).position - unit.position).norm();
      const auto state = trajectory.at(t_tx + r0 / kSpeedOfLight);
      const Eigen::Matrix3d rot = TargetRcsModel::body_to_world(state.velocity);
      const auto centre = line_of_sight(unit, state.position, state.velocity);

      if (!per_element_) {  // one target (the constructor checks)
        const double u = std::sin(centre.angle_rad);
        const auto a = array_.steering_vector(u);
        const std::complex<double> pattern =
            UniformLinearArray::element_power_pattern(centre.angle_rad) * array_.transmit_factor(w_sum, u);
        for (int e = 0; e < n_ant; ++e)
          echo.element_gains[static_cast<std::size_t>(p) * n_ant + e] = pattern * a[static_cast<std::size_t>(e)];
        echo.channel_gains[static_cast<std::size_t>(p) * radar_.channels] =
            pattern * UniformLinearArray::beam_response(w_sum, a);
        if (radar_.channels > 1)
          echo.channel_gains[static_cast<std::size_t>(p) * radar_.channels + 1] =
              pattern * UniformLinearArray::beam_response(w_diff, a);
      }

      for (int k = 0; k < own; ++k) {
        const int s = first_scatterer + k;
        const bool specular = k == static_cast<int>(body.size());
        const Eigen::Vector3d offset = specular ? Eigen::Vector3d::Zero() : body[static_cast<std::size_t>(k)].offset;
        const Eigen::Vector3d q = state.position + rot * offset;
        const Eigen::Vector3d to_target = q - unit.position;
        const double r_tx = to_target.norm();
        const Eigen::Vector3d l = to_target / r_tx;
        double sigma_amp;
        if (specular) {
          const Eigen::Vector3d los_body = rot.transpose() * (-l);  // target-to-radar in the body frame
          sigma_amp = std::sqrt(rcs.specular_rcs(TargetRcsModel::off_broadside(los_body)));
        } else {
          sigma_amp = body[static_cast<std::size_t>(k)].amplitude;
        }
        const double sin_angle = std::clamp(l.dot(axis), -1.0, 1.0);
        const double angle = std::asin(sin_angle);
        const double closing = l.dot(state.velocity);  // range rate of the scatterer

        for (int e = 0; e < echo.tables; ++e) {
          ScattererReturn& ret = echo.returns[(static_cast<std::size_t>(e) * echo.pulses + p) * echo.scatterers + s];
          double r_rx = r_tx;
          if (per_element_) r_rx = (q - (unit.position + array_.position(e) * axis)).norm();
          ret.delay_s = (r_tx + r_rx) / kSpeedOfLight;
          ret.doppler_hz = -2.0 * closing / radar_.lambda;
          const double magnitude = std::sqrt(power_constant) * sigma_amp / (r_tx * r_rx);
          if (per_element_)
            ret.amplitude = magnitude * UniformLinearArray::element_power_pattern(angle) *
                            array_.transmit_factor(w_sum, sin_angle);
          else
            ret.amplitude = magnitude;
        }
      }
      first_scatterer += own;
    }
  }
  return echo;
}

}  // namespace semta::sim
