#include "scenario/loader.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <toml++/toml.h>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/small_file.hpp"
#include "scenario/limits_text.hpp"
#include "scenario/locations.hpp"
#include "scenario/schema.hpp"
#include "scenario/text_match.hpp"
#include "scenario/validate.hpp"

namespace semta::scenario {
namespace {

std::string format_number(double v) {
  std::ostringstream os;
  os.precision(12);
  os << v;
  return os.str();
}

// "a number > 0 (Hz)" and the like, for messages.
std::string expectation(const KeySpec& spec, const Limits& l, const std::string& what) {
  std::string s = what + limits_text(l);
  if (spec.unit != "-" && spec.unit != "#" && spec.unit != "bool") s += " (" + spec.unit + ")";
  return s;
}

std::string expectation(const KeySpec& spec, const std::string& what) { return expectation(spec, spec.limits, what); }

// Messages are one line: control characters are escaped and long strings
// and arrays are cut, saying how long they were.
std::string one_line(const std::string& text, std::size_t max_chars = 60) {
  std::string s;
  for (unsigned char c : text.substr(0, max_chars)) {
    if (c == '\n') s += "\\n";
    else if (c == '\r') s += "\\r";
    else if (c == '\t') s += "\\t";
    else if (c < 0x20 || c == 0x7f) s += "\\x" + std::string(1, "0123456789abcdef"[c >> 4]) + "0123456789abcdef"[c & 15];
    else s += static_cast<char>(c);
  }
  if (text.size() > max_chars) s += "... (" + std::to_string(text.size()) + " characters)";
  return s;
}

std::string describe_node(const toml::node& n) {
  if (auto v = n.as_string()) return "\"" + one_line(v->get()) + "\"";
  if (auto v = n.as_integer()) return std::to_string(v->get());
  if (auto v = n.as_floating_point()) return format_number(v->get());
  if (auto v = n.as_boolean()) return v->get() ? "true" : "false";
  if (auto a = n.as_array()) {
    constexpr std::size_t kShown = 4;
    std::string s = "[";
    for (std::size_t i = 0; i < a->size() && i < kShown; ++i) s += (i ? ", " : "") + describe_node(*a->get(i));
    if (a->size() > kShown) s += ", ... (" + std::to_string(a->size()) + " elements)";
    return s + "]";
  }
  if (n.is_table()) return "a table";
  return "a date/time";
}

class Assigner {
 public:
  Assigner(const KeySpec& spec, const toml::node& node, std::string where)
      : spec_(spec), node_(node), where_(std::move(where)) {}

  void operator()(double* f) { *f = number(node_, "a number"); }
  void operator()(std::optional<double>* f) {
    if (auto s = node_.as_string()) {
      std::string word = s->get();
      for (auto& ch : word) ch = static_cast<char>(std::tolower(static_cast<unsigned char>(ch)));
      if (word != "auto") fail(expectation(spec_, "a number or \"auto\""), describe_node(node_));
      f->reset();
      return;
    }
    *f = number(node_, "a number or \"auto\"");
  }
  void operator()(int* f) { *f = static_cast<int>(integer(node_, "an integer", INT_MAX)); }
  void operator()(std::int64_t* f) { *f = integer(node_, "an integer"); }
  void operator()(bool* f) {
    auto b = node_.as_boolean();
    if (!b) fail("true or false", describe_node(node_));
    *f = b->get();
  }
  void operator()(std::string* f) {
    auto s = node_.as_string();
    if (!s) fail("a string", describe_node(node_));
    *f = s->get();
  }
  void operator()(const ChoiceRef& f) { f.set(choice(node_)); }
  void operator()(std::span<double> f) {
    const auto& a = array(f.size(), "numbers");
    for (std::size_t i = 0; i < f.size(); ++i) f[i] = number(*a.get(i), "an array of " + std::to_string(f.size()) + " numbers");
  }
  void operator()(std::span<int> f) {
    const auto& a = array(f.size(), "integers");
    for (std::size_t i = 0; i < f.size(); ++i)
      f[i] = static_cast<int>(integer(*a.get(i), "an array of " + std::to_string(f.size()) + " integers", INT_MAX));
  }
  void operator()(const ChoiceListRef& f) {
    auto a = node_.as_array();
    if (!a) fail("an array of strings", describe_node(node_));
    std::vector<std::size_t> picked;
    for (const auto& e : *a) picked.push_back(choice(e));
    f.set(picked);
  }
  void operator()(std::vector<Waypoint>* f) {
    const std::string what = "an array of [t, x, y, z] arrays of numbers";
    auto a = node_.as_array();
    if (!a) fail(expectation(spec_, what), describe_node(node_));
    f->clear();
    for (const auto& e : *a) {
      auto point = e.as_array();
      if (!point || point->size() != 4) fail(expectation(spec_, what), describe_node(e));
      Waypoint w;
      w.t_s = number(*point->get(0), what);
      for (std::size_t i = 0; i < 3; ++i) w.position_m[i] = number(*point->get(i + 1), what);
      f->push_back(w);
    }
  }

