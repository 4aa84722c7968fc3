#include "sim/detection_curves.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <sstream>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/hash.hpp"
#include "core/numeric_csv.hpp"
#include "scenario/writer.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::sim {
namespace {

// The keys of RadarIdentity (DetectionCurves' header comment says why these).
constexpr std::array<std::string_view, 23> kIdentityKeys = {
    "f_c",     "f_s",          "t_p",          "bw",          "prf",       "n_p",       "n_ant",      "element_spacing",
    "beamwidth", "mono_coeff", "phase_bits",   "r_win",       "d_win",     "r_win_sll_db", "d_win_sll_db",
    "taylor_nbar", "detect_type", "thresh",   "Pfa",         "num_guard", "num_train", "rng_limits", "det_m"};
constexpr std::string_view kCpiKey = "cpi_per_frame";

std::string_view trim(std::string_view s) {
  const auto a = s.find_first_not_of(" \t\r");
  if (a == std::string_view::npos) return {};
  const auto b = s.find_last_not_of(" \t\r");
  return s.substr(a, b - a + 1);
}

bool is_identity_key(std::string_view k) {
  if (k == kCpiKey) return true;
  for (auto id : kIdentityKeys)
    if (id == k) return true;
  return false;
}

std::string read_file(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read curve file " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("error reading curve file " + file.string());
  return text.str();
}

struct HeaderRadar {
  std::string hash;
  std::size_t hash_line = 0;
  std::map<std::string, std::string> keys;
};

HeaderRadar header_radar(std::string_view text) {
  HeaderRadar h;
  std::size_t n = 0;
  while (!text.empty()) {
    const auto nl = text.find('\n');
    const auto line = trim(text.substr(0, nl));
    text.remove_prefix(nl == std::string_view::npos ? text.size() : nl + 1);
    ++n;
    if (line.empty() || line.front() != '#') continue;
    const auto body = trim(line.substr(1));
    if (body.rfind("radar_hash:", 0) == 0) {
      h.hash = std::string(trim(body.substr(11)));
      h.hash_line = n;
    } else if (body.rfind("radar.", 0) == 0) {
      const auto eq = body.find(" = ");
      if (eq != std::string_view::npos) h.keys[std::string(body.substr(0, eq))] = std::string(trim(body.substr(eq + 3)));
    }
  }
  return h;
}

// A curve of `column` against snr_db over the rows of one integration type,
// the SNR axis checked to increase with the offending line named.
PiecewiseLinear group_curve(const NumericCsv& t, CurveIntegration which, std::string_view column, double lo, double hi) {
  const auto& integration = t.column("integration");
  const auto& snr = t.column("snr_db");
  const auto& values = t.column(column);
  std::vector<double> x, y;
  std::size_t previous_row = 0;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    if (integration[r] != 0 && integration[r] != 1)
      throw InputError(t.source() + ":" + std::to_string(t.line(r)) +
                       ": column 'integration': expected 0 (search) or 1 (track), found " + std::to_string(integration[r]));
    if (static_cast<int>(integration[r]) != static_cast<int>(which)) continue;
    if (!x.empty() && !(snr[r] > x.back()))
      throw InputError(t.source() + ":" + std::to_string(t.line(r)) +
                       ": column 'snr_db': expected the SNR axis to increase within integration " +
                       std::to_string(static_cast<int>(which)) + ", found " + std::to_string(snr[r]) + " after " +
                       std::to_string(x.back()) + " (line " + std::to_string(t.line(previous_row)) + ")");
    if (!(values[r] >= lo && values[r] <= hi))
      throw InputError(t.source() + ":" + std::to_string(t.line(r)) + ": column '" + std::string(column) +
                       "': expected a value in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], found " +
                       std::to_string(values[r]));
    x.push_back(snr[r]);
    y.push_back(values[r]);
    previous_row = r;
  }
  if (x.empty())
    throw InputError(t.source() + ": expected rows for integration " + std::to_string(static_cast<int>(which)) +
                     " (" + (which == CurveIntegration::search ? "search" : "track") + "), found none");
  return PiecewiseLinear(std::move(x), std::move(y), t.source() + ": " + std::string(column));
}

// Files with one row per integration, 0 (search) and 1 (track):
// false_measurements.csv and angle_integration.csv. Checks each row's
// integration (0 or 1, each once) and hands the row to `read_row(r, i)`.
template <class ReadRow>
void read_integration_rows(const NumericCsv& t, const std::vector<double>& integration, ReadRow read_row) {
  bool seen[2] = {false, false};
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double i = integration[r];
    if ((i != 0 && i != 1) || seen[static_cast<int>(i)])
      throw InputError(t.source() + ":" + std::to_string(t.line(r)) +
                       ": column 'integration': expected one row each for 0 (search) and 1 (track), found " +
                       std::to_string(i));
    read_row(r, static_cast<int>(i));
    seen[static_cast<int>(i)] = true;
  }
  if (!seen[0] || !seen[1])
    throw InputError(t.source() + ": expected one row each for integration 0 (search) and 1 (track)");
}

}  // namespace

