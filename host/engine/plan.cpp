#include "engine/plan.hpp"
#include "engine/plan_fixed_point.hpp"
#include "engine/plan_no_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <thread>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dsp/device_chain.hpp"
#include "sim/frame_clock.hpp"
#include "sim/geometry.hpp"
#include "sim/monopulse_slope.hpp"
#include "sim/radar_equation.hpp"
#include "sim/trajectory.hpp"

namespace semta::engine {
namespace {

std::string fmt(double v, int precision = 3) {
  std::ostringstream os;
  os.precision(precision);
  os << v;
  return os.str();
}

std::string quoted(std::string_view s) { return "\"" + std::string(s) + "\""; }
template <scenario::SceneChoice E>
std::string quoted(E e) {
  return quoted(scenario::to_string(e));
}

// Phase error across the array of the factorised path: the outermost
// scatterer, (dim/2)/R off the target centre, seen by the outermost element,
// ((N-1)/2) d from the phase centre: 2 pi ((N-1)/2) d (dim/2) / (R lambda).
// Below this bound the per-element synthesis equals one synthesis times the
// steering vector of the target centre to within that phase.
constexpr double kFactorisedPhaseErrorLimitRad = 0.05;

}  // namespace

std::size_t Plan::device_bytes() const {
  std::size_t total = 0;
  for (const auto& b : buffers) total += b.bytes;
  return total;
}

const PlanBuffer* Plan::buffer(const std::string& name) const {
  for (const auto& b : buffers)
    if (b.name == name) return &b;
  return nullptr;
}

const PlanStage* Plan::stage(const std::string& name) const {
  for (const auto& s : stages)
    if (s.name == name) return &s;
  return nullptr;
}

bool Plan::includes(const std::string& name) const {
  const auto* s = stage(name);
  return s && s->included;
}

std::string_view to_string(ChainVariant chain) {
  switch (chain) {
    case ChainVariant::float_chain: return "float";
    case ChainVariant::fixed_point: return "fixed point";
    case ChainVariant::recorded_replay: return "recorded replay";
    case ChainVariant::no_simulation: return "no simulation";
  }
  return "float";
}

ChainVariant chain_variant(const scenario::SimulationSetup& s) {
  if (s.no_simulation) {
    if (s.fixed_point)
      throw ConfigError("[simulation] no_simulation = true and fixed_point = true: the fixed-point chain is a "
                        "signal-level stage that no_simulation leaves out; expected at most one of them");
    return ChainVariant::no_simulation;
  }
  return s.fixed_point ? ChainVariant::fixed_point : ChainVariant::float_chain;
}

namespace {

// ", cfar_type = ..." in the cfar stage's reason; nothing for the default "ca".
std::string cfar_variant_text(const scenario::RadarSetup& r) {
  if (r.cfar_type == CfarType::ca) return "";
  std::string text = ", cfar_type = " + quoted(r.cfar_type);
  if (r.cfar_type == CfarType::os) text += ", cfar_os_rank = " + fmt(r.cfar_os_rank);
  return text;
}

// The GO and OS thresholds are one-CPI forms (dsp/cfar_variant_threshold.hpp)
// and only the float chain has those kernels.
void check_cfar_variant(const scenario::RadarSetup& r, const Plan& p) {
  if (!p.cfar || r.cfar_type == CfarType::ca || p.chain == ChainVariant::no_simulation) return;
  if (p.chain == ChainVariant::fixed_point)
    throw ConfigError("[radar] cfar_type = " + quoted(r.cfar_type) +
                      ": the fixed-point chain has a CA-CFAR only; expected cfar_type = \"ca\" with fixed_point = true");
  if (p.incoherent_integration && r.cpi_per_frame > 1)
    throw ConfigError("[radar] cfar_type = " + quoted(r.cfar_type) + ": its threshold is for one CPI, so it needs "
                      "int_type = \"binary\" (int_type = " + quoted(r.int_type) + " sums " +
                      std::to_string(r.cpi_per_frame) + " CPIs); expected int_type = \"binary\" or cfar_type = \"ca\"");
}

}  // namespace

dsp::ProcessingSetup processing_setup(const scenario::RadarSetup& r) {
  dsp::ProcessingSetup s;
  s.range_window = {r.r_win, r.r_win_sll_db, r.taylor_nbar};
  s.doppler_window = {r.d_win, r.d_win_sll_db, r.taylor_nbar};
  s.cfar_window = {r.num_guard[0], r.num_train[0], r.num_guard[1], r.num_train[1]};
  s.pfa = r.Pfa;
  s.cfar_type = r.cfar_type;
  s.cfar_os_rank = r.cfar_os_rank;
  s.threshold_db = r.thresh_db;
  s.det_m = r.det_m;
  s.mti_order = static_cast<int>(r.mti);  // none 0, two_pulse 1, three_pulse 2: the canceller's order L
  return s;
}

dsp::ChainConfig chain_config(const Plan& p, const sim::RadarParameters& radar) {
  dsp::ChainConfig c;
  c.radar = radar;
  c.processing = p.processing;
  c.tables = p.per_element_synthesis ? radar.n_ant : 1;
  c.scatterers = p.scatterers;
  c.per_element = p.per_element_synthesis;
  c.element_cube = p.element_cube;
  c.cfar = p.cfar;
  c.binary = p.binary_integration;
  c.incoherent = p.incoherent_integration;
  c.precision = p.precision;
  c.sparse_difference = p.sparse_difference;
  c.recorded = p.recorded();
  if (p.fixed_point) c.fixed_point = dsp::make_fixed_point_tables(*p.fixed_point, radar, p.processing);
  return c;
}

std::vector<cl::fft::FftLayout> chain_fft_layouts(const Plan& p, const sim::RadarParameters& radar) {
  return dsp::RangeDopplerProcessor::fft_layouts(dsp::DeviceChain::cube_radar(chain_config(p, radar)), p.precision);
}

Plan make_plan(const scenario::Scene& scene) {
  const auto radar = sim::derive_radar(scene);
  const auto& r = scene.radar;
  const auto& sim_setup = scene.simulation;
  const auto& rcs = scene.rcs;
  Plan p;
  p.chain = chain_variant(sim_setup);
  if (p.chain == ChainVariant::fixed_point) p.fixed_point = fixed_point_config(scene.fixed_point);
  p.processing = processing_setup(r);
  auto stage = [&](std::string name, bool in, std::string reason) {
    p.stages.push_back({std::move(name), in, std::move(reason)});
  };

  const auto targets = scenario::scene_targets(scene);
  const bool many_targets = targets.size() > 1;
  const auto units = sim::make_units(scene.multi);
  const PhiloxKey key = philox_key(sim_setup);
  const sim::FrameClock clock(radar, scene.multi.simulation_time, scene.multi.timing_jitter, key);
  p.frames = clock.frames();

  // Closest approach of each target over every unit and frame, and the
  // frames where every target is below min_SNR (fast_simulation skips those).
  double min_range = std::numeric_limits<double>::infinity();  // of the first target: the synthesis path below
  int below_min_snr = 0;
  std::vector<sim::Trajectory> trajectories;
  for (const auto& target : targets) trajectories.emplace_back(target.trajectory);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto& t_rcs = targets[i].rcs;
    double closest = std::numeric_limits<double>::infinity(), closest_time_s = 0;
    int closest_unit = 0;
    for (const auto& u : units)
      for (int f = 0; f < p.frames; ++f) {
        const double t = clock.measurement_time(u.index, f, false);
        const auto los = sim::line_of_sight(u, trajectories[i].at(t).position);
        if (los.range_m < closest) closest = los.range_m, closest_unit = u.index, closest_time_s = t;
      }
    // The point-target radar equation (1/R^4) and the scatterer geometry mean
    // nothing closer than one range bin or inside the target itself; at R = 0
    // the echo is NaN. Found here, before the first frame.
    const double closest_allowed_m =
        std::max(radar.range_bin_m, t_rcs.rcs_model == scenario::RcsModelType::model ? 0.5 * t_rcs.dim : 0.0);
    const std::string section = many_targets ? "target[" + std::to_string(i) + "].trajectory" : "target.trajectory";
    const std::string who = many_targets ? "target \"" + targets[i].name + "\"" : "the target";
    if (!(closest >= closest_allowed_m))
      throw ConfigError("[" + section + "] / [multi]: " + who + " comes within " + fmt(closest) + " m of unit " +
                        std::to_string(closest_unit) + " at t = " + fmt(closest_time_s) +
                        " s; expected a closest approach of at least " + fmt(closest_allowed_m) +
                        " m (one range bin c/(2 f_s), and dim/2 of the scatterer ensemble)");
    if (i == 0) min_range = closest;
  }
  for (const auto& u : units)
    for (int f = 0; f < p.frames; ++f) {
      const double t = clock.measurement_time(u.index, f, false);
      bool all_below = true;
      for (std::size_t i = 0; i < targets.size(); ++i) {
        const auto los = sim::line_of_sight(u, trajectories[i].at(t).position);
        const double snr_db = power_to_db(sim::radar_equation_snr(radar, db_to_power(targets[i].rcs.ave_rcs_dbsm), los.range_m));
        all_below = all_below && snr_db < r.min_SNR_db;
      }
      if (all_below) ++below_min_snr;
    }

