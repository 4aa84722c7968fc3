#include "engine/plan.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "core/constants.hpp"
#include "dsp/buffer_names.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "sim/frame_clock.hpp"
#include "sim/geometry.hpp"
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

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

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

Plan make_plan(const scenario::Scene& scene) {
  const auto radar = sim::derive_radar(scene);
  const auto& r = scene.radar;
  const auto& sim_setup = scene.simulation;
  const auto& rcs = scene.rcs;
  Plan p;
  auto stage = [&](std::string name, bool in, std::string reason) {
    p.stages.push_back({std::move(name), in, std::move(reason)});
  };

  const sim::Trajectory trajectory(scene.trajectory);
  const auto units = sim::make_units(scene.multi);
  const PhiloxKey key{static_cast<std::uint32_t>(sim_setup.seed), 0};
  const sim::FrameClock clock(radar, scene.multi.simulation_time, scene.multi.timing_jitter, key);
  p.frames = clock.frames();

  // Closest approach over every unit and frame, and the frames below min_SNR.
  double min_range = std::numeric_limits<double>::infinity();
  const double ave_rcs = db_to_power(rcs.ave_rcs_dbsm);
  int below_min_snr = 0;
  for (const auto& u : units)
    for (int f = 0; f < p.frames; ++f) {
      const double t = clock.measurement_time(u.index, f, false);
      const auto los = sim::line_of_sight(u, trajectory.at(t).position);
      min_range = std::min(min_range, los.range_m);
      if (power_to_db(sim::radar_equation_snr(radar, ave_rcs, los.range_m)) < r.min_SNR_db) ++below_min_snr;
    }

  stage("trajectory", true,
        "model = " + quoted(scene.trajectory.model) + ", " + std::to_string(p.frames) + " frames of " +
            fmt(radar.frame_s * 1e3) + " ms per unit");

  // Target reflectivity.
  p.rcs_ensemble = rcs.rcs_model == "model";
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
  p.scatterers = p.rcs_ensemble ? rcs.n_sc + (p.specular ? 1 : 0) : 1;

  // Echo synthesis path.
  const double half_extent_rad = p.rcs_ensemble && std::isfinite(min_range) && min_range > 0
                                     ? 0.5 * rcs.dim / min_range
                                     : 0.0;
  const double phase_error = kTwoPi * 0.5 * (radar.n_ant - 1) * radar.element_spacing * half_extent_rad / radar.lambda;
  p.per_element_synthesis = radar.n_ant > 1 && phase_error > kFactorisedPhaseErrorLimitRad;
  {
    std::string why = "target half-extent " + fmt(rad_to_deg(half_extent_rad)) + " deg at the closest range " +
                      fmt(min_range / 1e3) + " km gives " + fmt(phase_error) + " rad phase error across n_ant = " +
                      std::to_string(radar.n_ant) + " elements";
    if (radar.n_ant == 1) why = "n_ant = 1: a single element";
    if (p.per_element_synthesis)
      stage("echo synthesis", true,
            "per element: " + why + " (> " + fmt(kFactorisedPhaseErrorLimitRad) + " rad), beamwidth " +
                fmt(r.beamwidth_deg) + " deg");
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
  stage("doppler processing", true, "d_win = " + quoted(r.d_win) + ", n_p = " + std::to_string(radar.n_p));
  p.monopulse = radar.n_ant >= 2;
  stage("monopulse", p.monopulse,
        p.monopulse ? "n_ant = " + std::to_string(radar.n_ant) + ": difference channel, mono_coeff = " + fmt(r.mono_coeff)
                    : "n_ant = 1: no difference channel; angle = beam angle");

  // Detection.
  p.cfar = r.detect_type == "CFAR";
  stage("cfar", p.cfar,
        p.cfar ? "detect_type = \"CFAR\", Pfa = " + fmt(r.Pfa) + ", guard [" + std::to_string(r.num_guard[0]) + ", " +
                     std::to_string(r.num_guard[1]) + "], train [" + std::to_string(r.num_train[0]) + ", " +
                     std::to_string(r.num_train[1]) + "]"
               : "detect_type = \"threshold\"");
  stage("threshold detector", !p.cfar,
        p.cfar ? "detect_type = \"CFAR\"" : "detect_type = \"threshold\", thresh = " + fmt(r.thresh_db) +
                                                 " dB over the estimated noise floor");

  // Integration: search frames are binary, track frames incoherent; which
  // frames exist depends on int_type and the beam control.
  const bool tracker_steers = sim_setup.steering == "tracker";
  if (r.int_type == "binary") {
    p.binary_integration = true;
  } else if (r.int_type == "incoherent") {
    p.incoherent_integration = true;
  } else {  // auto: the tracker's mode picks per frame; without tracker steering the mode still follows the tracker
    p.binary_integration = true;
    p.incoherent_integration = true;
  }
  stage("binary m-of-n integration", p.binary_integration,
        p.binary_integration ? "int_type = " + quoted(r.int_type) + ": " + std::to_string(r.det_m) + " of " +
                                   std::to_string(r.cpi_per_frame) + " CPIs, range-migration compensated"
                             : "int_type = \"incoherent\"");
  stage("incoherent integration", p.incoherent_integration,
        p.incoherent_integration ? "int_type = " + quoted(r.int_type) + ": sum of " +
                                       std::to_string(r.cpi_per_frame) + " power cubes, then detection"
                                 : "int_type = \"binary\"");
  stage("clustering", true, "Hoshen-Kopelman, 8-connected, Doppler circular");
  stage("estimation", true,
        std::string("power-weighted centroid") + (p.monopulse ? " + monopulse angle" : "") +
            (r.range_off ? ", range offset curve (range_off = true)" : ", no range offset (range_off = false)"));
  stage("tracking", true, "Kalman filter, miss_max = " + std::to_string(r.miss_max));
  p.steering_feedback = tracker_steers;
  stage("beam steering feedback", tracker_steers,
        "steering = " + quoted(sim_setup.steering) +
            (sim_setup.steering == "fixed" ? " at " + fmt(sim_setup.steer_angle_deg) + " deg" : std::string()));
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

  // Device buffers of the stages that run (dsp/buffer_names.hpp names them).
  p.sample_is_double = sim_setup.precision == "double";
  const std::size_t real_bytes = p.sample_is_double ? 8 : 4;
  const std::size_t complex_bytes = 2 * real_bytes;
  const std::size_t n_p = static_cast<std::size_t>(radar.n_p);
  const std::size_t n_s = static_cast<std::size_t>(radar.samples_per_pri);
  const std::size_t n_ant = static_cast<std::size_t>(radar.n_ant);
  const std::size_t channels = static_cast<std::size_t>(radar.channels);
  const std::size_t cells = n_p * n_s;
  const std::size_t tables = p.per_element_synthesis ? n_ant : 1;
  auto buf = [&](const char* name, const char* stage_name, std::string shape, std::size_t bytes) {
    p.buffers.push_back({name, stage_name, std::move(shape), bytes});
  };
  auto x = [](std::initializer_list<std::size_t> dims, const char* what) {
    std::string s;
    for (auto d : dims) s += (s.empty() ? "" : " x ") + std::to_string(d);
    return s + " " + what;
  };
  using namespace dsp::buffer_names;
  buf(kScattererTable, "echo synthesis",
      x({2, tables, n_p, static_cast<std::size_t>(p.scatterers)}, "entries (two upload slots)"),
      2 * dsp::EchoSynthesizer::table_bytes(static_cast<int>(tables), radar.n_p, p.scatterers,
                                            p.sample_is_double ? dsp::Precision::fp64 : dsp::Precision::single));
  const std::size_t n_s_pad = static_cast<std::size_t>(radar.samples_padded);
  buf(kChirpTable, "echo synthesis", x({n_s_pad}, "complex"), n_s_pad * complex_bytes);
  buf(kSignal, "echo synthesis", x({tables, n_p, n_s_pad}, "complex"), tables * n_p * n_s_pad * complex_bytes);
  if (p.per_element_synthesis)
    buf(kBeamWeights, "beamforming", x({channels, n_ant}, "complex"), channels * n_ant * complex_bytes);
  else
    buf(kBeamWeights, "beamforming", x({n_p, channels}, "complex gains"), n_p * channels * complex_bytes);
  if (p.element_cube) {
    buf(kElementCube, "run.h5 cubes", x({n_ant, n_p, n_s}, "complex"), n_ant * n_p * n_s * complex_bytes);
    const std::size_t gains = p.per_element_synthesis ? 0 : n_p * n_ant;
    buf(kNoiseBasis, "run.h5 cubes", x({n_ant * n_ant + gains}, "complex"), (n_ant * n_ant + gains) * complex_bytes);
  }
  const std::size_t n_fft = static_cast<std::size_t>(radar.n_fft);
  buf(kChannelCube, "range processing", x({channels, n_p, n_fft}, "complex"), channels * n_p * n_fft * complex_bytes);
  buf(kReferenceSpectrum, "range processing", x({n_fft}, "complex"), n_fft * complex_bytes);
  buf(kDopplerWindow, "doppler processing", x({n_p}, "real"), n_p * real_bytes);
  if (p.binary_integration) {  // incoherent frames write straight into the incoherent sums
    buf(kPowerCube, "doppler processing", x({n_p, n_s}, "real"), cells * real_bytes);
    if (p.monopulse) buf(kCrossCube, "monopulse", x({n_p, n_s}, "real"), cells * real_bytes);
  }
  if (p.cfar) {
    buf(kCfarRowSums, "cfar", x({n_p, n_s + 1}, "double"), n_p * (n_s + 1) * sizeof(double));
    buf(kCfarAlpha, "cfar", x({2, n_s}, "double"), 2 * n_s * sizeof(double));
    buf(kNoiseEstimate, "cfar", x({n_p, n_s}, "real"), cells * real_bytes);
  } else {
    buf(kNoiseHistogram, "threshold detector", x({dsp::kNoiseHistogramBins + 2}, "uint"),
        (dsp::kNoiseHistogramBins + 2) * sizeof(std::uint32_t));
  }
  buf(kHitMask, "detection", x({n_p, n_s}, "uint"), cells * sizeof(std::uint32_t));
  buf(kChainStatus, "detection", "1 uint", sizeof(std::uint32_t));
  if (p.incoherent_integration) {
    buf(kIncoherentPower, "incoherent integration", x({n_p, n_s}, "real"), cells * real_bytes);
    if (p.monopulse) buf(kIncoherentCross, "incoherent integration", x({n_p, n_s}, "real"), cells * real_bytes);
  }
  const std::size_t groups = dsp::compaction_groups(cells);
  buf(kCompactionCounts, "detection", x({groups + 1}, "uint"), (groups + 1) * sizeof(std::uint32_t));
  buf(kDetectionList, "detection", x({cells}, "records"), cells * 4 * real_bytes);
  return p;
}

std::string describe_plan(const Plan& p, const scenario::Scene& scene) {
  std::ostringstream os;
  os << "semta plan: " << scene.source << "\n\n";
  std::size_t width = 0;
  for (const auto& s : p.stages) width = std::max(width, s.name.size());
  os << "stages\n";
  for (const auto& s : p.stages) {
    os << "  " << s.name << std::string(width + 2 - s.name.size(), ' ') << (s.included ? "run       " : "left out  ")
       << s.reason << "\n";
  }
  os << "\ndevice buffers (" << (p.sample_is_double ? "double" : "single") << " precision)\n";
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
