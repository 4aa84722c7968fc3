#include "io/sigmf_scene.hpp"

#include <algorithm>
#include <cctype>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "scenario/loader.hpp"
#include "scenario/schema.hpp"

namespace semta::io {
namespace {

template <class... F>
struct Visitor : F... {
  using F::operator()...;
};
template <class... F>
Visitor(F...) -> Visitor<F...>;

nlohmann::json field_json(const scenario::FieldRef& field) {
  return std::visit(
      Visitor{[](double* v) { return nlohmann::json(*v); },
              [](std::optional<double>* v) { return *v ? nlohmann::json(**v) : nlohmann::json("auto"); },
              [](int* v) { return nlohmann::json(*v); },
              [](std::int64_t* v) { return nlohmann::json(*v); }, [](bool* v) { return nlohmann::json(*v); },
              [](std::string* v) { return nlohmann::json(*v); },
              [](std::span<double> v) { return nlohmann::json(std::vector<double>(v.begin(), v.end())); },
              [](std::span<int> v) { return nlohmann::json(std::vector<int>(v.begin(), v.end())); },
              [](const scenario::ChoiceRef& c) { return nlohmann::json(std::string(c.names[c.get()])); },
              [](const scenario::ChoiceListRef& c) {
                auto a = nlohmann::json::array();
                for (auto i : c.get()) a.push_back(std::string(c.names[i]));
                return a;
              },
              [](std::vector<scenario::Waypoint>* w) {
                auto a = nlohmann::json::array();
                for (const auto& p : *w) a.push_back({p.t_s, p.position_m[0], p.position_m[1], p.position_m[2]});
                return a;
              }},
      field);
}

// A JSON value as TOML: JSON strings, numbers (nlohmann writes the shortest
// text that reads back to the same double), booleans and arrays of them are
// TOML values as written.
std::string toml_value(const nlohmann::json& v, const std::string& where) {
  if (v.is_array()) {
    std::string s = "[";
    for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + toml_value(v[i], where);
    return s + "]";
  }
  if (v.is_number_float()) {
    std::string s = v.dump();
    if (s.find_first_of(".eE") == std::string::npos) s += ".0";  // TOML floats need a fraction or exponent
    return s;
  }
  if (v.is_string() || v.is_boolean() || v.is_number()) return v.dump();
  throw ConfigError(where + ": expected a number, string, boolean or array, got " + std::string(v.type_name()));
}

// Section and key names as TOML bare keys (sections dotted), so that a
// name cannot smuggle other TOML into the text.
void require_name(const std::string& name, bool dotted, const std::string& where) {
  const bool ok = !name.empty() && name.size() <= 64 && std::all_of(name.begin(), name.end(), [&](char c) {
    return std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || (dotted && c == '.');
  });
  if (!ok) throw ConfigError(where + ": expected a scene " + (dotted ? "section" : "key") + " name, got \"" +
                             name.substr(0, 40) + "\"");
}

}  // namespace

// The targets after the first of a several-target scene go in sections
// "target[i]", "target[i].rcs", "target[i].trajectory" (i from 1), which
// scene_from_json turns back into [[target]] tables.
nlohmann::json scene_json(const scenario::Scene& scene) {
  scenario::Scene copy = scene;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : scenario::bind_schema(copy)) j[k.section][k.name] = field_json(k.field);
  for (std::size_t i = 0; i < scene.more_targets.size(); ++i) {
    scenario::Scene one = scene;
    one.target_name = scene.more_targets[i].name;
    one.rcs = scene.more_targets[i].rcs;
    one.trajectory = scene.more_targets[i].trajectory;
    const std::string label = "target[" + std::to_string(i + 1) + "]";
    for (const auto& k : scenario::bind_schema(one))
      if (scenario::is_target_section(k.section))
        j[label + k.section.substr(std::string("target").size())][k.name] = field_json(k.field);
  }
  return j;
}

scenario::Scene scene_from_json(const nlohmann::json& object, const std::string& source,
                                const std::vector<std::string>& overrides) {
  if (!object.is_object()) throw ConfigError(source + ": semta:scene: expected an object of sections");
  std::ostringstream toml;
  // Targets: "target", "target.rcs", ... of the first, "target[i]..." of the others.
  std::map<int, std::vector<std::pair<std::string, const nlohmann::json*>>> targets;
  for (const auto& [section, keys] : object.items()) {
    if (!keys.is_object())
      throw ConfigError(source + ": semta:scene." + section + ": expected an object of keys, got " +
                        std::string(keys.type_name()));
    int target = -1;
    std::string sub = section;
    if (section == "target" || section.rfind("target.", 0) == 0) {
      target = 0;
    } else if (section.rfind("target[", 0) == 0) {
      const auto close = section.find(']');
      const std::string digits = close == std::string::npos ? "" : section.substr(7, close - 7);
      if (digits.empty() || digits.size() > 4 || !std::all_of(digits.begin(), digits.end(), [](unsigned char c) {
            return std::isdigit(c) != 0;
          }))
        throw ConfigError(source + ": semta:scene: expected target[i] with a target index, got \"" +
                          section.substr(0, 40) + "\"");
      target = std::stoi(digits);
      sub = "target" + section.substr(close + 1);
    }
    require_name(sub, true, source + ": semta:scene");
    if (target >= 0) {
      targets[target].push_back({sub, &keys});
      continue;
    }
    toml << "[" << section << "]\n";
    for (const auto& [key, value] : keys.items()) {
      require_name(key, false, source + ": semta:scene." + section);
      toml << key << " = " << toml_value(value, source + ": semta:scene." + section + "." + key) << "\n";
    }
  }
  const bool many = targets.size() > 1;
  for (const auto& [index, sections] : targets) {
    if (many) toml << "[[target]]\n";
    // [target] keys first: after a [target.rcs] header they would land in it.
    for (int pass = 0; pass < 2; ++pass)
      for (const auto& [sub, keys] : sections) {
        if ((sub == "target") != (pass == 0)) continue;
        if (sub != "target" || !many) toml << "[" << sub << "]\n";
        for (const auto& [key, value] : keys->items()) {
          require_name(key, false, source + ": semta:scene." + sub);
          toml << key << " = " << toml_value(value, source + ": semta:scene." + sub + "." + key) << "\n";
        }
      }
  }
  return scenario::parse_scene(toml.str(), source + " (semta:scene)", overrides);
}

}  // namespace semta::io