  if (many_targets) {
    std::string models;
    for (const auto& t : targets) models += (models.empty() ? "" : ", ") + t.name + " " + quoted(t.trajectory.model);
    stage("trajectory", true,
          std::to_string(targets.size()) + " targets (" + models + "), " + std::to_string(p.frames) + " frames of " +
              fmt(radar.frame_s * 1e3) + " ms per unit");
  } else {
    stage("trajectory", true,
          "model = " + quoted(scene.trajectory.model) + ", " + std::to_string(p.frames) + " frames of " +
              fmt(radar.frame_s * 1e3) + " ms per unit");
  }

  // Target reflectivity: every target's scatterers go into one table, so the
  // synthesis work grows with the total count (and nothing else).
  const auto scatterers_of = [](const scenario::RcsSetup& c) {
    return c.rcs_model == scenario::RcsModelType::model ? c.n_sc + (c.specular_on ? 1 : 0) : 1;
  };
  p.rcs_ensemble = rcs.rcs_model == scenario::RcsModelType::model;
  p.specular = p.rcs_ensemble && rcs.specular_on;
  if (p.rcs_ensemble)
    stage("rcs ensemble", true, "rcs_model = \"model\": " + std::to_string(rcs.n_sc) + " point scatterers over dim = " +
                                    fmt(rcs.dim) + " m");
  else
    stage("rcs ensemble", false, "rcs_model = \"constant\": one point scatterer of ave_rcs = " +
                                     fmt(rcs.ave_rcs_dbsm) + " dBsm");
  if (p.specular) stage("specular term", true, "specular_on = true, peak_rcs = " + fmt(rcs.peak_rcs_dbsm) + " dBsm");
  else if (p.rcs_ensemble) stage("specular term", false, "specular_on = false");
  else stage("specular term", false, "rcs_model = \"constant\"");
  p.scatterers = 0;
  for (const auto& t : targets) p.scatterers += scatterers_of(t.rcs);
  if (many_targets) {
    std::string each;
    for (const auto& t : targets)
      each += (each.empty() ? "" : "; ") + t.name + ": " + std::to_string(scatterers_of(t.rcs)) + " scatterers (" +
              fmt(100.0 * scatterers_of(t.rcs) / p.scatterers) + "% of the synthesis), rcs_model = " +
              quoted(t.rcs.rcs_model) + ", ave_rcs = " + fmt(t.rcs.ave_rcs_dbsm) + " dBsm";
    stage("targets", true,
          std::to_string(targets.size()) + " targets, " + std::to_string(p.scatterers) +
              " scatterers in one table per pulse: " + each);
    p.rcs_ensemble = p.rcs_ensemble || std::any_of(targets.begin(), targets.end(), [](const auto& t) {
                       return t.rcs.rcs_model == scenario::RcsModelType::model;
                     });
  }

