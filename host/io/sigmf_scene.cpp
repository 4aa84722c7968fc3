#include "io/sigmf_scene.hpp"

#include <algorithm>
#include <cctype>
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

nlohmann::json scene_json(const scenario::Scene& scene) {
  scenario::Scene copy = scene;
  nlohmann::json j = nlohmann::json::object();
  for (const auto& k : scenario::bind_schema(copy)) j[k.section][k.name] = field_json(k.field);
  return j;
}

scenario::Scene scene_from_json(const nlohmann::json& object, const std::string& source,
                                const std::vector<std::string>& overrides) {
  if (!object.is_object()) throw ConfigError(source + ": semta:scene: expected an object of sections");
  std::ostringstream toml;
  for (const auto& [section, keys] : object.items()) {
    if (!keys.is_object())
      throw ConfigError(source + ": semta:scene." + section + ": expected an object of keys, got " +
                        std::string(keys.type_name()));
    require_name(section, true, source + ": semta:scene");
    toml << "[" << section << "]\n";
    for (const auto& [key, value] : keys.items()) {
      require_name(key, false, source + ": semta:scene." + section);
      toml << key << " = " << toml_value(value, source + ": semta:scene." + section + "." + key) << "\n";
    }
  }
  return scenario::parse_scene(toml.str(), source + " (semta:scene)", overrides);
}

}  // namespace semta::io
