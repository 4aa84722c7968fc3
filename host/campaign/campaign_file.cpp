#include "campaign/campaign_file.hpp"

#include <algorithm>
#include <cstdio>
#include <set>
#include <sstream>
#include <toml++/toml.h>

#include "core/errors.hpp"
#include "core/small_file.hpp"
#include "scenario/loader.hpp"

namespace semta::campaign {
namespace {

// Keys every trial sets itself: a trial writes no run directory and sends no mail.
const std::vector<std::string> kTrialOwned = {"simulation.save_mat=false", "simulation.save_figs=false",
                                              "simulation.send_alert=false", "simulation.readout=false"};

class Reader {
 public:
  Reader(std::string source) : source_(std::move(source)) {}

  [[noreturn]] void fail(const toml::node* at, const std::string& key, const std::string& what) const {
    std::string where = source_;
    if (at && at->source().begin.line > 0) where += ":" + std::to_string(at->source().begin.line);
    throw ConfigError(where + ": " + key + ": " + what);
  }

  void only_keys(const toml::table& t, const std::string& section, const std::set<std::string>& allowed) const {
    for (const auto& [k, v] : t)
      if (!allowed.count(std::string(k.str())))
        fail(&v, section.empty() ? std::string(k.str()) : section + "." + std::string(k.str()),
             "unknown key (expected one of the documented campaign keys)");
  }

  std::string string(const toml::table& t, const std::string& section, const std::string& key,
                     const std::string& fallback) const {
    const auto* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_string()) fail(n, section + "." + key, "expected a string");
    return std::string(**n->as_string());
  }

  std::int64_t integer(const toml::table& t, const std::string& section, const std::string& key, std::int64_t lo,
                       std::int64_t hi, std::int64_t fallback) const {
    const auto* n = t.get(key);
    if (!n) return fallback;
    if (!n->is_integer()) fail(n, section + "." + key, "expected an integer");
    const auto v = **n->as_integer();
    if (v < lo || v > hi)
      fail(n, section + "." + key, "expected " + std::to_string(lo) + " to " + std::to_string(hi) + ", got " +
                                       std::to_string(v));
    return v;
  }

  std::vector<std::string> overrides(const toml::table& t, const std::string& section) const {
    std::vector<std::string> out;
    const auto* n = t.get("set");
    if (!n) return out;
    const auto* a = n->as_array();
    if (!a) fail(n, section + ".set", "expected an array of \"section.key=value\" strings");
    for (const auto& e : *a) {
      if (!e.is_string()) fail(&e, section + ".set", "expected \"section.key=value\" strings");
      const std::string s(**e.as_string());
      const auto eq = s.find('=');
      if (eq == std::string::npos || eq == 0) fail(&e, section + ".set", "expected section.key=value, got \"" + s + "\"");
      const std::string key = s.substr(0, eq);
      if (key == "simulation.seed" || key == "simulation.trial")
        fail(&e, section + ".set", key + " belongs to the campaign (use campaign.seed; trials are numbered 0..trials-1)");
      out.push_back(s);
    }
    return out;
  }