  // Echo synthesis path.
  const double half_extent_rad = p.rcs_ensemble && std::isfinite(min_range) && min_range > 0
                                     ? 0.5 * rcs.dim / min_range
                                     : 0.0;
  const double phase_error = kTwoPi * 0.5 * (radar.n_ant - 1) * radar.element_spacing * half_extent_rad / radar.lambda;
  const bool forced_per_element = sim_setup.synthesis == scenario::Synthesis::per_element;
  // The factorised path has one steering vector per pulse, toward one
  // target's centre: several targets at several angles need every element.
  p.per_element_synthesis =
      radar.n_ant > 1 && (forced_per_element || many_targets || phase_error > kFactorisedPhaseErrorLimitRad);
  {
    std::string why = "target half-extent " + fmt(rad_to_deg(half_extent_rad)) + " deg at the closest range " +
                      fmt(min_range / 1e3) + " km gives " + fmt(phase_error) + " rad phase error across n_ant = " +
                      std::to_string(radar.n_ant) + " elements";
    if (radar.n_ant == 1) why = "n_ant = 1: a single element";
    else if (many_targets && !forced_per_element)
      why = std::to_string(targets.size()) + " targets at their own angles (the factorised path steers toward one)";
    else if (forced_per_element) why = "synthesis = \"per_element\" (" + why + ")";
    if (p.per_element_synthesis)
      stage("echo synthesis", true,
            "per element: " + why +
                (forced_per_element || many_targets ? std::string() : " (> " + fmt(kFactorisedPhaseErrorLimitRad) + " rad)") +
                ", beamwidth " + fmt(r.beamwidth_deg) + " deg");
    else
      stage("echo synthesis", true,
            "factorised (one synthesis per pulse x steering vector): " + why + " (<= " +
                fmt(kFactorisedPhaseErrorLimitRad) + " rad)");
  }
  stage("receiver noise", true,
        "kTBF = " + fmt(power_to_db(radar.noise_power_w) + 30) + " dBm per element, Philox in-kernel");
  stage("beamforming", true,
        radar.n_ant > 1 ? "n_ant = " + std::to_string(radar.n_ant) + ", phase_bits = " + std::to_string(r.phase_bits)
                        : "n_ant = 1: the element is the sum channel");
  stage("range processing", true,
        "r_win = " + quoted(r.r_win) + ", FFT length " + std::to_string(radar.n_fft) + " for " +
            std::to_string(radar.samples_per_pri) + " samples + " + std::to_string(radar.pulse_samples) +
            "-sample pulse");
  // MTI between range compression and the Doppler FFT (float chain only); listed only when on.
  if (r.mti != scenario::Mti::none && p.chain != ChainVariant::no_simulation) {
    if (p.chain == ChainVariant::fixed_point)
      throw ConfigError("[radar] mti = " + quoted(r.mti) +
                        ": the fixed-point chain has no pulse canceller; expected mti = \"none\" with fixed_point = true");
    const bool two = r.mti == scenario::Mti::two_pulse;
    stage("mti", true,
          "mti = " + quoted(r.mti) + ": " + (two ? "[1, -1] / sqrt(2)" : "[1, -2, 1] / sqrt(6)") +
              " along the pulses, d_win on its " + std::to_string(radar.n_p - (two ? 1 : 2)) +
              " output pulses, the last " + (two ? "pulse" : "2 pulses") + " of the Doppler FFT zero-filled");
  }
  stage("doppler processing", true, "d_win = " + quoted(r.d_win) + ", n_p = " + std::to_string(radar.n_p));
  p.monopulse = radar.n_ant >= 2;
  p.sparse_difference =
      p.monopulse && !p.fixed_point && sim_setup.difference_beam == scenario::DifferenceBeam::sparse;
  stage("monopulse", p.monopulse,
        p.monopulse ? "n_ant = " + std::to_string(radar.n_ant) + ": difference channel, mono_coeff = " + fmt(radar.mono_coeff) +
                          (r.mono_coeff ? std::string() : " (auto: the array's sum/difference slope)") +
                          (p.sparse_difference
                               ? ", difference beam sparse (direct transform at the declared cells only)"
                               : ", difference beam full (whole cube through the FFTs)")
                    : "n_ant = 1: no difference channel, so no measured angle (detections.csv angle_deg = nan; the "
                      "tracker takes the beam angle with a beamwidth-wide variance)");

