#include "scenario/validate.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <vector>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "scenario/radar_grid.hpp"
#include "scenario/scene_geometry.hpp"
#include "scenario/schema.hpp"
#include "scenario/validate_fixed_point.hpp"

namespace semta::scenario {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

// One side of a cross-key check: the message it gets when it is the key to blame.
struct Side {
  std::string section, key, expected, got;
};

class Checker {
 public:
  explicit Checker(const Locations& w, std::string subject = "") : w_(w), subject_(std::move(subject)) {}

  // The same checks, their messages naming `subject` after the key
  // (` of target "b"`: the target of a many-target scene they are about).
  Checker about(std::string subject) const { return Checker(w_, std::move(subject)); }

  void require(bool ok, const std::string& section, const std::string& key, const std::string& expected,
               const std::string& got) const {
    if (!ok)
      throw ConfigError(w_.of(section, key) + ": [" + section + "] " + key + subject_ + ": expected " + expected +
                        ", got " + got);
  }

  // A check between keys names the key the user gave: a --set flag before a
  // line of the scene file before a default (ties: the first side). So
  // `--set radar.num_guard=[2, 200]` is reported as num_guard at the flag,
  // not as num_train at a line of the built-in default.
  void require(bool ok, const std::vector<Side>& sides) const {
    if (ok) return;
    const Side* blamed = &sides.front();
    int best = -1;
    for (const auto& side : sides) {
      const int g = given(side.section, side.key);
      if (g > best) best = g, blamed = &side;
    }
    require(false, blamed->section, blamed->key, blamed->expected, blamed->got);
  }

 private:
  // 2: a --set flag (or --seed), 1: a line of a scene file the user gave, 0: a default.
  int given(const std::string& section, const std::string& key) const {
    const std::string where = w_.of(section, key);
    if (where.rfind("--", 0) == 0) return 2;
    if (where.rfind("<built-in default>", 0) == 0 || where.ends_with(" (default)")) return 0;
    return 1;
  }