 private:
  std::string source_;
};

// A TOML value as --set text: strings quoted, numbers and booleans as TOML writes them.
std::string quote(const std::string& s);

std::string value_text(const toml::node& n) {
  if (n.is_string()) return quote(std::string(**n.as_string()));
  std::ostringstream os;
  n.visit([&](const auto& v) { os << v; });
  return os.str();
}

// TOML basic-string escapes: a control character written raw would make the
// resolved campaign.toml unreadable to the resume that parses it back.
std::string quote(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    const auto u = static_cast<unsigned char>(c);
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (u < 0x20 || u == 0x7f) {
      char esc[8];
      std::snprintf(esc, sizeof esc, "\\u%04X", u);
      out += esc;
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string toml_array(const std::vector<std::string>& items, bool quoted) {
  std::string out = "[";
  for (std::size_t i = 0; i < items.size(); ++i) out += (i ? ", " : "") + (quoted ? quote(items[i]) : items[i]);
  return out + "]";
}

std::string shell_quote(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("'\\''") : std::string(1, c);
  return out + "'";
}

// At most 60 bytes of `s`, control characters as '?': safe inside one error line.
std::string printable(const std::string& s) {
  std::string out;
  for (char ch : s.substr(0, 60)) out += static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f ? '?' : ch;
  return s.size() > 60 ? out + "..." : out;
}

// The bounds of campaign_file.hpp, in integers that cannot overflow: each
// factor is at most kMaxCampaignPoints before it is multiplied.
void check_size(const Campaign& c, const Reader& r, const toml::table& root, const toml::table& ct) {
  long long points = static_cast<long long>(c.fidelity.size());
  for (const auto& a : c.sweep) {
    points *= static_cast<long long>(a.values.size());
    if (points > kMaxCampaignPoints)
      r.fail(root.get("sweep"), "sweep",
             "the sweep axes and fidelity points make more than " + std::to_string(kMaxCampaignPoints) +
                 " points (expected at most that many)");
  }
  if (points > kMaxCampaignPoints)
    r.fail(root.get("fidelity"), "fidelity",
           std::to_string(points) + " points: expected at most " + std::to_string(kMaxCampaignPoints));
  std::size_t per_point = c.overrides.size() + c.sweep.size() + kTrialOwned.size();
  std::size_t most_fidelity = 0;
  for (const auto& f : c.fidelity) most_fidelity = std::max(most_fidelity, f.overrides.size());
  per_point += most_fidelity;  // each <= the file's size in bytes
  if (points * static_cast<long long>(per_point) > kMaxCampaignOverrides)
    r.fail(&ct, "campaign",
           std::to_string(points) + " point(s) x " + std::to_string(per_point) +
               " overrides each: expected at most " + std::to_string(kMaxCampaignOverrides) + " in all");
  const long long tasks = points * c.trials;  // <= 1e5 * 1e7
  if (tasks > kMaxCampaignTasks)
    r.fail(ct.get("trials"), "campaign.trials",
           std::to_string(points) + " point(s) x " + std::to_string(c.trials) + " trials = " + std::to_string(tasks) +
               " trials: expected at most " + std::to_string(kMaxCampaignTasks) + " in one campaign");
}

}  // namespace

Campaign parse_campaign(const std::string& text, const std::string& source, const std::filesystem::path& base_dir) {
  toml::table root;
  try {
    root = toml::parse(text, source);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source + ":" + std::to_string(e.source().begin.line) + ": " + std::string(e.description()));
  }
  const Reader r(source);
  r.only_keys(root, "", {"campaign", "sweep", "fidelity"});
  const auto* ct = root["campaign"].as_table();
  if (!ct) r.fail(nullptr, "campaign", "expected a [campaign] table");
  r.only_keys(*ct, "campaign", {"name", "scene", "set", "trials", "seed", "fft", "device", "batch"});

  Campaign c;
  c.name = r.string(*ct, "campaign", "name", std::filesystem::path(source).stem().string());
  // The name is the folder results/NAME: one plain path component, or the
  // campaign would write outside results/ (or into it, as "." does).
  if (c.name.empty() || c.name == "." || c.name == ".." || c.name.size() > kMaxCampaignNameBytes ||
      std::any_of(c.name.begin(), c.name.end(),
                  [](char ch) { return ch == '/' || ch == '\\' || static_cast<unsigned char>(ch) < 0x20 || ch == 0x7f; }))
    r.fail(ct->get("name"), "campaign.name",
           "expected a folder name of 1 to " + std::to_string(kMaxCampaignNameBytes) +
               " characters without '/', '\\' or control characters, and not \".\" or \"..\" (got \"" +
               printable(c.name) + "\")");
  c.scene = r.string(*ct, "campaign", "scene", "default");
  if (c.scene.empty()) r.fail(ct->get("scene"), "campaign.scene", "expected \"default\" or a scene file");
  if (c.scene != "default") {
    auto p = std::filesystem::path(c.scene);
    if (p.is_relative()) p = base_dir / p;
    p = std::filesystem::weakly_canonical(p);
    if (!std::filesystem::is_regular_file(p))
      r.fail(ct->get("scene"), "campaign.scene", "no such scene file: " + p.string());
    c.scene = p.string();
  }
  c.overrides = r.overrides(*ct, "campaign");
  if (!ct->get("trials")) r.fail(ct, "campaign.trials", "required: the number of trials per point");
  c.trials = static_cast<int>(r.integer(*ct, "campaign", "trials", 1, 10'000'000, 1));
  c.seed = static_cast<std::uint32_t>(r.integer(*ct, "campaign", "seed", 0, 4294967295LL, 1));
  c.fft = r.string(*ct, "campaign", "fft", "auto");
  if (c.fft != "auto" && c.fft != "vkfft" && c.fft != "clfft" && c.fft != "fftw")
    r.fail(ct->get("fft"), "campaign.fft", "expected auto, vkfft, clfft or fftw, got \"" + c.fft + "\"");
  c.device = r.string(*ct, "campaign", "device", "");
  c.batch = static_cast<int>(r.integer(*ct, "campaign", "batch", 1, kMaxCampaignBatch, 1));

  if (const auto* n = root.get("sweep")) {
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) r.fail(n, "sweep", "expected [[sweep]] tables");
    for (const auto& e : *arr) {
      const auto& t = *e.as_table();
      r.only_keys(t, "sweep", {"key", "values"});
      SweepAxis axis;
      axis.key = r.string(t, "sweep", "key", "");
      if (axis.key.empty() || axis.key.find('.') == std::string::npos)
        r.fail(&t, "sweep.key", "expected a section.key, e.g. \"target.rcs.ave_rcs\"");
      if (axis.key == "simulation.seed" || axis.key == "simulation.trial")
        r.fail(&t, "sweep.key", axis.key + " belongs to the campaign");
      const auto* vals = t.get("values") ? t.get("values")->as_array() : nullptr;
      if (!vals || vals->empty()) r.fail(&t, "sweep.values", "expected a non-empty array of values for " + axis.key);
      for (const auto& v : *vals) {
        if (v.is_table() || v.is_array()) r.fail(&v, "sweep.values", "expected plain values (numbers, strings, booleans)");
        axis.values.push_back(value_text(v));
      }
      for (const auto& other : c.sweep)
        if (other.key == axis.key) r.fail(&t, "sweep.key", axis.key + " is swept twice");
      c.sweep.push_back(std::move(axis));
    }
  }
  if (const auto* n = root.get("fidelity")) {
    const auto* arr = n->as_array();
    if (!arr || !arr->is_array_of_tables()) r.fail(n, "fidelity", "expected [[fidelity]] tables");
    for (const auto& e : *arr) {
      const auto& t = *e.as_table();
      r.only_keys(t, "fidelity", {"name", "set"});
      Fidelity f;
      f.name = r.string(t, "fidelity", "name", "");
      if (f.name.empty() || f.name.find_first_of(",\"\n") != std::string::npos)
        r.fail(&t, "fidelity.name", "expected a non-empty name without commas or quotes");
      for (const auto& other : c.fidelity)
        if (other.name == f.name) r.fail(&t, "fidelity.name", "\"" + f.name + "\" is used twice");
      f.overrides = r.overrides(t, "fidelity");
      c.fidelity.push_back(std::move(f));
    }
  }
  if (c.fidelity.empty()) c.fidelity.push_back({"base", {}});
  check_size(c, r, root, *ct);
  return c;
}