RadarIdentity RadarIdentity::of(const scenario::Scene& scene) {
  scenario::Scene radar_only;
  radar_only.radar = scene.radar;
  const std::string text = scenario::write_scene_toml(radar_only, "");
  RadarIdentity id;
  std::string_view rest(text);
  bool in_radar = false;
  while (!rest.empty()) {
    const auto nl = rest.find('\n');
    const auto line = trim(rest.substr(0, nl));
    rest.remove_prefix(nl == std::string_view::npos ? rest.size() : nl + 1);
    if (line.empty() || line.front() == '#') continue;
    if (line.front() == '[') {
      in_radar = line == "[radar]";
      continue;
    }
    if (!in_radar) continue;
    const auto eq = line.find('=');
    if (eq == std::string_view::npos) continue;
    const auto key = trim(line.substr(0, eq));
    if (is_identity_key(key)) id.keys["radar." + std::string(key)] = std::string(trim(line.substr(eq + 1)));
  }
  // mono_coeff as the radar uses it: "auto" and the same number given are one radar.
  std::ostringstream mono;
  mono.precision(6);
  mono << derive_radar(scene).mono_coeff;
  id.keys["radar.mono_coeff"] = mono.str();
  return id;
}

std::string RadarIdentity::hash() const {
  std::uint64_t h = fnv1a64("semta radar identity 1");
  for (const auto& [k, v] : keys) h = fnv1a64(k + "=" + v + "\n", h);
  return hex64(h);
}

std::string RadarIdentity::header() const {
  std::string s = "# radar_hash: " + hash() + "\n";
  for (const auto& [k, v] : keys) s += "# " + k + " = " + v + "\n";
  return s;
}

void check_radar_header(std::string_view text, const std::string& source, const RadarIdentity& scene_radar) {
  const auto h = header_radar(text);
  if (h.hash.empty())
    throw InputError(source + ":1: expected a '# radar_hash:' line (the radar the curves were made for; "
                     "semta calibrate writes it)");
  if (h.hash == scene_radar.hash()) return;
  std::string differing;
  for (const auto& [k, v] : scene_radar.keys) {
    const auto it = h.keys.find(k);
    const std::string theirs = it == h.keys.end() ? "(absent)" : it->second;
    if (theirs != v) differing += (differing.empty() ? "" : ", ") + k + " = " + v + " (curves: " + theirs + ")";
  }
  if (differing.empty()) differing = "none of the listed keys; the radar_hash line does not match them";
  throw ConfigError(source + ":" + std::to_string(h.hash_line) + ": the curves were made for another radar (hash " +
                    h.hash + ", this scene " + scene_radar.hash() + "); differing: " + differing +
                    ". Run `semta calibrate SCENE --out DIR` and set simulation.curves = DIR");
}

DetectionCurves DetectionCurves::load(const std::filesystem::path& dir, const scenario::Scene& scene) {
  std::map<std::string, std::string> texts;
  std::string label;
  for (auto name : {kDetection, kMeasuredSnr, kFalse, kAngleOffset}) {
    if (dir.empty()) {
      const std::string embedded_name = "scenarios/curves/" + std::string(name);
      const auto text = semta::embedded::find(embedded_name);
      if (!text)
        throw ConfigError("[simulation] no_simulation = true: this build embeds no " + embedded_name +
                          " (run `semta calibrate` and set simulation.curves)");
      texts[std::string(name)] = std::string(*text);
      label = "scenarios/curves";
    } else {
      texts[std::string(name)] = read_file(dir / std::string(name));
      label = dir.string();
    }
  }
  // Optional (curve sets made before it): each integration's angle std relative to the pooled curve.
  if (dir.empty()) {
    if (const auto text = semta::embedded::find("scenarios/curves/" + std::string(kAngleIntegration)))
      texts[std::string(kAngleIntegration)] = std::string(*text);
  } else if (std::filesystem::exists(dir / std::string(kAngleIntegration))) {
    texts[std::string(kAngleIntegration)] = read_file(dir / std::string(kAngleIntegration));
  }
  return parse(texts, label, scene);
}