 private:
  [[noreturn]] void fail(const std::string& expected, const std::string& got) const {
    throw ConfigError(where_ + ": " + spec_.qualified() + ": expected " + expected + ", got " + got);
  }

  void check_limits(double v, const std::string& what) const {
    const auto& l = spec_.limits;
    bool ok = std::isfinite(v);
    if (l.min) ok = ok && (l.min_exclusive ? v > *l.min : v >= *l.min);
    if (l.max) ok = ok && (l.max_exclusive ? v < *l.max : v <= *l.max);
    if (!ok) fail(expectation(spec_, what), format_number(v));
  }

  double number(const toml::node& n, const std::string& what) const {
    double v = 0;
    if (auto f = n.as_floating_point()) v = f->get();
    else if (auto i = n.as_integer()) v = static_cast<double>(i->get());
    else fail(expectation(spec_, what), describe_node(n));
    check_limits(v, what);
    return v;
  }

  // Checked in 64 bits against the key's limits and, for a field narrower
  // than 64 bits, against what it can hold (`field_max`): 4294967360 is
  // refused, never wrapped to 64. long double holds every int64 exactly on
  // x86-64 and aarch64, so the comparison is exact.
  std::int64_t integer(const toml::node& n, const std::string& what,
                       std::int64_t field_max = std::numeric_limits<std::int64_t>::max()) const {
    auto i = n.as_integer();
    Limits l = spec_.limits;
    const double field_min = -static_cast<double>(field_max) - 1;
    if (!l.max || *l.max > static_cast<double>(field_max)) l = {l.min, static_cast<double>(field_max), l.min_exclusive, false};
    if (!l.min || *l.min < field_min) l = {field_min, l.max, false, l.max_exclusive};
    if (!i) fail(expectation(spec_, l, what), describe_node(n));
    const auto v = static_cast<long double>(i->get());
    bool ok = true;
    if (l.min) ok = ok && (l.min_exclusive ? v > *l.min : v >= *l.min);
    if (l.max) ok = ok && (l.max_exclusive ? v < *l.max : v <= *l.max);
    if (!ok) fail(expectation(spec_, l, what), std::to_string(i->get()));
    return i->get();
  }

  const toml::array& array(std::size_t n, const std::string& kind) const {
    auto a = node_.as_array();
    if (!a || a->size() != n) fail(expectation(spec_, "an array of " + std::to_string(n) + " " + kind), describe_node(node_));
    return *a;
  }

  // The index of the word among the key's choices (case-insensitive).
  std::size_t choice(const toml::node& n) const {
    auto s = n.as_string();
    if (!s) fail("one of " + join_choices(), describe_node(n));
    std::vector<std::string_view> names(spec_.choices.begin(), spec_.choices.end());
    if (auto i = choice_index(names, s->get())) return *i;
    fail("one of " + join_choices(), describe_node(n));
  }

  std::string join_choices() const {
    std::string s;
    for (std::size_t i = 0; i < spec_.choices.size(); ++i) s += (i ? ", " : "") + spec_.choices[i];
    return s;
  }