  // A given mono_coeff far from the array's own slope measures angles off
  // (measured: n_ant = 32 with the 8-element 0.159 never forms a track).
  if (p.monopulse && r.mono_coeff) {
    const double own = sim::array_mono_coeff(radar, deg_to_rad(r.search_sector_deg[0]), deg_to_rad(r.search_sector_deg[1]));
    if (std::abs(*r.mono_coeff - own) > 0.2 * own)
      p.warnings.push_back("[radar] mono_coeff = " + fmt(*r.mono_coeff) + " is " +
                           std::to_string(std::lround(100 * std::abs(*r.mono_coeff - own) / own)) + "% from the array's own slope " +
                           fmt(own) + " (n_ant = " + std::to_string(radar.n_ant) + ", element_spacing = " +
                           fmt(radar.element_spacing) + " m, phase_bits = " + std::to_string(r.phase_bits) +
                           "): angles will be measured off; mono_coeff = \"auto\" uses the array's");
  }

  // Detection.
  p.cfar = r.detect_type == scenario::Detector::cfar;
  stage("cfar", p.cfar,
        p.cfar ? "detect_type = \"CFAR\", Pfa = " + fmt(r.Pfa) + ", guard [" + std::to_string(r.num_guard[0]) + ", " +
                     std::to_string(r.num_guard[1]) + "], train [" + std::to_string(r.num_train[0]) + ", " +
                     std::to_string(r.num_train[1]) + "]" + cfar_variant_text(r)
               : "detect_type = \"threshold\"");
  stage("threshold detector", !p.cfar,
        p.cfar ? "detect_type = \"CFAR\"" : "detect_type = \"threshold\", thresh = " + fmt(r.thresh_db) +
                                                 " dB over the estimated noise floor");

