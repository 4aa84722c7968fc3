#include "scenario/writer.hpp"

#include <charconv>
#include <sstream>

#include "scenario/limits_text.hpp"
#include "scenario/schema.hpp"

namespace semta::scenario {
namespace {

std::string real(double v) {
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  std::string s(buf, res.ptr);
  if (s.find_first_of(".eEn") == std::string::npos) s += ".0";  // stays a TOML float
  return s;
}

// A TOML basic string (named so that argument-dependent lookup never
// prefers std::quoted, whose overload for a non-const string binds better).
std::string toml_quoted(const std::string& v) {
  std::string s = "\"";
  for (char c : v) {
    if (c == '"' || c == '\\') s += '\\';
    s += c;
  }
  return s + "\"";
}

struct ValueText {
  std::string operator()(double* f) const { return real(*f); }
  std::string operator()(std::optional<double>* f) const { return *f ? real(**f) : toml_quoted("auto"); }
  std::string operator()(int* f) const { return std::to_string(*f); }
  std::string operator()(std::int64_t* f) const { return std::to_string(*f); }
  std::string operator()(bool* f) const { return *f ? "true" : "false"; }
  std::string operator()(std::string* f) const { return toml_quoted(*f); }
  std::string operator()(std::span<double> f) const {
    std::string s = "[";
    for (std::size_t i = 0; i < f.size(); ++i) s += (i ? ", " : "") + real(f[i]);
    return s + "]";
  }
  std::string operator()(std::span<int> f) const {
    std::string s = "[";
    for (std::size_t i = 0; i < f.size(); ++i) s += (i ? ", " : "") + std::to_string(f[i]);
    return s + "]";
  }
  std::string operator()(const ChoiceRef& f) const { return toml_quoted(std::string(f.names[f.get()])); }
  std::string operator()(const ChoiceListRef& f) const {
    const auto picked = f.get();
    std::string s = "[";
    for (std::size_t i = 0; i < picked.size(); ++i) s += (i ? ", " : "") + toml_quoted(std::string(f.names[picked[i]]));
    return s + "]";
  }
  std::string operator()(std::vector<Waypoint>* f) const {
    std::string s = "[";
    for (std::size_t i = 0; i < f->size(); ++i) {
      const auto& w = (*f)[i];
      s += std::string(i ? ", " : "") + "[" + real(w.t_s) + ", " + real(w.position_m[0]) + ", " + real(w.position_m[1]) +
           ", " + real(w.position_m[2]) + "]";
    }
    return s + "]";
  }
};

void write_section(std::ostringstream& os, const std::vector<KeySpec>& schema, const std::string& section,
                   const std::string& header) {
  os << "\n" << header << "\n";
  for (const auto& k : schema) {
    if (k.section != section) continue;
    os << "# " << k.doc;
    if (k.unit != "-") os << " [" << k.unit << "]";
    if (const auto bounds = limits_text(k.limits); !bounds.empty()) os << ", valid:" << bounds;
    if (!k.choices.empty()) {
      os << " {";
      for (std::size_t i = 0; i < k.choices.size(); ++i) os << (i ? ", " : "") << k.choices[i];
      os << "}";
    }
    if (k.added) os << " (added: not a seed parameter)";
    os << "\n" << k.name << " = " << std::visit(ValueText{}, k.field) << "\n";
  }
}

}  // namespace

std::string write_scene_toml(const Scene& scene_in, const std::string& header_comment) {
  Scene scene = scene_in;  // bind_schema needs mutable fields; nothing is changed
  const auto schema = bind_schema(scene);
  std::ostringstream os;
  std::istringstream header(header_comment);
  for (std::string line; std::getline(header, line);) os << "# " << line << "\n";
  // A one-target scene keeps the [target] form; several targets are written
  // as [[target]] tables, each followed by its own [target.rcs] and
  // [target.trajectory] (TOML's array of tables).
  const bool many = !scene.more_targets.empty();
  for (const auto& section : section_names()) {
    if (!is_target_section(section)) {
      write_section(os, schema, section, "[" + section + "]");
      continue;
    }
    if (section != "target") continue;  // the target sections are written together, once per target
    for (const auto& target : scene_targets(scene)) {
      Scene one = scene;
      one.target_name = target.name;
      one.rcs = target.rcs;
      one.trajectory = target.trajectory;
      const auto target_schema = bind_schema(one);
      for (const auto& sub : section_names())
        if (is_target_section(sub))
          write_section(os, target_schema, sub, sub == "target" && many ? "[[target]]" : "[" + sub + "]");
    }
  }
  return os.str();
}

}  // namespace semta::scenario