  const KeySpec& spec_;
  const toml::node& node_;
  std::string where_;
};

bool is_obsolete(const std::string& section, const std::string& key) {
  return std::any_of(obsolete_keys().begin(), obsolete_keys().end(),
                     [&](const ObsoleteKey& o) { return o.section == section && o.name == key; });
}

std::string obsolete_message(const std::string& section, const std::string& key) {
  return "[" + section + "] " + key + " was marked OBSOLETE in the original SEMTA and is not supported; remove it";
}

std::string where_of(const toml::node& node, const std::string& file, const std::map<const toml::node*, std::string>& overridden) {
  if (auto it = overridden.find(&node); it != overridden.end()) return it->second;
  if (node.source().begin.line > 0) return file + ":" + std::to_string(node.source().begin.line);
  return file;
}

toml::table* section_table(toml::table& root, const std::string& section, bool create) {
  toml::table* t = &root;
  std::size_t start = 0;
  while (start <= section.size()) {
    auto dot = section.find('.', start);
    std::string part = section.substr(start, dot == std::string::npos ? std::string::npos : dot - start);
    auto* next = t->get(part);
    if (!next) {
      if (!create) return nullptr;
      t->insert(part, toml::table{});
      next = t->get(part);
    }
    t = next->as_table();
    if (!t) return nullptr;
    if (dot == std::string::npos) break;
    start = dot + 1;
  }
  return t;
}

// The scene's target tables in file order: the [target] table of a
// one-target scene, each [[target]] of a many-target one, or none when the
// file gives no target keys (`create` makes the [target] table then).
std::vector<toml::table*> target_tables(toml::table& root, bool create) {
  toml::node* node = root.get("target");
  if (!node && create) {
    root.insert("target", toml::table{});
    node = root.get("target");
  }
  std::vector<toml::table*> out;
  if (!node) return out;
  if (auto* t = node->as_table()) out.push_back(t);
  if (auto* a = node->as_array())
    for (auto& e : *a)
      if (auto* t = e.as_table()) out.push_back(t);
  return out;
}

// The table of `section` ("target", "target.rcs", ...) inside one target's table.
toml::table* target_section_table(toml::table& target, const std::string& section, bool create) {
  if (section == "target") return &target;
  return section_table(target, section.substr(std::string("target.").size()), create);
}

// "target[1].trajectory.pos_st" -> target 1, the rest "target.trajectory.pos_st";
// anything else: no index.
struct TargetAddress {
  std::optional<std::size_t> index;
  std::string path;
};

TargetAddress target_address(const std::string& path, const std::string& where) {
  if (path.rfind("target[", 0) != 0) return {std::nullopt, path};
  const auto close = path.find(']');
  const std::string digits = close == std::string::npos ? std::string() : path.substr(7, close - 7);
  const bool ok = !digits.empty() && digits.size() <= 4 &&
                  std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c) != 0; }) &&
                  close + 1 < path.size() && path[close + 1] == '.';
  if (!ok)
    throw ConfigError(where + ": expected target[i].section.key=value with a target index i from 0, e.g. --set "
                              "target[1].trajectory.pos_st=[0, 500, 500]");
  return {static_cast<std::size_t>(std::stoul(digits)), "target" + path.substr(close + 1)};
}