  // Integration: search frames are binary, track frames incoherent; which
  // frames exist depends on int_type and the beam control.
  const bool tracker_steers = sim_setup.steering == scenario::Steering::tracker;
  switch (r.int_type) {
    case scenario::IntegrationType::binary: p.binary_integration = true; break;
    case scenario::IntegrationType::incoherent: p.incoherent_integration = true; break;
    case scenario::IntegrationType::automatic:
      // The tracker's mode picks per frame; without tracker steering the mode still follows the tracker.
      p.binary_integration = true;
      p.incoherent_integration = true;
      break;
  }
  stage("binary m-of-n integration", p.binary_integration,
        p.binary_integration ? "int_type = " + quoted(r.int_type) + ": " + std::to_string(r.det_m) + " of " +
                                   std::to_string(r.cpi_per_frame) + " CPIs, range-migration compensated"
                             : "int_type = \"incoherent\"");
  check_cfar_variant(r, p);
  stage("incoherent integration", p.incoherent_integration,
        p.incoherent_integration ? "int_type = " + quoted(r.int_type) + ": sum of " +
                                       std::to_string(r.cpi_per_frame) + " power cubes, then detection"
                                 : "int_type = \"binary\"");
  stage("clustering", true,
        std::string("Hoshen-Kopelman, 8-connected, Doppler circular") +
            (r.cluster_split == scenario::ClusterSplit::peaks
                 ? "; cluster_split = \"peaks\": split at peaks kept apart by a saddle >= " + fmt(r.cluster_split_db) + " dB"
                 : ""));
  stage("estimation", true,
        std::string("power-weighted centroid") + (p.monopulse ? " + monopulse angle" : "") +
            (r.range_off ? ", range offset curve (range_off = true)" : ", no range offset (range_off = false)"));
  stage("tracking", true, "Kalman filter, miss_max = " + std::to_string(r.miss_max));
  p.steering_feedback = tracker_steers;
  stage("beam steering feedback", tracker_steers,
        "steering = " + quoted(sim_setup.steering) +
            (sim_setup.steering == scenario::Steering::fixed ? " at " + fmt(sim_setup.steer_angle_deg) + " deg" : std::string()));
  p.bidirectional_single = r.bi_single;
  stage("bidirectional pass", r.bi_single, "bi_single = " + std::string(r.bi_single ? "true" : "false"));
  p.multistatic = scene.multi.num_receivers > 1;
  stage("multistatic fusion", p.multistatic,
        p.multistatic ? "num_receivers = " + std::to_string(scene.multi.num_receivers) + ": fusion = " +
                            quoted(scene.multi.fusion) + " of each unit's primary confirmed track, brought to a "
                            "common time (timing_jitter = " + fmt(scene.multi.timing_jitter) + " s), then the "
                            "multistatic tracker (sigma_v = " + fmt(r.sigma_v) + ", coasting miss_max = " +
                            std::to_string(r.miss_max) + " frames)"
                      : "num_receivers = 1: nothing to fuse");
  p.bidirectional_multi = p.multistatic && r.bi_multi;
  stage("multistatic bidirectional pass", p.bidirectional_multi,
        !p.multistatic ? "num_receivers = 1" : "bi_multi = " + std::string(r.bi_multi ? "true" : "false"));
  {  // The units are independent until fusion: one lane per unit, at most two per core (at least two
     // lanes). Units of one scene are equally long, so all side by side finish together; with one lane
     // per core, 3 units on 2 cores left the third running alone at the end (bench/README.md: 3 lanes
     // 10-13% less wall than 2 for the default run, the same files).
    const int n_units = static_cast<int>(units.size());
    const int cores = static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
    p.unit_lanes = sim_setup.concurrent_units && n_units > 1 ? std::min(n_units, std::max(2, 2 * cores)) : 1;
    stage("concurrent units", p.unit_lanes > 1,
          p.unit_lanes > 1 ? std::to_string(n_units) + " units on " + std::to_string(p.unit_lanes) +
                                 " lanes (a thread, command queue and device chain each: the device memory below "
                                 "times " + std::to_string(p.unit_lanes) + ")"
                           : (n_units < 2 ? "one unit" : "concurrent_units = false: the units one after another"));
  }
  stage("error estimation", true, "truth of the simulated trajectory");
  p.fast_simulation = sim_setup.fast_simulation;
  p.skipped_frames = p.fast_simulation ? below_min_snr : 0;
  stage("fast simulation", p.fast_simulation,
        p.fast_simulation ? "fast_simulation = true: " + std::to_string(below_min_snr) + " of " +
                                std::to_string(p.frames * static_cast<int>(units.size())) +
                                " frames below min_SNR = " + fmt(r.min_SNR_db) + " dB skip the signal level"
                          : "fast_simulation = false: every frame simulated (" + std::to_string(below_min_snr) +
                                " would be skipped)");