Campaign load_campaign_file(const std::filesystem::path& file) {
  const auto text = read_small_file(file, {"campaign file", kMaxCampaignFileBytes});
  return parse_campaign(text, file.string(), std::filesystem::absolute(file).parent_path());
}

std::string write_campaign_toml(const Campaign& c) {
  std::ostringstream os;
  os << "# The resolved campaign (semta campaign): every point is the base scene with the overrides\n"
        "# below, then the sweep values, then the fidelity's overrides; trial t runs with\n"
        "# simulation.seed = seed and simulation.trial = t.\n"
     << "[campaign]\n"
     << "name = " << quote(c.name) << "\n"
     << "scene = " << quote(c.scene) << "\n"
     << "set = " << toml_array(c.overrides, true) << "\n"
     << "trials = " << c.trials << "\n"
     << "seed = " << c.seed << "\n"
     << "fft = " << quote(c.fft) << "\n"
     << "device = " << quote(c.device) << "\n";
  for (const auto& a : c.sweep)
    os << "\n[[sweep]]\nkey = " << quote(a.key) << "\nvalues = " << toml_array(a.values, false) << "\n";
  for (const auto& f : c.fidelity)
    os << "\n[[fidelity]]\nname = " << quote(f.name) << "\nset = " << toml_array(f.overrides, true) << "\n";
  return os.str();
}

