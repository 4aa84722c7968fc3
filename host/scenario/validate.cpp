#include "scenario/validate.hpp"

#include <cmath>
#include <sstream>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "scenario/radar_grid.hpp"

namespace semta::scenario {
namespace {

std::string num(double v) {
  std::ostringstream os;
  os.precision(10);
  os << v;
  return os.str();
}

class Checker {
 public:
  explicit Checker(const Locations& w) : w_(w) {}

  void require(bool ok, const std::string& section, const std::string& key, const std::string& expected,
               const std::string& got) const {
    if (!ok) throw ConfigError(w_.of(section, key) + ": [" + section + "] " + key + ": expected " + expected + ", got " + got);
  }

 private:
  const Locations& w_;
};

}  // namespace

void validate_scene(const Scene& s, const Locations& where) {
  Checker c(where);
  const auto& r = s.radar;
  const auto& m = s.simulation;
  const auto& rcs = s.rcs;
  const auto& u = s.multi;

  // Waveform and sampling.
  c.require(r.f_s >= r.bw, "radar", "f_s", ">= bw = " + num(r.bw) + " Hz so the chirp is sampled without aliasing",
            num(r.f_s));
  c.require(r.t_p < 1.0 / r.prf, "radar", "t_p",
            "< 1/prf = " + num(1.0 / r.prf) + " s (the pulse must end before the next one)", num(r.t_p));
  const RadarGrid grid = radar_grid(r);
  c.require(r.t_p * r.f_s >= 2.0, "radar", "t_p", ">= 2 samples at f_s (t_p * f_s >= 2)", num(r.t_p));
  c.require(r.f_s / r.prf >= 4.0, "radar", "prf", "<= f_s / 4 so a PRI holds at least 4 samples", num(r.prf));
  const int samples_per_pri = grid.samples_per_pri;
  const double max_cube = static_cast<double>(samples_per_pri) * r.n_p * std::max(r.n_ant, 2);
  c.require(max_cube <= 268435456.0, "radar", "n_p",
            "a CPI of at most 2^28 complex samples (n_ant * n_p * f_s/prf)", num(r.n_p));
  c.require(r.bw * r.t_p >= 1.0, "radar", "bw", ">= 1/t_p (time-bandwidth product >= 1)", num(r.bw));

  // Array.
  const double lambda = grid.lambda_m;
  const double d = grid.element_spacing_m;
  c.require(d <= lambda, "radar", "element_spacing",
            "<= one wavelength (" + num(lambda) + " m) to keep grating lobes out of visible space", num(d));
  if (r.n_ant >= 2) {
    // Uniform ULA, 3-dB beamwidth at broadside: 2 asin(0.4429 lambda / (N d)).
    const double arg = 0.4429 * lambda / (r.n_ant * d);
    const double array_bw_deg = arg < 1 ? rad_to_deg(2 * std::asin(arg)) : 180.0;
    c.require(std::abs(r.beamwidth_deg - array_bw_deg) <= 0.25 * array_bw_deg, "radar", "beamwidth",
              "within 25% of the " + num(array_bw_deg) + " deg that n_ant = " + std::to_string(r.n_ant) +
                  " elements at " + num(d) + " m give",
              num(r.beamwidth_deg));
  }

  // Detection.
  const double unambiguous_m = grid.unambiguous_range_m;
  const double window_end_m = grid.window_end_m;
  c.require(r.rng_limits[0] < r.rng_limits[1], "radar", "rng_limits", "[min, max] with min < max",
            "[" + num(r.rng_limits[0]) + ", " + num(r.rng_limits[1]) + "]");
  c.require(r.rng_limits[1] <= std::min(unambiguous_m, window_end_m), "radar", "rng_limits",
            "max <= the unambiguous range c/(2 prf) = " + num(std::min(unambiguous_m, window_end_m)) + " m",
            num(r.rng_limits[1]));
  const int window_range = 2 * (r.num_guard[0] + r.num_train[0]) + 1;
  const int window_doppler = 2 * (r.num_guard[1] + r.num_train[1]) + 1;
  if (r.detect_type == Detector::cfar) {
    c.require(window_doppler <= r.n_p, "radar", "num_train",
              "a CFAR window of at most n_p = " + std::to_string(r.n_p) + " Doppler cells (2 (guard + train) + 1)",
              std::to_string(window_doppler) + " Doppler cells");
    c.require(window_range <= samples_per_pri, "radar", "num_train",
              "a CFAR window of at most " + std::to_string(samples_per_pri) + " range cells",
              std::to_string(window_range) + " range cells");
    c.require(r.num_train[0] + r.num_train[1] > 0, "radar", "num_train", "at least one training cell", "[0, 0]");
  }
  c.require(r.det_m <= r.cpi_per_frame, "radar", "det_m",
            "<= cpi_per_frame = " + std::to_string(r.cpi_per_frame) + " (M of N)", std::to_string(r.det_m));
  c.require(r.search_sector_deg[0] < r.search_sector_deg[1], "radar", "search_sector", "[min, max] with min < max",
            "[" + num(r.search_sector_deg[0]) + ", " + num(r.search_sector_deg[1]) + "]");

  // Target.
  if (rcs.rcs_model == RcsModelType::model && rcs.specular_on) {
    c.require(rcs.theta_ave_deg < rcs.theta_zero_deg, "target.rcs", "theta_ave",
              "< theta_zero = " + num(rcs.theta_zero_deg) + " deg (the specular lobe falls away from broadside)",
              num(rcs.theta_ave_deg));
    c.require(rcs.peak_rcs_dbsm > rcs.ave_rcs_dbsm, "target.rcs", "peak_rcs",
              "> ave_rcs = " + num(rcs.ave_rcs_dbsm) + " dBsm", num(rcs.peak_rcs_dbsm));
    c.require(rcs.ave_rcs_dbsm > 0, "target.rcs", "ave_rcs",
              "> 0 dBsm with specular_on (the specular lobe passes ave_rcs at theta_ave and 0 dBsm at theta_zero)",
              num(rcs.ave_rcs_dbsm));
  }
  c.require(rcs.freq[0] < rcs.freq[1], "target.rcs", "freq", "[min, max] with min < max",
            "[" + num(rcs.freq[0]) + ", " + num(rcs.freq[1]) + "]");

  // Simulation options.
  const double cpi_s = grid.cpi_s;
  c.require(m.frame_time == 0 || m.frame_time >= r.cpi_per_frame * cpi_s * (1 - 1e-12), "simulation", "frame_time",
            "0 or >= cpi_per_frame * n_p / prf = " + num(r.cpi_per_frame * cpi_s) + " s", num(m.frame_time));
  c.require(!m.save_figs || !m.save_format.empty(), "simulation", "save_format", "at least one format with save_figs",
            "[]");
  c.require(!m.send_alert || !m.alert_address.empty(), "simulation", "alert_address",
            "an e-mail address with send_alert", "\"\"");
  c.require(m.saved_unit < u.num_receivers, "simulation", "saved_unit",
            "< num_receivers = " + std::to_string(u.num_receivers), std::to_string(m.saved_unit));
  bool name_ok = !m.filename.empty();
  for (char ch : m.filename)
    name_ok = name_ok && (std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-' || ch == '.');
  c.require(name_ok, "simulation", "filename", "a name of letters, digits, '_', '-' or '.'", "\"" + m.filename + "\"");
  if (!m.server_IP.empty()) {
    auto colon = m.server_IP.rfind(':');
    bool ok = colon != std::string::npos && colon > 0 && colon + 1 < m.server_IP.size();
    for (std::size_t i = colon + 1; ok && i < m.server_IP.size(); ++i)
      ok = std::isdigit(static_cast<unsigned char>(m.server_IP[i])) != 0;
    c.require(ok, "simulation", "server_IP", "host:port", "\"" + m.server_IP + "\"");
  }
}

}  // namespace semta::scenario