  // Outputs.
  // The figures are drawn from the run directory, so save_figs writes run.h5
  // too (the cube, RCS and trajectory figures read it).
  p.write_h5 = sim_setup.save_mat || sim_setup.save_figs;
  p.h5_cubes = p.write_h5 && !sim_setup.reduce_mat;
  p.element_cube = p.h5_cubes;
  p.figures = sim_setup.save_figs;
  p.tracks_csv = sim_setup.save_track_single;
  stage("run.h5", p.write_h5,
        sim_setup.save_mat ? "save_mat = true"
                           : (sim_setup.save_figs ? "save_figs = true: the figures read it" : "save_mat = false"));
  stage("run.h5 cubes", p.h5_cubes,
        !p.write_h5 ? "save_mat = false" : (p.h5_cubes ? "reduce_mat = false" : "reduce_mat = true"));
  stage("figures", p.figures, "save_figs = " + std::string(p.figures ? "true" : "false"));
  stage("tracks.csv", p.tracks_csv, "save_track_single = " + std::string(p.tracks_csv ? "true" : "false"));
  p.tracks_multi_csv = p.multistatic && sim_setup.save_track;
  stage("tracks_multi.csv", p.tracks_multi_csv,
        !p.multistatic ? "num_receivers = 1: no multistatic track"
                       : "save_track = " + std::string(sim_setup.save_track ? "true" : "false"));