DetectionCurves DetectionCurves::parse(const std::map<std::string, std::string>& texts, const std::string& dir_label,
                                       const scenario::Scene& scene) {
  const auto identity = RadarIdentity::of(scene);
  auto text_of = [&](std::string_view name) -> const std::string& {
    const auto it = texts.find(std::string(name));
    if (it == texts.end()) throw InputError(dir_label + ": no " + std::string(name));
    return it->second;
  };
  DetectionCurves c;
  c.source_ = dir_label;
  const auto source = [&](std::string_view name) { return dir_label + "/" + std::string(name); };
  {
    const auto& text = text_of(kDetection);
    check_radar_header(text, source(kDetection), identity);
    const auto t = NumericCsv::parse(text, source(kDetection));
    for (auto col : {"integration", "snr_db", "pd", "pd_ci95", "frames"}) (void)t.column(col);
    for (auto i : {CurveIntegration::search, CurveIntegration::track})
      c.curves_[static_cast<int>(i)].pd = group_curve(t, i, "pd", 0.0, 1.0);
    // Older files have one false rate per integration only (false_measurements.csv).
    const bool per_snr = std::find(t.columns().begin(), t.columns().end(), "false_per_frame") != t.columns().end();
    for (auto i : {CurveIntegration::search, CurveIntegration::track})
      if (per_snr) c.curves_[static_cast<int>(i)].false_rate = group_curve(t, i, "false_per_frame", 0.0, 1e6);
  }
  {
    const auto& text = text_of(kMeasuredSnr);
    check_radar_header(text, source(kMeasuredSnr), identity);
    const auto t = NumericCsv::parse(text, source(kMeasuredSnr));
    for (auto col : {"integration", "snr_db", "gain_db", "spread_db", "cells", "detections"}) (void)t.column(col);
    for (auto i : {CurveIntegration::search, CurveIntegration::track}) {
      auto& g = c.curves_[static_cast<int>(i)];
      g.gain = group_curve(t, i, "gain_db", -100.0, 100.0);
      g.spread = group_curve(t, i, "spread_db", 0.0, 100.0);
      g.cells = group_curve(t, i, "cells", 1.0, 1e6);
    }
  }
  {
    const auto& text = text_of(kFalse);
    check_radar_header(text, source(kFalse), identity);
    const auto t = NumericCsv::parse(text, source(kFalse));
    const auto& integration = t.column("integration");
    const auto& rate = t.column("per_frame");
    const auto& snr = t.column("snr_db");
    const auto& noise = t.column("noise_db");
    (void)t.column("per_frame_ci95");
    (void)t.column("frames");
    read_integration_rows(t, integration, [&](std::size_t r, int i) {
      if (!(rate[r] >= 0))
        throw InputError(source(kFalse) + ":" + std::to_string(t.line(r)) +
                         ": column 'per_frame': expected a rate >= 0, found " + std::to_string(rate[r]));
      c.false_[i] = {rate[r], snr[r], noise[r]};
    });
  }
  {
    const auto& text = text_of(kAngleOffset);
    check_radar_header(text, source(kAngleOffset), identity);
    const auto t = NumericCsv::parse(text, source(kAngleOffset));
    const auto& offset = t.column("offset_beamwidths");
    const auto& ratio = t.column("std_ratio");
    (void)t.column("std_ratio_ci95");
    (void)t.column("samples");
    if (t.rows() == 0) throw InputError(source(kAngleOffset) + ": expected at least one row, found none");
    std::vector<double> x, y;
    for (std::size_t r = 0; r < t.rows(); ++r) {
      if (!x.empty() && !(offset[r] > x.back()))
        throw InputError(source(kAngleOffset) + ":" + std::to_string(t.line(r)) +
                         ": column 'offset_beamwidths': expected the offset axis to increase, found " +
                         std::to_string(offset[r]) + " after " + std::to_string(x.back()));
      if (!(ratio[r] > 0))
        throw InputError(source(kAngleOffset) + ":" + std::to_string(t.line(r)) +
                         ": column 'std_ratio': expected a ratio > 0, found " + std::to_string(ratio[r]));
      x.push_back(offset[r]);
      y.push_back(ratio[r] / ratio[0]);
    }
    c.angle_factor_ = PiecewiseLinear(std::move(x), std::move(y), source(kAngleOffset));
  }
  if (const auto it = texts.find(std::string(kAngleIntegration)); it != texts.end()) {
    const auto& text = it->second;
    check_radar_header(text, source(kAngleIntegration), identity);
    const auto t = NumericCsv::parse(text, source(kAngleIntegration));
    const auto& integration = t.column("integration");
    const auto& ratio = t.column("std_ratio");
    (void)t.column("std_ratio_ci95");
    (void)t.column("samples");
    read_integration_rows(t, integration, [&](std::size_t r, int i) {
      if (!(ratio[r] > 0))
        throw InputError(source(kAngleIntegration) + ":" + std::to_string(t.line(r)) +
                         ": column 'std_ratio': expected a ratio > 0, found " + std::to_string(ratio[r]));
      c.angle_integration_[i] = ratio[r];
    });
  }
  return c;
}

double DetectionCurves::angle_std_factor(double offset) const { return (*angle_factor_)(offset); }

double DetectionCurves::false_per_frame(CurveIntegration i, double snr) const {
  const auto& curve = curves_[static_cast<int>(i)].false_rate;
  return curve ? (*curve)(snr) : false_[static_cast<int>(i)].per_frame;
}

double DetectionCurves::pd(CurveIntegration i, double snr) const { return (*curves_[static_cast<int>(i)].pd)(snr); }
double DetectionCurves::snr_gain_db(CurveIntegration i, double snr) const {
  return (*curves_[static_cast<int>(i)].gain)(snr);
}
double DetectionCurves::snr_spread_db(CurveIntegration i, double snr) const {
  return (*curves_[static_cast<int>(i)].spread)(snr);
}
double DetectionCurves::cells(CurveIntegration i, double snr) const { return (*curves_[static_cast<int>(i)].cells)(snr); }

}  // namespace semta::sim