// Applies "section.key=value" overrides to the parsed table, remembering
// which nodes they produced so messages name the flag. A target key is
// "target[i].section.key" for target i (from 0) or "target.section.key" for
// every target (the target of a one-target scene).
void apply_overrides(toml::table& root, const std::vector<std::string>& overrides, const std::vector<KeySpec>& schema,
                     std::map<const toml::node*, std::string>& overridden) {
  for (const auto& text : overrides) {
    const std::string where = "--set " + one_line(text, 120);
    // A value is one TOML value on one line: "5000\nprf = 1" would otherwise
    // set a second key (or nothing) without a word.
    if (std::any_of(text.begin(), text.end(), [](unsigned char c) { return c < 0x20 || c == 0x7f; }))
      throw ConfigError(where + ": expected section.key=value on one line (the value holds a newline or another "
                                "control character)");
    auto eq = text.find('=');
    if (eq == std::string::npos || eq == 0)
      throw ConfigError(where + ": expected section.key=value, e.g. --set radar.prf=5000");
    const TargetAddress address = target_address(text.substr(0, eq), where);
    const std::string& path = address.path;
    const std::string value = text.substr(eq + 1);
    auto dot = path.rfind('.');
    if (dot == std::string::npos)
      throw ConfigError(where + ": expected section.key=value with a section, e.g. --set radar." + path + "=...");
    const std::string section = path.substr(0, dot);
    const std::string key = path.substr(dot + 1);
    bool known = std::any_of(schema.begin(), schema.end(),
                             [&](const KeySpec& s) { return s.section == section && s.name == key; });
    if (is_obsolete(section, key)) throw ConfigError(where + ": " + obsolete_message(section, key));
    if (!known) throw ConfigError(where + ": " + unknown_key_message(section, key, schema));
    if (address.index && !is_target_section(section))
      throw ConfigError(where + ": a target index addresses [target], [target.rcs] or [target.trajectory] keys only");
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"v", value}};  // a bare word: a string
    }
    if (parsed.size() != 1 || !parsed.get("v"))  // "1 # c" is one value; anything else is not
      throw ConfigError(where + ": expected one TOML value after '='");
    std::vector<toml::table*> tables;
    if (is_target_section(section)) {
      auto targets = target_tables(root, true);
      if (targets.empty()) throw ConfigError(where + ": [target] is not a table in the scene file");
      if (address.index) {
        if (*address.index >= targets.size())
          throw ConfigError(where + ": expected a target index below " + std::to_string(targets.size()) +
                            " (the scene has " + std::to_string(targets.size()) + " target(s)), got " +
                            std::to_string(*address.index));
        targets = {targets[*address.index]};
      }
      for (auto* target : targets) {
        toml::table* t = target_section_table(*target, section, true);
        if (!t) throw ConfigError(where + ": [" + section + "] is not a table in the scene file");
        tables.push_back(t);
      }
    } else {
      toml::table* t = section_table(root, section, true);
      if (!t) throw ConfigError(where + ": [" + section + "] is not a table in the scene file");
      tables.push_back(t);
    }
    for (auto* t : tables) {
      t->insert_or_assign(key, *parsed.get("v"));
      overridden[t->get(key)] = where;
    }
  }
}

void check_structure(const toml::table& root, const std::string& file, const std::vector<KeySpec>& schema) {
  auto is_section = [](const std::string& s) {
    const auto& names = section_names();
    return std::find(names.begin(), names.end(), s) != names.end();
  };
  auto line_of = [&](const toml::key& k) {
    return file + (k.source().begin.line > 0 ? ":" + std::to_string(k.source().begin.line) : std::string());
  };
  auto is_key = [&](const std::string& section, const std::string& key) {
    return std::any_of(schema.begin(), schema.end(),
                       [&](const KeySpec& s) { return s.section == section && s.name == key; });
  };
  auto check_table = [&](const toml::table& table, const std::string& section) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      const std::string where = line_of(k);
      if (is_obsolete(section, key)) throw ConfigError(where + ": " + obsolete_message(section, key));
      if (!is_key(section, key)) throw ConfigError(where + ": " + unknown_key_message(section, key, schema));
    }
  };
  // One target's table: its own keys ([target] name) and its sub-tables.
  auto check_target = [&](const toml::table& t) {
    for (const auto& [sk, sn] : t) {
      const std::string key(sk.str());
      const std::string sub = "target." + key;
      const std::string swhere = line_of(sk);
      if (is_key("target", key)) continue;
      if (!is_section(sub)) {
        if (!sn.is_table()) throw ConfigError(swhere + ": " + unknown_key_message("target", key, schema));
        throw ConfigError(swhere + ": " + unknown_section_message(sub));
      }
      if (!sn.is_table()) throw ConfigError(swhere + ": [" + sub + "] must be a table");
      check_table(*sn.as_table(), sub);
    }
  };
  for (const auto& [k, node] : root) {
    const std::string name(k.str());
    const std::string where = line_of(k);
    if (name == "target") {
      if (auto a = node.as_array()) {
        if (a->empty() || !a->is_array_of_tables())
          throw ConfigError(where + ": [[target]] must be tables, each with its [target.rcs] and [target.trajectory]");
        for (const auto& e : *a) check_target(*e.as_table());
        continue;
      }
      auto t = node.as_table();
      if (!t)
        throw ConfigError(where + ": [target] must be a table with [target.rcs] and [target.trajectory] (or "
                                  "[[target]] tables, one per target)");
      check_target(*t);
      continue;
    }
    if (!is_section(name) || is_target_section(name)) throw ConfigError(where + ": " + unknown_section_message(name));
    if (!node.is_table()) throw ConfigError(where + ": [" + name + "] must be a table");
    check_table(*node.as_table(), name);
  }
}