  p.sigmf = sim_setup.save_sigmf;
  stage("sigmf recording", p.sigmf,
        p.sigmf ? "save_sigmf = true: the " + std::string(radar.channels > 1 ? "sum and difference beams" : "sum beam") +
                      " of every CPI read back from the device, " +
                      fmt(static_cast<double>(recording_bytes(radar, scene, p.frames)) / 1048576.0, 4) +
                      " MiB per unit (" + std::string(sim_setup.precision == scenario::Precision::fp64 ? "cf64_le" : "cf32_le") + ")"
                : "save_sigmf = false: the beams stay on the device");

  // Device buffers of the stages that run: the chain's classes report what
  // they will allocate for this configuration, and allocate exactly that.
  p.precision = sim_setup.precision;
  for (auto& b : dsp::DeviceChain::buffers(chain_config(p, radar)))
    p.buffers.push_back({std::move(b.name), std::move(b.stage), std::move(b.shape), b.bytes});
  add_fixed_point_stages(p, scene, radar);
  apply_no_simulation(p, scene, radar);
  return p;
}

std::string describe_plan(const Plan& p, const scenario::Scene& scene) {
  std::ostringstream os;
  os << "semta plan: " << scene.source << "\n\n";
  os << "chain: " << to_string(p.chain) << (p.chain == ChainVariant::float_chain && p.precision == Precision::fp64 ? " (fp64)" : "")
     << "\n\n";
  std::size_t width = 0;
  for (const auto& s : p.stages) width = std::max(width, s.name.size());
  os << "stages\n";
  for (const auto& s : p.stages) {
    os << "  " << s.name << std::string(width + 2 - s.name.size(), ' ') << (s.included ? "run       " : "left out  ")
       << s.reason << "\n";
  }
  for (const auto& w : p.warnings) os << "\nwarning: " << w << "\n";
  os << "\ndevice buffers (" << scenario::to_string(p.precision) << " precision)\n";
  std::size_t bw = 0, sw = 0;
  for (const auto& b : p.buffers) {
    bw = std::max(bw, b.name.size());
    sw = std::max(sw, b.shape.size());
  }
  for (const auto& b : p.buffers) {
    os << "  " << b.name << std::string(bw + 2 - b.name.size(), ' ') << b.shape
       << std::string(sw + 2 - b.shape.size(), ' ') << fmt(static_cast<double>(b.bytes) / 1048576.0, 4) << " MiB  ("
       << b.stage << ")\n";
  }
  os << "  total " << fmt(static_cast<double>(p.device_bytes()) / 1048576.0, 4) << " MiB ("
     << p.device_bytes() << " bytes; FFT library plans and workspace not included)\n";
  return os.str();
}

}  // namespace semta::engine