  const Locations& w_;
  std::string subject_;
};

// More frames than this is a scene typed wrong (1e6 frames is hours of a real
// radar and days of simulation), and the per-frame tables would not fit.
constexpr double kMaxFrames = 1e6;
constexpr std::size_t kMaxFilenameChars = 200;

// One target's keys: its RCS model and trajectory. `label` is "target"
// ("target[i]" in a many-target scene), the section prefix of its keys.
void validate_target(const Checker& c, const TargetSetup& target, const std::string& label) {
  const auto& rcs = target.rcs;
  const auto& traj = target.trajectory;
  const std::string rcs_section = label + ".rcs";
  const std::string trajectory_section = label + ".trajectory";
  if (rcs.rcs_model == RcsModelType::model && rcs.specular_on) {
    c.require(rcs.theta_ave_deg < rcs.theta_zero_deg,
              {{rcs_section, "theta_ave", "< theta_zero = " + num(rcs.theta_zero_deg) + " deg (the specular lobe falls away from broadside)", num(rcs.theta_ave_deg)},
               {rcs_section, "theta_zero", "> theta_ave = " + num(rcs.theta_ave_deg) + " deg (the specular lobe falls away from broadside)", num(rcs.theta_zero_deg)}});
    c.require(rcs.peak_rcs_dbsm > rcs.ave_rcs_dbsm,
              {{rcs_section, "peak_rcs", "> ave_rcs = " + num(rcs.ave_rcs_dbsm) + " dBsm", num(rcs.peak_rcs_dbsm)},
               {rcs_section, "ave_rcs", "< peak_rcs = " + num(rcs.peak_rcs_dbsm) + " dBsm", num(rcs.ave_rcs_dbsm)}});
    c.require(rcs.ave_rcs_dbsm > 0,
              {{rcs_section, "ave_rcs",
                "> 0 dBsm with specular_on (the specular lobe passes ave_rcs at theta_ave and 0 dBsm at theta_zero)",
                num(rcs.ave_rcs_dbsm)},
               {rcs_section, "specular_on", "false with ave_rcs = " + num(rcs.ave_rcs_dbsm) + " dBsm <= 0 (the specular lobe passes ave_rcs at theta_ave and 0 dBsm at theta_zero)", "true"}});
  }
  c.require(rcs.freq[0] < rcs.freq[1], rcs_section, "freq", "[min, max] with min < max",
            "[" + num(rcs.freq[0]) + ", " + num(rcs.freq[1]) + "]");
  {
    // The RCS tables (sim/rcs_model.cpp): n_freq x floor(360 / res_a) values.
    const double cells = static_cast<double>(rcs.n_freq) * std::floor(360.0 / rcs.res_a_deg + 1e-9);
    const std::string expected = "RCS tables of at most 1e7 values (n_freq * 360 / res_a)";
    const std::string got = num(cells) + " values";
    c.require(cells <= 1e7, {{rcs_section, "res_a", expected, got}, {rcs_section, "n_freq", expected, got}});
  }
  if (traj.model == TrajectoryModel::model) {
    // Peak speed of the model trajectory: along-track yvel plus the sinusoid's 2 pi exc / per.
    const double peak_speed = std::hypot(traj.yvel, kTwoPi * traj.exc / traj.per);
    const std::string expected = "a peak speed sqrt(yvel^2 + (2 pi exc / per)^2) <= " + num(kMaxSpeed) + " m/s";
    const std::string got = num(peak_speed) + " m/s";
    c.require(peak_speed <= kMaxSpeed, {{trajectory_section, "per", expected, got}, {trajectory_section, "exc", expected, got},
                                        {trajectory_section, "yvel", expected, got}});
  }

  if (traj.model == TrajectoryModel::waypoints) {
    const auto& w = traj.waypoints;
    c.require(w.size() >= 2, trajectory_section, "waypoints", "at least two [t, x, y, z] waypoints with model = \"waypoints\"",
              std::to_string(w.size()) + " waypoint(s)");
    for (std::size_t i = 1; i < w.size(); ++i) {
      c.require(w[i].t_s > w[i - 1].t_s, trajectory_section, "waypoints", "waypoint times in increasing order",
                "t = " + num(w[i].t_s) + " s after t = " + num(w[i - 1].t_s) + " s (waypoint " + std::to_string(i) + ")");
      const double dt = w[i].t_s - w[i - 1].t_s;
      const double leg_m = std::hypot(w[i].position_m[0] - w[i - 1].position_m[0],
                                      w[i].position_m[1] - w[i - 1].position_m[1],
                                      w[i].position_m[2] - w[i - 1].position_m[2]);
      c.require(leg_m / dt <= kMaxSpeed, trajectory_section, "waypoints",
                "a speed <= " + num(kMaxSpeed) + " m/s between waypoints", num(leg_m / dt) + " m/s before waypoint " + std::to_string(i));
    }
  }
}

// Targets against each other at every frame start of the run: distinct
// names (they label outputs), never two at one point. (A target within a
// range bin of a unit is refused by the plan, engine/plan.cpp, which knows
// the frame times and the ensemble's extent.)
void validate_target_geometry(const Checker& c, const Scene& s, const std::vector<TargetSetup>& targets,
                              const RadarGrid& grid) {
  const bool many = targets.size() > 1;
  const auto label = [&](std::size_t i) { return many ? "target[" + std::to_string(i) + "]" : std::string("target"); };
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const auto& name = targets[i].name;
    bool ok = !name.empty() && name.size() <= 40;
    for (char ch : name) ok = ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.');
    c.require(ok, label(i), "name", "a name of 1 to 40 letters, digits, '_', '-' or '.'", "\"" + name.substr(0, 40) + "\"");
    for (std::size_t j = 0; j < i; ++j)
      c.require(name != targets[j].name, label(i), "name", "a name no other target has (" + label(j) + " is \"" +
                                                              targets[j].name + "\" too)", "\"" + name + "\"");
  }
  if (targets.size() < 2) return;
  constexpr double kSamePointM = 1.0;
  const auto distance = [](const std::array<double, 3>& a, const std::array<double, 3>& b) {
    return std::hypot(a[0] - b[0], a[1] - b[1], a[2] - b[2]);
  };
  const auto frames = static_cast<long>(grid.frames);
  for (long f = 0; f <= frames; ++f) {
    const double t = std::min(static_cast<double>(f) * grid.frame_s, s.multi.simulation_time);
    std::vector<std::array<double, 3>> at;
    for (const auto& target : targets) at.push_back(target_position(target.trajectory, t));
    for (std::size_t i = 0; i < targets.size(); ++i) {
      for (std::size_t j = 0; j < i; ++j)
        c.require(distance(at[i], at[j]) >= kSamePointM, label(i) + ".trajectory", "model",
                  "a path that never meets " + label(j) + " (\"" + targets[j].name + "\"), at least " + num(kSamePointM) +
                      " m apart at every frame",
                  num(distance(at[i], at[j])) + " m at t = " + num(t) + " s");
    }
  }
}

}  // namespace

