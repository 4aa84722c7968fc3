#include "sim/detection_simulator.hpp"

#include <algorithm>
#include <cmath>

#include "core/constants.hpp"

namespace semta::sim {
namespace {

// The most false measurements drawn in one frame: the Poisson inversion
// stops here (rates are O(0.1) per frame; P(N > 64) is nil for them).
constexpr int kMaxFalsePerFrame = 64;

int poisson(double rate, double u) {
  // Inversion of the CDF: the smallest n with P(N <= n) >= u.
  double p = std::exp(-rate), cdf = p;
  int n = 0;
  while (u > cdf && n < kMaxFalsePerFrame) {
    ++n;
    p *= rate / n;
    cdf += p;
  }
  return n;
}

}  // namespace

EffectiveSnr::EffectiveSnr(const RadarParameters& radar, const Trajectory& trajectory, const TargetRcsModel& rcs,
                           double ave_rcs_m2)
    : radar_(radar), trajectory_(trajectory), rcs_(rcs), array_(radar), ave_rcs_m2_(ave_rcs_m2) {}

double EffectiveSnr::beam_gain_db(double angle, double steer) const {
  const double u = std::sin(angle);
  const auto w = array_.sum_weights(steer);
  const auto a = array_.steering_vector(u);
  const double n = array_.elements();
  const double amplitude = UniformLinearArray::element_power_pattern(angle) *
                           std::abs(array_.transmit_factor(w, u)) * std::abs(UniformLinearArray::beam_response(w, a)) /
                           n;
  return 20.0 * std::log10(std::max(amplitude, 1e-30));
}

double EffectiveSnr::operator()(const RadarUnit& unit, const TruthRow& truth, double steer) const {
  const auto s = trajectory_.at(truth.time_s);
  const Eigen::Vector3d to_radar = (unit.position - s.position).normalized();
  const Eigen::Vector3d los_body = TargetRcsModel::body_to_world(s.velocity).transpose() * to_radar;
  const double sigma = rcs_.rcs(radar_.f_c, los_body);
  return truth.snr_db + 10.0 * std::log10(std::max(sigma, 1e-30) / ave_rcs_m2_) + beam_gain_db(truth.angle_rad, steer);
}

DetectionSimulator::DetectionSimulator(const RadarParameters& radar, EffectiveSnr snr, DetectionCurves curves,
                                       VarianceModel variance, std::optional<RangeOffsetCurve> raw_offset,
                                       bool range_off, PhiloxKey key)
    : radar_(radar),
      snr_(std::move(snr)),
      curves_(std::move(curves)),
      variance_(std::move(variance)),
      raw_offset_(std::move(raw_offset)),
      range_off_(range_off),
      key_(key) {}

measure::Measurement DetectionSimulator::finish(measure::Measurement m, double snr_db, double steer,
                                                bool monopulse) const {
  m.snr_db = snr_db;
  m.range_var_m2 = variance_.range_var(snr_db);
  m.range_glint_var_m2 = std::min(variance_.range_glint_var(), m.range_var_m2);  // as measure/estimator.cpp
  m.radial_velocity_var = variance_.velocity_var(snr_db);
  m.angle_valid = monopulse;
  m.angle_var_rad2 = monopulse ? variance_.angle_var(snr_db, steer) : variance_.angle_var_without_monopulse();
  if (!monopulse) m.angle_rad = steer;
  return m;
}

std::vector<measure::Measurement> DetectionSimulator::frame(const RadarUnit& unit, const TruthRow& truth,
                                                            const FrameDraw& draw) const {
  const TargetInFrame only{&truth, &snr_, draw.range_glint_m};
  return frame(unit, std::span<const TargetInFrame>(&only, 1), draw);
}

std::optional<measure::Measurement> DetectionSimulator::target_draw(const RadarUnit& unit, const TruthRow& truth,
                                                                    double s_e, const PhiloxBlock& b0,
                                                                    const PhiloxBlock& b1, const FrameDraw& draw,
                                                                    double range_glint_m) const {
  const auto i = draw.integration;
  const bool monopulse = draw.monopulse && radar_.n_ant >= 2;
  const double n_p = radar_.n_p;
  const double v_max = 0.5 * n_p * radar_.velocity_bin_mps;  // the Doppler axis spans (-v_max, v_max]
  const double coupling = kSpeedOfLight / (radar_.lambda * radar_.chirp_rate);  // range shift per m/s (estimator.cpp)
  const double gate_lo = radar_.range_of_bin(radar_.range_gate_first);
  const double gate_hi = radar_.range_of_bin(radar_.range_gate_last);
  const double noise_db = curves_.false_rate(i).noise_db;  // power_db - snr_db of the power cube
  const bool in_gate = truth.range_m >= gate_lo && truth.range_m <= gate_hi;
  if (!(in_gate && uniform_open01(b0[0]) < curves_.pd(i, s_e))) return std::nullopt;
  const auto n_rv = normal_pair(b0[2], b0[3]);
  const auto n_as = normal_pair(b1[0], b1[1]);
  const double s_m = s_e + curves_.snr_gain_db(i, s_e) + curves_.snr_spread_db(i, s_e) * n_as[1];
  measure::Measurement m;
  m.unit = unit.index;
  m.frame = truth.frame;
  m.time_s = truth.time_s;
  m.cells = std::max(1, static_cast<int>(std::lround(curves_.cells(i, s_e))));
  double v = truth.radial_velocity_mps + std::sqrt(variance_.velocity_var(s_m)) * n_rv[1];
  v = v_max - std::fmod(v_max - v, 2 * v_max);  // wrap into (-v_max, v_max]
  if (v <= -v_max) v += 2 * v_max;
  const double bias = raw_offset_ ? raw_offset_->offset_m(truth.range_m) : 0.0;
  const double white_var = std::max(variance_.range_var(s_m) - variance_.range_glint_var(), 0.0);
  double apparent = truth.range_m + bias + range_glint_m + std::sqrt(white_var) * n_rv[0] + coupling * v;
  if (m.cells == 1) {  // the centroid of one cell is the cell
    apparent = radar_.range_of_bin(std::round(apparent / radar_.range_bin_m));
    v = std::round(v / radar_.velocity_bin_mps) * radar_.velocity_bin_mps;
  }
  m.radial_velocity_mps = v;
  m.range_m = apparent - coupling * v;
  if (range_off_ && raw_offset_) m.range_m = raw_offset_->corrected_range_m(m.range_m);
  const double offset_bw =
      radar_.beamwidth_rad > 0 ? std::abs(truth.angle_rad - draw.steer_rad) / radar_.beamwidth_rad : 0.0;
  m.angle_rad = truth.angle_rad + curves_.angle_integration_factor(i) * curves_.angle_std_factor(offset_bw) *
                                      std::sqrt(variance_.angle_var(s_m, draw.steer_rad)) * n_as[0];
  m.power_db = s_m + noise_db;
  return finish(m, s_m, draw.steer_rad, monopulse);
}

std::vector<measure::Measurement> DetectionSimulator::frame(const RadarUnit& unit,
                                                            std::span<const TargetInFrame> targets,
                                                            const FrameDraw& draw) const {
  std::vector<measure::Measurement> out;
  const auto epoch = static_cast<std::uint32_t>(targets.front().truth->frame);
  const auto unit_id = static_cast<std::uint32_t>(unit.index);
  auto block = [&](std::uint32_t index) { return philox_draw(key_, index, epoch, unit_id, RngStream::kDetectionDraws); };
  const auto b0 = block(0);
  const auto i = draw.integration;
  const bool monopulse = draw.monopulse && radar_.n_ant >= 2;
  const double n_p = radar_.n_p;
  const double coupling = kSpeedOfLight / (radar_.lambda * radar_.chirp_rate);  // range shift per m/s (estimator.cpp)
  const double noise_db = curves_.false_rate(i).noise_db;  // power_db - snr_db of the power cube

  // The targets: those in one resolution cell (within a range bin and a
  // Doppler bin of the cell's first target) merge into one return whose SNR
  // is the sum of their powers and whose range, velocity and angle are their
  // power-weighted means (a monopulse angle between them), as the chain's
  // centroid and monopulse estimator see two unresolved scatterers.
  struct Cell {
    std::vector<std::size_t> members;
    double power = 0;  // sum of 10^(S_e/10)
  };
  std::vector<Cell> cells;
  std::vector<double> s_e(targets.size());
  for (std::size_t k = 0; k < targets.size(); ++k) {
    const auto& t = *targets[k].truth;
    s_e[k] = (*targets[k].snr)(unit, t, draw.steer_rad);
    auto same_cell = [&](const Cell& c) {
      const auto& lead = *targets[c.members.front()].truth;
      return std::abs(t.range_m - lead.range_m) < radar_.range_bin_m &&
             std::abs(t.radial_velocity_mps - lead.radial_velocity_mps) < radar_.velocity_bin_mps;
    };
    auto it = std::find_if(cells.begin(), cells.end(), same_cell);
    if (it == cells.end()) cells.push_back({{k}, 0.0}), it = cells.end() - 1;
    else it->members.push_back(k);
    it->power += std::pow(10.0, s_e[k] / 10.0);
  }
  for (const auto& c : cells) {
    const std::size_t lead = c.members.front();
    // Target 0 draws from blocks 0 and 1 (a one-target scene's draws); target k >= 1 from its own pair.
    const auto first_block = lead == 0 ? 0u : kMoreTargetsBlock + 2u * static_cast<std::uint32_t>(lead - 1);
    const auto d0 = block(first_block), d1 = block(first_block + 1);
    if (c.members.size() == 1) {
      if (auto m = target_draw(unit, *targets[lead].truth, s_e[lead], d0, d1, draw, targets[lead].range_glint_m))
        out.push_back(*m);
      continue;
    }
    TruthRow merged = *targets[lead].truth;
    double range = 0, velocity = 0, angle = 0, glint = 0;
    for (std::size_t k : c.members) {
      const double w = std::pow(10.0, s_e[k] / 10.0) / c.power;
      range += w * targets[k].truth->range_m;
      velocity += w * targets[k].truth->radial_velocity_mps;
      angle += w * targets[k].truth->angle_rad;
      glint += w * targets[k].range_glint_m;
    }
    merged.range_m = range;
    merged.radial_velocity_mps = velocity;
    merged.angle_rad = angle;
    if (auto m = target_draw(unit, merged, 10.0 * std::log10(c.power), d0, d1, draw, glint)) out.push_back(*m);
  }

  // False measurements.
  const auto& fr = curves_.false_rate(i);
  // The integration's mean rate: the per-SNR column of detection.csv holds a
  // few dozen events over 80 bins (too sparse to follow bin by bin; with it
  // the default scene's false rate came out 3-5x the waveform run's, with the
  // mean rate 1.6-2.6x).
  const int n_false = poisson(fr.per_frame, uniform_open01(b0[1]));
  const int first_bin = radar_.range_gate_first, bins = radar_.range_gate_last - radar_.range_gate_first + 1;
  for (int k = 0; k < n_false; ++k) {
    const auto b = block(2 + static_cast<std::uint32_t>(k));
    measure::Measurement m;
    m.unit = unit.index;
    m.frame = targets.front().truth->frame;
    m.time_s = targets.front().truth->time_s;
    m.cells = 1;
    const int r_bin = first_bin + std::min(bins - 1, static_cast<int>(uniform_open01(b[0]) * bins));
    const int d_bin = std::min(radar_.n_p - 1, static_cast<int>(uniform_open01(b[1]) * n_p));
    m.radial_velocity_mps = radar_.velocity_of_bin(d_bin);
    m.range_m = radar_.range_of_bin(r_bin) - coupling * m.radial_velocity_mps;
    if (range_off_ && raw_offset_) m.range_m = raw_offset_->corrected_range_m(m.range_m);
    m.angle_rad = draw.steer_rad + (uniform_open01(b[2]) - 0.5) * radar_.beamwidth_rad;
    m.power_db = fr.snr_db + noise_db;
    out.push_back(finish(m, fr.snr_db, draw.steer_rad, monopulse));
  }
  return out;
}

}  // namespace semta::sim