std::vector<Point> campaign_points(const Campaign& c) {
  std::vector<Point> points;
  std::vector<std::size_t> idx(c.sweep.size(), 0);
  const std::vector<Fidelity> fidelity = c.fidelity.empty() ? std::vector<Fidelity>{{"base", {}}} : c.fidelity;
  while (true) {
    for (const auto& f : fidelity) {
      Point p;
      p.index = static_cast<int>(points.size());
      p.fidelity = f.name;
      p.overrides = c.overrides;
      for (std::size_t a = 0; a < c.sweep.size(); ++a) {
        p.sweep_values.push_back(c.sweep[a].values[idx[a]]);
        p.overrides.push_back(c.sweep[a].key + "=" + c.sweep[a].values[idx[a]]);
      }
      p.overrides.insert(p.overrides.end(), f.overrides.begin(), f.overrides.end());
      p.overrides.insert(p.overrides.end(), kTrialOwned.begin(), kTrialOwned.end());
      points.push_back(std::move(p));
    }
    // Odometer over the axes, the last one fastest.
    int a = static_cast<int>(c.sweep.size()) - 1;
    while (a >= 0 && ++idx[a] == c.sweep[a].values.size()) idx[a--] = 0;
    if (a < 0) break;
  }
  return points;
}

std::vector<std::string> trial_overrides(const Campaign& c, const Point& p, int trial) {
  auto o = p.overrides;
  o.push_back("simulation.seed=" + std::to_string(c.seed));
  o.push_back("simulation.trial=" + std::to_string(trial));
  return o;
}

scenario::Scene trial_scene(const Campaign& c, const Point& p, int trial) {
  const auto o = trial_overrides(c, p, trial);
  try {
    return c.scene == "default" ? scenario::load_default_scene(o) : scenario::load_scene_file(c.scene, o);
  } catch (const ConfigError& e) {
    std::string sweep;
    for (std::size_t a = 0; a < c.sweep.size(); ++a)
      sweep += ", " + c.sweep[a].key + "=" + p.sweep_values[a];
    throw ConfigError("campaign " + c.name + ": point " + std::to_string(p.index) + " (fidelity " + p.fidelity +
                      sweep + "): " + e.what());
  }
}

std::vector<scenario::Scene> validate_points(const Campaign& c, const std::vector<Point>& points) {
  std::vector<scenario::Scene> scenes;
  scenes.reserve(points.size());
  for (const auto& p : points) scenes.push_back(trial_scene(c, p, 0));
  return scenes;
}

std::string replay_command(const Campaign& c, const Point& p, int trial) {
  std::string cmd = "semta run";
  if (c.scene != "default") cmd += " " + shell_quote(c.scene);
  for (const auto& o : trial_overrides(c, p, trial)) cmd += " --set " + shell_quote(o);
  if (c.fft != "auto") cmd += " --fft " + c.fft;
  if (!c.device.empty()) cmd += " --device " + shell_quote(c.device);
  return cmd;
}

}  // namespace semta::campaign
