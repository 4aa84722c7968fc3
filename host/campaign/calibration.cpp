#include "campaign/calibration.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <ctime>
#include <optional>
#include <sstream>

#include "campaign/monopulse_fit.hpp"
#include "core/constants.hpp"
#include "core/errors.hpp"
#include "core/hash.hpp"
#include "core/timing.hpp"
#include "engine/plan.hpp"
#include "engine/session.hpp"
#include "metrics/unit_errors.hpp"
#include "scenario/writer.hpp"
#include "sim/detection_curves.hpp"
#include "sim/curve_validity.hpp"
#include "sim/detection_simulator.hpp"
#include "sim/monopulse_slope.hpp"
#include "sim/rcs_model.hpp"
#include "sim/trajectory.hpp"

namespace semta::campaign {
namespace {

constexpr int kMinFramesPerBin = 8;        // detection.csv rows
constexpr int kMinDetectionsPerBin = 5;    // measured_snr.csv rows
constexpr int kMinVarianceSamples = 30;    // measured_variance.csv bins (as the former scripts/calibrate_curves.py had)
constexpr int kMinOffsetSamples = 30;      // range_offset.csv and angle_offset.csv bins
constexpr double kAngleOffsetBin = 0.05;   // beamwidths
constexpr double kMonopulseMinSnrDb = 15;  // monopulse.csv: measurements above it (the ratio's noise is small)
constexpr double kMonopulseFitSpan = 0.5;  // beamwidths each side of the axis: the slope fit's region
constexpr int kMinMonopulseSamples = 100;  // for the fit

std::string curve_number(double v, int digits = 6) {
  std::ostringstream os;
  os.precision(digits);
  os << v;
  return os.str();
}

// 95% Wilson score interval half-width of k successes in n (Wilson 1927).
double wilson_half_width(int k, int n) {
  if (n <= 0) return 0.5;
  const double z = 1.959963984540054, p = static_cast<double>(k) / n, z2 = z * z;
  return z / (1 + z2 / n) * std::sqrt(p * (1 - p) / n + z2 / (4.0 * n * n));
}

double crb_std_res(double snr_db) { return std::sqrt(12.0 / (8.0 * kPi * kPi * std::pow(10.0, snr_db / 10.0))); }

struct BinMoments {
  int n = 0;
  double sum = 0, sum2 = 0;
  void add(double x) { ++n, sum += x, sum2 += x * x; }
  double mean() const { return n ? sum / n : 0; }
  double var() const { return n > 1 ? std::max(0.0, (sum2 - sum * sum / n) / (n - 1)) : 0; }
};

struct DetectionBin {
  int frames = 0, detected = 0, false_count = 0;
  BinMoments gain, cells;
};

struct Samples {
  std::map<int, DetectionBin> detection[2];  // key: floor(effective SNR dB)
  int frames[2] = {0, 0}, false_count[2] = {0, 0};
  BinMoments false_snr[2], noise_db[2];
  std::map<int, BinMoments> range_res, doppler_res, sine_res;  // key: 2 dB bin of the measured SNR (beam on target)
  std::map<int, BinMoments> sine_res_by[2];                     // the same per integration (angle_integration.csv)
  std::map<int, BinMoments> range_offset;                       // key: 500 m bin of the true range (beam on target)
  std::map<int, BinMoments> angle_ratio;                        // key: steering offset bin; du^2 / predicted var
  // Monopulse response, every steering: q = sin(angle estimate) - u_0 against x = sin(truth) - u_0,
  // u_0 the quantised beams' null (the estimator's axis). Sums of the odd cubic fit q = k x + k3 x^3
  // over |offset| <= kMonopulseFitSpan, and the signed angle error per offset bin.
  MonopulseSlopeFit mono_fit;
  std::map<int, BinMoments> mono_bias;  // key: signed offset bin (kAngleOffsetBin beamwidths); angle error, rad
  std::size_t on_target = 0;
};

double wrap(double dv, double span) {
  double w = std::fmod(dv + 0.5 * span, span);
  if (w < 0) w += span;
  return w - 0.5 * span;
}

void add_trial(Samples& s, const Point& point, const engine::RunReport& report) {
  const auto& res = report.result;
  const auto& scene = res.scene;
  const auto& radar = res.radar;
  const sim::Trajectory trajectory(scene.trajectory);
  const sim::TargetRcsModel rcs(scene.rcs, engine::philox_key(scene.simulation));
  const sim::EffectiveSnr effective(radar, trajectory, rcs, db_to_power(scene.rcs.ave_rcs_dbsm));
  const sim::VarianceModel predicted(radar, sim::ErrorCurves::crb());  // the angle-offset ratio's reference
  const bool beam_on_target = point.fidelity == "beam_on_target";
  const double v_span = radar.n_p * radar.velocity_bin_mps;
  const double velocity_res = radar.velocity_resolution_mps;
  const double range_res = radar.range_resolution_m;
  const double sine_res = radar.sine_resolution;
  const sim::UniformLinearArray array(radar);
  for (const auto& u : res.units) {
    std::size_t m = 0;
    for (std::size_t f = 0; f < u.frames.size(); ++f) {
      const auto& rec = u.frames[f];
      const auto& truth = u.truth[f];
      std::size_t first = m;
      while (m < u.measurements.size() && u.measurements[m].frame == static_cast<int>(f)) ++m;
      if (rec.integration == engine::FrameIntegration::skipped) continue;
      const int i = rec.integration == engine::FrameIntegration::incoherent ? 1 : 0;
      const double s_e = effective(u.unit, truth, rec.steer_angle_rad);
      const measure::Measurement* best = nullptr;
      double best_d = 0;
      int off = 0;
      for (std::size_t k = first; k < m; ++k) {
        const auto& x = u.measurements[k];
        const double dr = x.range_m - truth.range_m;
        const double dv = wrap(x.radial_velocity_mps - truth.radial_velocity_mps, v_span);
        const bool on = std::abs(dr) <= metrics::kMeasurementRangeBins * radar.range_bin_m &&
                        std::abs(dv) <= metrics::kMeasurementDopplerBins * radar.velocity_bin_mps;
        s.noise_db[i].add(x.power_db - x.snr_db);
        if (!on) {
          ++off;
          s.false_snr[i].add(x.snr_db);
          continue;
        }
        const double d = std::abs(dr) / radar.range_bin_m + std::abs(dv) / radar.velocity_bin_mps;
        if (!best || d < best_d) best = &x, best_d = d;
      }
      // A second on-target measurement of the same frame (a split cluster)
      // counts as neither: no_simulation draws one per detection.
      ++s.frames[i];
      s.false_count[i] += off;
      auto& bin = s.detection[i][static_cast<int>(std::floor(s_e))];
      ++bin.frames;
      bin.false_count += off;
      if (!best) continue;
      ++bin.detected;
      ++s.on_target;
      bin.gain.add(best->snr_db - s_e);
      bin.cells.add(best->cells);
      const double dr = best->range_m - truth.range_m;
      const double dv = wrap(best->radial_velocity_mps - truth.radial_velocity_mps, v_span);
      if (beam_on_target && best->angle_valid) {
        const int b = static_cast<int>(std::floor(best->snr_db / 2)) * 2 + 1;
        s.range_res[b].add(dr / range_res);
        s.doppler_res[b].add(dv / velocity_res);
        s.sine_res[b].add((std::sin(best->angle_rad) - std::sin(truth.angle_rad)) / sine_res);
        s.sine_res_by[i][b].add((std::sin(best->angle_rad) - std::sin(truth.angle_rad)) / sine_res);
        s.range_offset[static_cast<int>(std::floor(truth.range_m / 500)) * 500 + 250].add(dr);
      }
      if (best->angle_valid && radar.beamwidth_rad > 0) {
        const double offset = std::abs(truth.angle_rad - rec.steer_angle_rad) / radar.beamwidth_rad;
        const double da = best->angle_rad - truth.angle_rad;
        const double var = predicted.angle_var(best->snr_db, rec.steer_angle_rad);
        s.angle_ratio[static_cast<int>(std::floor(offset / kAngleOffsetBin))].add(da * da / var);
      }
      if (best->angle_valid && radar.beamwidth_rad > 0 && best->snr_db >= kMonopulseMinSnrDb) {
        const double u0 = array.monopulse_axis_sin(rec.steer_angle_rad);
        const double signed_offset = (truth.angle_rad - std::asin(std::clamp(u0, -1.0, 1.0))) / radar.beamwidth_rad;
        s.mono_bias[static_cast<int>(std::floor(signed_offset / kAngleOffsetBin))].add(best->angle_rad -
                                                                                        truth.angle_rad);
        if (std::abs(signed_offset) <= kMonopulseFitSpan) {
          s.mono_fit.add(std::sin(truth.angle_rad) - u0, std::sin(best->angle_rad) - u0);
        }
      }
    }
  }
}

// Least squares of var = a^2 crb^2 + floor^2 over the bins (weights n / var^2), as
// the former scripts/calibrate_curves.py did: a from 0.2 to sqrt(20), floor^2 >= 0.
std::pair<double, double> fit(const std::vector<std::tuple<double, double, int>>& bins) {
  double best_cost = -1, best_a2 = 1, best_f2 = 0;
  for (int k = 4; k <= 2000; ++k) {
    const double a2 = k * 0.01;
    double num_ = 0, den = 0;
    for (const auto& [snr, var, n] : bins) {
      const double w = n / (var * var);
      num_ += w * (var - a2 * crb_std_res(snr) * crb_std_res(snr));
      den += w;
    }
    const double f2 = std::max(num_ / den, 0.0);
    double cost = 0;
    for (const auto& [snr, var, n] : bins) {
      const double r = var - a2 * crb_std_res(snr) * crb_std_res(snr) - f2;
      cost += n / (var * var) * r * r;
    }
    if (best_cost < 0 || cost < best_cost) best_cost = cost, best_a2 = a2, best_f2 = f2;
  }
  return {std::sqrt(best_a2), std::sqrt(best_f2)};
}

// The seed of a calibration point's trials: the request's seed plus the point's index.
std::uint32_t point_seed(std::uint32_t seed, int point_index) { return seed + static_cast<std::uint32_t>(point_index); }

bool radar_monopulse(const scenario::Scene& scene) { return scene.radar.n_ant >= 2; }

std::string today() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%d", &tm);
  return buf;
}

// What the samples cover, with the rows' own thresholds: the effective SNR where both integrations
// have a detection.csv row (>= kMinFramesPerBin frames) and a measured_snr.csv row
// (>= kMinDetectionsPerBin detections), the true range of the range_offset.csv bins and the
// steering offset of the angle_offset.csv bins (>= kMinOffsetSamples each).
sim::CurveValidity measured_validity(const Samples& s) {
  sim::CurveValidity v;
  bool any[2] = {false, false};
  double lo[2] = {0, 0}, hi[2] = {0, 0};
  for (int i = 0; i < 2; ++i)
    for (const auto& [k, b] : s.detection[i])
      if (b.frames >= kMinFramesPerBin && b.gain.n >= kMinDetectionsPerBin) {
        if (!any[i]) lo[i] = k;
        hi[i] = k + 1.0;
        any[i] = true;
      }
  v.snr_db = {std::max(lo[0], lo[1]), std::min(hi[0], hi[1])};
  if (v.snr_db.lo > v.snr_db.hi) v.snr_db.hi = v.snr_db.lo;
  bool range = false;
  for (const auto& [k, m] : s.range_offset)
    if (m.n >= kMinOffsetSamples) {
      if (!range) v.range_m.lo = k - 250.0;
      v.range_m.hi = k + 250.0;
      range = true;
    }
  bool offset = false;
  for (const auto& [k, m] : s.angle_ratio)
    if (m.n >= kMinOffsetSamples) {
      if (!offset) v.steering_offset_beamwidths.lo = k * kAngleOffsetBin;
      v.steering_offset_beamwidths.hi = (k + 1) * kAngleOffsetBin;
      offset = true;
    }
  if (any[0]) v.integrations.push_back("search M-of-N");
  if (any[1]) v.integrations.push_back("track incoherent");
  return v;
}

}  // namespace