void validate_scene(const Scene& s, const Locations& where) {
  Checker c(where);
  const auto& r = s.radar;
  const auto& m = s.simulation;
  const auto& u = s.multi;

  // Waveform and sampling.
  c.require(r.f_s >= r.bw, {{"radar", "f_s", ">= bw = " + num(r.bw) + " Hz so the chirp is sampled without aliasing", num(r.f_s)},
                            {"radar", "bw", "<= f_s = " + num(r.f_s) + " Hz so the chirp is sampled without aliasing", num(r.bw)}});
  c.require(r.t_p < 1.0 / r.prf,
            {{"radar", "t_p", "< 1/prf = " + num(1.0 / r.prf) + " s (the pulse must end before the next one)", num(r.t_p)},
             {"radar", "prf", "< 1/t_p = " + num(1.0 / r.t_p) + " Hz (the pulse must end before the next one)", num(r.prf)}});
  const RadarGrid grid = radar_grid(s);
  c.require(r.t_p * r.f_s >= 2.0, {{"radar", "t_p", ">= 2 samples at f_s (t_p * f_s >= 2)", num(r.t_p)},
                                   {"radar", "f_s", ">= 2/t_p = " + num(2.0 / r.t_p) + " Hz (2 samples per pulse)", num(r.f_s)}});
  c.require(r.f_s / r.prf >= 4.0, {{"radar", "prf", "<= f_s / 4 so a PRI holds at least 4 samples", num(r.prf)},
                                   {"radar", "f_s", ">= 4 prf = " + num(4 * r.prf) + " Hz so a PRI holds at least 4 samples", num(r.f_s)}});
  const int samples_per_pri = grid.samples_per_pri;
  const double max_cube = static_cast<double>(samples_per_pri) * r.n_p * std::max(r.n_ant, 2);
  {
    const std::string expected = "a CPI of at most 2^28 complex samples (n_ant * n_p * f_s/prf)";
    const std::string got = num(max_cube) + " samples";
    c.require(max_cube <= 268435456.0, {{"radar", "n_p", expected, got}, {"radar", "n_ant", expected, got},
                                        {"radar", "f_s", expected, got}, {"radar", "prf", expected, got}});
  }
  c.require(r.bw * r.t_p >= 1.0, {{"radar", "bw", ">= 1/t_p (time-bandwidth product >= 1)", num(r.bw)},
                                  {"radar", "t_p", ">= 1/bw (time-bandwidth product >= 1)", num(r.t_p)}});
  // The echo model is narrowband: one carrier phase per element and one
  // Doppler shift for the whole chirp, both at f_c.
  c.require(r.bw <= 0.5 * r.f_c,
            {{"radar", "bw", "<= f_c / 2 = " + num(0.5 * r.f_c) + " Hz (the narrowband echo model: fractional bandwidth <= 50%)", num(r.bw)},
             {"radar", "f_c", ">= 2 bw = " + num(2 * r.bw) + " Hz (the narrowband echo model: fractional bandwidth <= 50%)", num(r.f_c)}});

  // Array.
  const double lambda = grid.lambda_m;
  const double d = grid.element_spacing_m;
  c.require(d <= lambda, {{"radar", "element_spacing",
                           "<= one wavelength (" + num(lambda) + " m) to keep grating lobes out of visible space", num(d)},
                          {"radar", "f_c", "<= c / element_spacing = " + num(kSpeedOfLight / d) +
                                               " Hz to keep grating lobes out of visible space", num(r.f_c)}});
  {
    // Uniform ULA, 3-dB beamwidth at broadside: 2 asin(0.4429 lambda / (N d)).
    // A single element too: the beamwidth drives the search steps and the
    // angle variance without monopulse, so it must describe the antenna.
    const double arg = 0.4429 * lambda / (r.n_ant * d);
    const double array_bw_deg = arg < 1 ? rad_to_deg(2 * std::asin(arg)) : 180.0;
    const std::string expected = "beamwidth = " + num(r.beamwidth_deg) + " deg within 25% of the " + num(array_bw_deg) +
                                 " deg that n_ant = " + std::to_string(r.n_ant) + " elements at " + num(d) + " m give";
    const bool ok = std::abs(r.beamwidth_deg - array_bw_deg) <= 0.25 * array_bw_deg;
    c.require(ok, {{"radar", "beamwidth",
                    "within 25% of the " + num(array_bw_deg) + " deg that n_ant = " + std::to_string(r.n_ant) +
                        " elements at " + num(d) + " m give",
                    num(r.beamwidth_deg)},
                   {"radar", "n_ant", expected, std::to_string(r.n_ant)},
                   {"radar", "element_spacing", expected, num(d)},
                   {"radar", "f_c", expected, num(r.f_c)}});
  }

  // Detection.
  const double unambiguous_m = grid.unambiguous_range_m;
  const double window_end_m = grid.window_end_m;
  c.require(r.rng_limits[0] < r.rng_limits[1], "radar", "rng_limits", "[min, max] with min < max",
            "[" + num(r.rng_limits[0]) + ", " + num(r.rng_limits[1]) + "]");
  {
    // The last sample of a PRI lies one range bin short of c/(2 prf): say which bound applies.
    const std::string bound =
        window_end_m < unambiguous_m
            ? "the last range bin of a PRI, (floor(f_s/prf) - 1) c/(2 f_s) = " + num(window_end_m) +
                  " m (the unambiguous range c/(2 prf) = " + num(unambiguous_m) + " m less one bin)"
            : "the unambiguous range c/(2 prf) = " + num(unambiguous_m) + " m";
    const double bound_m = std::min(unambiguous_m, window_end_m);
    c.require(r.rng_limits[1] <= bound_m, {{"radar", "rng_limits", "max <= " + bound, num(r.rng_limits[1])},
                                          {"radar", "prf", "rng_limits max = " + num(r.rng_limits[1]) + " m <= " + bound, num(r.prf)},
                                          {"radar", "f_s", "rng_limits max = " + num(r.rng_limits[1]) + " m <= " + bound, num(r.f_s)}});
  }
  const int window_range = 2 * (r.num_guard[0] + r.num_train[0]) + 1;
  const int window_doppler = 2 * (r.num_guard[1] + r.num_train[1]) + 1;
  if (r.detect_type == Detector::cfar) {
    const auto pair = [](const std::array<int, 2>& a) { return "[" + std::to_string(a[0]) + ", " + std::to_string(a[1]) + "]"; };
    const std::string doppler = "a CFAR window of at most n_p = " + std::to_string(r.n_p) + " Doppler cells (2 (guard + train) + 1)";
    const std::string doppler_got = std::to_string(window_doppler) + " Doppler cells";
    c.require(window_doppler <= r.n_p, {{"radar", "num_train", doppler, doppler_got},
                                        {"radar", "num_guard", doppler, doppler_got},
                                        {"radar", "n_p", ">= the CFAR window of " + doppler_got + " (2 (guard + train) + 1)", std::to_string(r.n_p)}});
    const std::string range = "a CFAR window of at most " + std::to_string(samples_per_pri) + " range cells";
    const std::string range_got = std::to_string(window_range) + " range cells";
    c.require(window_range <= samples_per_pri, {{"radar", "num_train", range, range_got},
                                                {"radar", "num_guard", range, range_got},
                                                {"radar", "f_s", range + " (f_s/prf)", range_got},
                                                {"radar", "prf", range + " (f_s/prf)", range_got}});
    c.require(r.num_train[0] + r.num_train[1] > 0, "radar", "num_train", "at least one training cell", pair(r.num_train));
  }
  c.require(r.det_m <= r.cpi_per_frame,
            {{"radar", "det_m", "<= cpi_per_frame = " + std::to_string(r.cpi_per_frame) + " (M of N)", std::to_string(r.det_m)},
             {"radar", "cpi_per_frame", ">= det_m = " + std::to_string(r.det_m) + " (M of N)", std::to_string(r.cpi_per_frame)}});
  c.require(r.search_sector_deg[0] < r.search_sector_deg[1], "radar", "search_sector", "[min, max] with min < max",
            "[" + num(r.search_sector_deg[0]) + ", " + num(r.search_sector_deg[1]) + "]");

  // Targets: each on its own, then against each other and the units.
  const auto targets = scene_targets(s);
  const bool many = targets.size() > 1;
  // Several targets are synthesised per element (sim/echo_model.hpp), which
  // needs an array.
  c.require(!many || r.n_ant >= 2, "radar", "n_ant",
            ">= 2 with " + std::to_string(targets.size()) + " targets (each target's echo is synthesised per element)",
            std::to_string(r.n_ant));
  for (std::size_t i = 0; i < targets.size(); ++i) {
    const std::string label = many ? "target[" + std::to_string(i) + "]" : "target";
    validate_target(many ? c.about(" of target \"" + targets[i].name + "\"") : c, targets[i], label);
  }
  // Simulation options.
  const double cpi_s = grid.cpi_s;
  {
    const std::string expected = "0 or >= cpi_per_frame * n_p / prf = " + num(r.cpi_per_frame * cpi_s) + " s";
    const std::string got = "frame_time = " + num(m.frame_time) + " s";
    c.require(m.frame_time == 0 || m.frame_time >= r.cpi_per_frame * cpi_s * (1 - 1e-12),
              {{"simulation", "frame_time", expected, num(m.frame_time)}, {"radar", "cpi_per_frame", expected, got},
               {"radar", "n_p", expected, got}, {"radar", "prf", expected, got}});
  }
  // The frame period and count the run will have (sim/frame_clock.cpp reads the same).
  const double frame_s = grid.frame_s;
  const double frames = grid.frames;
  c.require(frames <= kMaxFrames,
            {{"multi", "simulation_time", "at most " + num(kMaxFrames) + " frames of " + num(frame_s) + " s (" +
                                              num(kMaxFrames * frame_s) + " s)", num(u.simulation_time)},
             {"simulation", "frame_time", "at most " + num(kMaxFrames) + " frames in simulation_time = " + num(u.simulation_time) + " s", num(m.frame_time)}});
  // Jitter in (-J, J) keeps a unit's frames in time order only if 2 J < the
  // frame period (the tracker refuses a frame earlier than the one before).
  c.require(2 * u.timing_jitter < frame_s,
            {{"multi", "timing_jitter", "< half the frame period, " + num(0.5 * frame_s) + " s, so a unit's frames stay in time order", num(u.timing_jitter)},
             {"simulation", "frame_time", "> 2 timing_jitter = " + num(2 * u.timing_jitter) + " s so a unit's frames stay in time order", num(m.frame_time)}});
  if (m.save_mat || m.save_figs)
    c.require(m.saved_frame < frames,
              {{"simulation", "saved_frame", "< the " + num(frames) + " frames of the run (run.h5 holds this frame's cubes)", std::to_string(m.saved_frame)},
               {"multi", "simulation_time", "long enough for saved_frame = " + std::to_string(m.saved_frame) + " (it gives " + num(frames) + " frame(s))", num(u.simulation_time)}});
  // A key that needs another names the one missing.
  c.require(!m.save_figs || !m.save_format.empty(), "simulation", "save_format", "at least one format with save_figs",
            "[]");
  c.require(!m.send_alert || !m.alert_address.empty(), "simulation", "alert_address",
            "an e-mail address with send_alert", "\"\"");
  c.require(m.saved_unit < u.num_receivers,
            {{"simulation", "saved_unit", "< num_receivers = " + std::to_string(u.num_receivers), std::to_string(m.saved_unit)},
             {"multi", "num_receivers", "> saved_unit = " + std::to_string(m.saved_unit), std::to_string(u.num_receivers)}});
  bool name_ok = !m.filename.empty();
  for (char ch : m.filename)
    name_ok = name_ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.');
  const std::string shown = m.filename.size() > 40 ? m.filename.substr(0, 40) + "..." : m.filename;
  c.require(name_ok, "simulation", "filename", "a name of letters, digits, '_', '-' or '.'", "\"" + shown + "\"");
  // The directory name gets "_<timestamp>_<n>" (23 characters at most) and
  // must fit NAME_MAX = 255 bytes.
  c.require(m.filename.size() <= kMaxFilenameChars, "simulation", "filename",
            "at most " + std::to_string(kMaxFilenameChars) + " characters (the run directory name must fit 255)",
            std::to_string(m.filename.size()) + " characters");
  if (!m.server_IP.empty()) {
    auto colon = m.server_IP.rfind(':');
    bool ok = colon != std::string::npos && colon > 0 && colon + 1 < m.server_IP.size();
    for (std::size_t i = colon + 1; ok && i < m.server_IP.size(); ++i)
      ok = std::isdigit(static_cast<unsigned char>(m.server_IP[i])) != 0;
    ok = ok && m.server_IP.size() - colon - 1 <= 5 && std::stoi(m.server_IP.substr(colon + 1)) >= 1 &&
         std::stoi(m.server_IP.substr(colon + 1)) <= 65535;
    c.require(ok, "simulation", "server_IP", "host:port with a port of 1 to 65535", "\"" + m.server_IP + "\"");
  }
  validate_target_geometry(c, s, targets, grid);  // after the frame count is known to be sane
  validate_fixed_point(s, where);
}

}  // namespace semta::scenario