// Assigns the keys of `sections` found under `root` (or, for target keys,
// under `target`) into the fields `schema` binds, recording where each came from.
void assign_keys(const std::vector<KeySpec>& schema, toml::table& root, toml::table* target, bool target_keys,
                 const std::string& location_prefix, const std::string& source_name,
                 const std::map<const toml::node*, std::string>& overridden, Locations& locations) {
  for (const auto& spec : schema) {
    if (is_target_section(spec.section) != target_keys) continue;
    toml::table* t = target_keys ? (target ? target_section_table(*target, spec.section, false) : nullptr)
                                 : section_table(root, spec.section, false);
    if (!t) continue;
    const toml::node* node = t->get(spec.name);
    if (!node) continue;
    const std::string where = where_of(*node, source_name, overridden);
    const std::string section =
        target_keys ? location_prefix + spec.section.substr(std::string("target").size()) : spec.section;
    locations.set(section + "." + spec.name, where);
    std::visit(Assigner(spec, *node, where), spec.field);
  }
}

}  // namespace

std::string_view default_scene_text() {
  auto text = embedded::find("scenarios/default.toml");
  if (!text) throw Error("scenarios/default.toml is not embedded in this binary");
  return *text;
}

Scene parse_scene(std::string_view toml_text, const std::string& source_name, const std::vector<std::string>& overrides) {
  toml::table root;
  try {
    root = toml::parse(toml_text, source_name);
  } catch (const toml::parse_error& e) {
    throw ConfigError(source_name + ":" + std::to_string(e.source().begin.line) + ": not valid TOML: " +
                      std::string(e.description()));
  }
  Scene scene;
  scene.source = source_name;
  auto schema = bind_schema(scene);
  check_structure(root, source_name, schema);
  std::map<const toml::node*, std::string> overridden;
  apply_overrides(root, overrides, schema, overridden);

  Locations locations(source_name);
  assign_keys(schema, root, nullptr, false, "", source_name, overridden, locations);
  // Target i of a many-target scene is named target<i> unless it says;
  // its keys' locations are target[i].section.key (validate.cpp names it so).
  const auto targets = target_tables(root, false);
  const bool many = targets.size() > 1;
  for (std::size_t i = 0; i < std::max<std::size_t>(targets.size(), 1); ++i) {
    Scene one;
    if (many) one.target_name = "target" + std::to_string(i);
    const auto target_schema = bind_schema(one);
    assign_keys(target_schema, root, targets.empty() ? nullptr : targets[i], true,
                many ? "target[" + std::to_string(i) + "]" : "target", source_name, overridden, locations);
    if (i == 0) {
      scene.target_name = one.target_name;
      scene.rcs = one.rcs;
      scene.trajectory = one.trajectory;
    } else {
      scene.more_targets.push_back({one.target_name, one.rcs, one.trajectory});
    }
  }
  validate_scene(scene, locations);
  return scene;
}

Scene load_scene_file(const std::filesystem::path& file, const std::vector<std::string>& overrides) {
  std::string text;
  try {
    text = read_small_file(file, {"scene file", kMaxSceneFileBytes});
  } catch (const InputError& e) {
    throw ConfigError(e.what());
  }
  return parse_scene(text, file.string(), overrides);
}

Scene load_default_scene(const std::vector<std::string>& overrides) {
  return parse_scene(default_scene_text(), "<built-in default>", overrides);
}

}  // namespace semta::scenario