Campaign calibration_campaign(const CalibrationRequest& r) {
  Campaign c;
  c.name = "calibrate";
  c.scene = r.scene;
  c.overrides = r.overrides;
  for (const char* o : {"multi.num_receivers=1", "radar.range_off=false", "simulation.no_simulation=false",
                        "simulation.fast_simulation=false", "simulation.save_mat=false", "simulation.save_figs=false"})
    c.overrides.emplace_back(o);
  c.overrides.push_back("multi.simulation_time=" + curve_number(r.seconds, 17));
  SweepAxis ranges{"multi.dist_from_center", {}};
  for (double d : r.ranges_m) ranges.values.push_back(curve_number(d, 17));
  c.sweep.push_back(ranges);
  c.sweep.push_back({"radar.int_type", {"\"binary\"", "\"incoherent\""}});
  c.fidelity = {{"beam_on_target", {"simulation.steering=truth"}},
                {"beam_fixed", {"simulation.steering=fixed", "simulation.steer_angle=0.0"}},
                {"beam_tracker", {"simulation.steering=tracker"}}};
  c.trials = r.trials;
  c.seed = r.seed;
  c.fft = "fftw";  // a CPU device's choice (cl/fft/backend_choice.hpp); the curves do not depend on it
  return c;
}

std::map<std::string, std::string> calibrate(const CalibrationRequest& r, const std::atomic<bool>* interrupted,
                                             const std::function<void(const RunProgress&)>& progress) {
  const Campaign c = calibration_campaign(r);
  const auto points = campaign_points(c);
  const auto scenes = validate_points(c, points);
  const auto identity = sim::RadarIdentity::of(scenes.front());
  Samples s;
  // Each point with its own seed (r.seed + point index): with one campaign seed, trial t has the same
  // receiver noise at every point (common random numbers, what a comparison of points wants), so one
  // noise alarm of trial 0 came back at all 8 ranges and 3 steerings of the track integration: the
  // first calibration counted 24 false measurements from one noise realisation (rate 1/234 per frame,
  // twice the default scene's). Independent points make every curve's samples independent.
  RunProgress total;
  total.total = static_cast<long long>(points.size()) * c.trials;
  const Stopwatch watch;
  const auto tick = [&] {
    ++total.done, ++total.ran;
    total.elapsed_s = watch.seconds();
    if (progress) progress(total);
  };
  if (r.batch <= 1) {
    for (const auto& point : points) {
      Campaign cp = c;
      cp.seed = point_seed(r.seed, point.index);
      visit_campaign_trials(
          cp, {point}, [&](const Point& p, int, const engine::RunReport& report) { add_trial(s, p, report); },
          interrupted, [&](const RunProgress&) { tick(); });
    }
  } else {
    // One batch per shape: the points of one (int_type, steering) differ in range and seed only.
    // Their reports are kept and added in point order, so the sums are those of the serial loop.
    engine::Session session(c.device, std::optional<std::string>(c.fft));
    engine::RunOptions options;
    options.device = c.device;
    options.interrupted = interrupted;
    std::map<std::string, std::vector<std::size_t>> shapes;  // fidelity + int_type (sweep axis 1) -> points
    for (std::size_t k = 0; k < points.size(); ++k) shapes[points[k].fidelity + " " + points[k].sweep_values.at(1)].push_back(k);
    std::vector<std::optional<engine::RunReport>> reports(points.size() * static_cast<std::size_t>(c.trials));
    for (const auto& [key, group] : shapes) {
      std::vector<scenario::Scene> scenes;
      std::vector<std::size_t> slot_of;
      for (const std::size_t k : group) {
        Campaign cp = c;
        cp.seed = point_seed(r.seed, points[k].index);
        for (int t = 0; t < c.trials; ++t) {
          scenes.push_back(trial_scene(cp, points[k], t));
          slot_of.push_back(k * static_cast<std::size_t>(c.trials) + static_cast<std::size_t>(t));
        }
      }
      session.run_batch(scenes, r.batch, options, [&](std::size_t i, engine::RunReport&& report) {
        reports[slot_of[i]] = std::move(report);
        tick();
      });
      if (interrupted && interrupted->load())
        throw Interrupted("semta calibrate: interrupted after " + std::to_string(total.done) + " of " +
                          std::to_string(total.total) + " trials");
    }
    for (std::size_t k = 0; k < reports.size(); ++k)
      add_trial(s, points[k / static_cast<std::size_t>(c.trials)], *reports[k]);
  }

  // Provenance, shared by every file.
  std::string ranges;
  for (double d : r.ranges_m) ranges += (ranges.empty() ? "" : ", ") + curve_number(d);
  const std::string scene_text = scenario::write_scene_toml(scenes.front(), "");
  std::string prov = "# Made by: " + r.command + "  (" + today() + ")\n" +
                     "# Campaign (semta calibrate, through the campaign runner): scene " + scenes.front().source +
                     " (scene_hash " + hex64(fnv1a64(scene_text)) + "), one unit at dist_from_center in " + ranges +
                     " m, int_type binary and incoherent, steering truth / fixed at 0 deg / tracker; " +
                     std::to_string(r.trials) + " trial(s) per point, seed " + std::to_string(r.seed) +
                     " + point index (each point its own noise), " +
                     curve_number(r.seconds) + " s each; " + std::to_string(s.frames[0] + s.frames[1]) + " frames, " +
                     std::to_string(s.on_target) + " on-target measurements.\n" + identity.header() +
                     "# validity: what the samples cover (snr_db: effective SNR where both integrations have detection.csv and\n"
                     "# measured_snr.csv rows; range_m: range_offset.csv's bins; steering offset: angle_offset.csv's bins)\n" +
                     measured_validity(s).header();
  std::map<std::string, std::string> files;

  {
    std::string t = "# Detection probability against the effective SNR (sim/detection_simulator.hpp), per frame:\n"
                    "# integration 0 = search (binary M-of-N), 1 = track (incoherent); 1 dB bins (snr_db: centre) with >= " +
                    std::to_string(kMinFramesPerBin) + " frames; pd_ci95: 95% Wilson half-width;\n"
                    "# false_per_frame: off-target measurements per frame at that SNR (noise alarms and the target's own\n"
                    "# sidelobes and split clusters beyond the on-target window), its 95% half-width 1.96 sqrt(count) / frames.\n" +
                    prov + "integration,snr_db,pd,pd_ci95,frames,false_per_frame,false_per_frame_ci95\n";
    for (int i = 0; i < 2; ++i) {
      int rows = 0;
      for (const auto& [k, b] : s.detection[i])
        if (b.frames >= kMinFramesPerBin) {
          t += std::to_string(i) + "," + curve_number(k + 0.5) + "," + curve_number(static_cast<double>(b.detected) / b.frames) + "," +
               curve_number(wilson_half_width(b.detected, b.frames), 4) + "," + std::to_string(b.frames) + "," +
               curve_number(static_cast<double>(b.false_count) / b.frames) + "," +
               curve_number(1.96 * std::sqrt(static_cast<double>(b.false_count)) / b.frames, 4) + "\n";
          ++rows;
        }
      if (rows == 0) throw InputError("semta calibrate: no SNR bin of integration " + std::to_string(i) + " has " +
                                      std::to_string(kMinFramesPerBin) + " frames; run longer (--seconds, --trials)");
    }
    files["detection.csv"] = t;
  }
  {
    std::string t = "# SNR of the detected measurement minus the effective SNR (gain_db: mean, spread_db: std), and the\n"
                    "# mean cells of its cluster, per 1 dB bin of effective SNR with >= " +
                    std::to_string(kMinDetectionsPerBin) +
                    " detections; confidence of gain_db: spread_db / sqrt(detections).\n" + prov +
                    "integration,snr_db,gain_db,spread_db,cells,detections\n";
    for (int i = 0; i < 2; ++i) {
      int rows = 0;
      for (const auto& [k, b] : s.detection[i])
        if (b.gain.n >= kMinDetectionsPerBin) {
          t += std::to_string(i) + "," + curve_number(k + 0.5) + "," + curve_number(b.gain.mean()) + "," + curve_number(std::sqrt(b.gain.var())) +
               "," + curve_number(std::max(1.0, b.cells.mean())) + "," + std::to_string(b.gain.n) + "\n";
          ++rows;
        }
      if (rows == 0) throw InputError("semta calibrate: integration " + std::to_string(i) +
                                      " detected nothing; run longer or closer (--seconds, --ranges)");
    }
    files["measured_snr.csv"] = t;
  }
  {
    std::string t = "# Off-target measurements per frame (per_frame_ci95: 1.96 sqrt(count) / frames, Poisson), their mean\n"
                    "# SNR, and the power cube's noise level (mean power_db - snr_db of every measurement).\n" + prov +
                    "integration,per_frame,per_frame_ci95,frames,snr_db,noise_db\n";
    for (int i = 0; i < 2; ++i) {
      const double n = std::max(1, s.frames[i]);
      t += std::to_string(i) + "," + curve_number(s.false_count[i] / n) + "," + curve_number(1.96 * std::sqrt(s.false_count[i]) / n, 4) +
           "," + std::to_string(s.frames[i]) + "," + curve_number(s.false_snr[i].n ? s.false_snr[i].mean() : 0.0) + "," +
           curve_number(s.noise_db[i].mean()) + "\n";
    }
    files["false_measurements.csv"] = t;
  }
  {
    std::string t = "# Angle error against the steering offset |angle - steer| / beamwidth: std_ratio = rms(angle error) /\n"
                    "# the variance model's std (Cramer-Rao curves at the measurement's SNR), bins of " +
                    curve_number(kAngleOffsetBin) + " beamwidth with >= " + std::to_string(kMinOffsetSamples) +
                    " samples; std_ratio_ci95 ~ 1.96 std_ratio / sqrt(2 samples).\n" + prov +
                    "offset_beamwidths,std_ratio,std_ratio_ci95,samples\n";
    for (const auto& [k, m] : s.angle_ratio)
      if (m.n >= kMinOffsetSamples) {
        const double ratio = std::sqrt(m.mean());
        t += curve_number((k + 0.5) * kAngleOffsetBin) + "," + curve_number(ratio) + "," + curve_number(1.96 * ratio / std::sqrt(2.0 * m.n), 4) +
             "," + std::to_string(m.n) + "\n";
      }
    files["angle_offset.csv"] = t;
  }
  {
    // The measured inverse slope (campaign/monopulse_fit.hpp): what radar.mono_coeff should be.
    const auto& f = s.mono_fit;
    if (radar_monopulse(scenes.front()) && f.samples() < kMinMonopulseSamples)
      throw InputError("semta calibrate: " + std::to_string(f.samples()) + " monopulse measurements above " +
                       curve_number(kMonopulseMinSnrDb) + " dB within " + curve_number(kMonopulseFitSpan) + " beamwidth of the axis (" +
                       std::to_string(kMinMonopulseSamples) + " needed for the slope); run longer (--seconds, --trials)");
    std::string fit_line = "# no monopulse (n_ant < 2)\n";
    if (f.samples() >= kMinMonopulseSamples) {
      const auto slope = f.fit();
      const auto& scene = scenes.front();
      const auto params = sim::derive_radar(scene);
      const double used = params.mono_coeff;
      const double derived = sim::array_mono_coeff(params, deg_to_rad(scene.radar.search_sector_deg[0]),
                                                   deg_to_rad(scene.radar.search_sector_deg[1]));
      const double measured = slope.coefficient(used), measured_ci = slope.coefficient_ci95(used);
      fit_line = "# mono_coeff_measured = " + curve_number(measured) + "  (95% +- " + curve_number(measured_ci, 3) +
                 "; odd cubic fit q = k x + k3 x^3 of " + std::to_string(slope.samples) +
                 " measurements: k = " + curve_number(slope.k) + ", k3 = " + curve_number(slope.k3) + ")\n# mono_coeff_derived = " + curve_number(derived) +
                 "  (sim::array_mono_coeff: the quantised beams' slope over the search sector; measured - derived = " +
                 curve_number(100 * (measured - derived) / derived, 3) + "%)\n# mono_coeff_used = " + curve_number(used) +
                 "  (radar.mono_coeff of the runs)\n";
    }
    std::string t = "# Monopulse response (the estimator's angle about the quantised beams' null u_0): the slope fitted\n"
                    "# over |offset| <= " + curve_number(kMonopulseFitSpan) + " beamwidth of measurements above " +
                    curve_number(kMonopulseMinSnrDb) + " dB, q = sin(estimate) - u_0 against x = sin(truth) - u_0,\n"
                    "# gives the inverse slope mono_coeff_measured = mono_coeff_used / k; bias_deg: the mean angle error\n"
                    "# (estimate - truth) per signed offset bin (truth - axis) / beamwidth of " + curve_number(kAngleOffsetBin) +
                    " with >= " + std::to_string(kMinOffsetSamples) + " samples; bias_ci95_deg: 1.96 std / sqrt(samples).\n" +
                    prov + fit_line + "offset_beamwidths,bias_deg,bias_ci95_deg,samples\n";
    for (const auto& [k, m] : s.mono_bias)
      if (m.n >= kMinOffsetSamples)
        t += curve_number((k + 0.5) * kAngleOffsetBin) + "," + curve_number(rad_to_deg(m.mean())) + "," +
             curve_number(rad_to_deg(1.96 * std::sqrt(m.var() / m.n)), 3) + "," + std::to_string(m.n) + "\n";
    files["monopulse.csv"] = t;
  }
  {
    std::string t = "# Measured measurement-error curves: input of semta::sim::ErrorCurves (preferred over crb_variance.csv).\n"
                    "# Columns as crb_variance.csv: std / resolution (range c/2B, Doppler 1/CPI, angle lambda/(N d)) vs snr_db\n"
                    "# (the measurement's peak-cell SNR), from the beam-on-target frames.\n" + prov +
                    "# Fitted per coordinate: std^2 = (a std_crb)^2 + floor^2, std_crb = sqrt(12 / (8 pi^2 SNR)):\n";
    std::vector<std::pair<double, double>> fits;
    std::string bins_text;
    const std::pair<const char*, const std::map<int, BinMoments>*> columns[] = {
        {"range", &s.range_res}, {"doppler", &s.doppler_res}, {"angle", &s.sine_res}};
    for (const auto& [name, table] : columns) {
      std::vector<std::tuple<double, double, int>> bins;
      std::string line = "#   " + std::string(name) + ":";
      for (const auto& [k, m] : *table)
        if (m.n >= kMinVarianceSamples && m.var() > 0) {
          bins.emplace_back(k, m.var(), m.n);
          // 95% interval of a std from n samples: std (1 +- 1.96 / sqrt(2 (n - 1))).
          line += " " + std::to_string(k) + ": " + curve_number(std::sqrt(m.var()), 4) + " +- " +
                  curve_number(1.96 * std::sqrt(m.var()) / std::sqrt(2.0 * (m.n - 1)), 2) + " (" + std::to_string(m.n) + ");";
        }
      if (bins.size() < 2)
        throw InputError(std::string("semta calibrate: fewer than two SNR bins of ") + name +
                         " errors with enough samples; run longer (--seconds, --trials)");
      fits.push_back(fit(bins));
      t += "#   " + std::string(name) + ": a = " + curve_number(fits.back().first, 4) + ", floor = " +
           curve_number(fits.back().second, 4) + " resolution\n";
      bins_text += line + "\n";
    }
    t += "# Measured 2 dB bins (centre dB: std/resolution +- 95% half-width (samples)):\n" + bins_text +
         "snr_db,range_std_res,doppler_std_res,angle_std_res\n";
    for (int snr = -20; snr <= 60; ++snr) {
      t += std::to_string(snr);
      for (const auto& [a, floor] : fits) t += "," + curve_number(std::hypot(a * crb_std_res(snr), floor));
      t += "\n";
    }
    files["measured_variance.csv"] = t;

    // The angle curve pools both integrations (the tracker reads one curve), but their errors differ at
    // one SNR: a search frame's M-of-N cluster is read from other cells than a track frame's
    // incoherent sum. no_simulation draws each integration's angle error as the pooled curve times
    // std_ratio = sqrt(sum_b n_b var_b / sum_b n_b model_b^2) over the integration's 2 dB bins.
    const auto [a, floor] = fits[2];
    std::string r = "# Angle error of each integration relative to measured_variance.csv's angle curve (which pools\n"
                    "# both): std_ratio^2 = sum over the 2 dB bins of measured SNR (>= " +
                    std::to_string(kMinVarianceSamples) + " samples) of samples * variance / sum of samples *\n"
                    "# curve^2, beam-on-target frames; std_ratio_ci95 ~ 1.96 std_ratio / sqrt(2 samples).\n" + prov +
                    "integration,std_ratio,std_ratio_ci95,samples\n";
    for (int i = 0; i < 2; ++i) {
      double measured = 0, model = 0;
      int n = 0;
      for (const auto& [b, m] : s.sine_res_by[i])
        if (m.n >= kMinVarianceSamples) {
          const double curve = std::hypot(a * crb_std_res(b), floor);
          measured += m.n * m.var(), model += m.n * curve * curve, n += m.n;
        }
      if (n == 0)
        throw InputError("semta calibrate: no SNR bin of integration " + std::to_string(i) + " has " +
                         std::to_string(kMinVarianceSamples) + " angle errors; run longer (--seconds, --trials)");
      const double ratio = std::sqrt(measured / model);
      r += std::to_string(i) + "," + curve_number(ratio) + "," + curve_number(1.96 * ratio / std::sqrt(2.0 * n), 4) + "," +
           std::to_string(n) + "\n";
    }
    files["angle_integration.csv"] = r;
  }
  {
    std::string t = "# Range offset curve: mean centroid range error (m) vs true range, applied when radar.range_off = true\n"
                    "# (and added to no_simulation's drawn ranges, as the raw bias). 500 m bins with >= " +
                    std::to_string(kMinOffsetSamples) + " beam-on-target measurements; 95% half-width in the comments.\n" +
                    prov;
    std::string rows;
    for (const auto& [k, m] : s.range_offset)
      if (m.n >= kMinOffsetSamples) {
        t += "#   " + std::to_string(k) + " m: " + curve_number(m.mean(), 4) + " +- " + curve_number(1.96 * std::sqrt(m.var() / m.n), 3) +
             " m (" + std::to_string(m.n) + ")\n";
        rows += std::to_string(k) + "," + curve_number(m.mean(), 5) + "\n";
      }
    if (rows.empty()) throw InputError("semta calibrate: no range bin has enough measurements for range_offset.csv");
    files["range_offset.csv"] = t + "range_m,offset_m\n" + rows;
  }
  return files;
}

}  // namespace semta::campaign
