#include "scenario/loader.hpp"

#include <algorithm>
#include <cctype>
#include <climits>
#include <cmath>
#include <fstream>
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

// Applies "section.key=value" overrides to the parsed table, remembering
// which nodes they produced so messages name the flag.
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
    const std::string path = text.substr(0, eq);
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
    toml::table parsed;
    try {
      parsed = toml::parse("v = " + value);
    } catch (const toml::parse_error&) {
      parsed = toml::table{{"v", value}};  // a bare word: a string
    }
    if (parsed.size() != 1 || !parsed.get("v"))  // "1 # c" is one value; anything else is not
      throw ConfigError(where + ": expected one TOML value after '='");
    toml::table* t = section_table(root, section, true);
    if (!t) throw ConfigError(where + ": [" + section + "] is not a table in the scene file");
    t->insert_or_assign(key, *parsed.get("v"));
    overridden[t->get(key)] = where;
  }
}

void check_structure(const toml::table& root, const std::string& file, const std::vector<KeySpec>& schema) {
  auto is_section = [](const std::string& s) {
    const auto& names = section_names();
    return std::find(names.begin(), names.end(), s) != names.end();
  };
  auto check_table = [&](const toml::table& table, const std::string& section) {
    for (const auto& [k, node] : table) {
      const std::string key(k.str());
      const std::string where =
          file + (k.source().begin.line > 0 ? ":" + std::to_string(k.source().begin.line) : std::string());
      if (is_obsolete(section, key)) throw ConfigError(where + ": " + obsolete_message(section, key));
      bool known = std::any_of(schema.begin(), schema.end(),
                               [&](const KeySpec& s) { return s.section == section && s.name == key; });
      if (!known) throw ConfigError(where + ": " + unknown_key_message(section, key, schema));
    }
  };
  for (const auto& [k, node] : root) {
    const std::string name(k.str());
    const std::string where =
        file + (k.source().begin.line > 0 ? ":" + std::to_string(k.source().begin.line) : std::string());
    if (name == "target") {
      auto t = node.as_table();
      if (!t) throw ConfigError(where + ": [target] must be a table with [target.rcs] and [target.trajectory]");
      for (const auto& [sk, sn] : *t) {
        const std::string sub = "target." + std::string(sk.str());
        const std::string swhere =
            file + (sk.source().begin.line > 0 ? ":" + std::to_string(sk.source().begin.line) : std::string());
        if (!is_section(sub)) throw ConfigError(swhere + ": " + unknown_section_message(sub));
        if (!sn.is_table()) throw ConfigError(swhere + ": [" + sub + "] must be a table");
        check_table(*sn.as_table(), sub);
      }
      continue;
    }
    if (!is_section(name)) throw ConfigError(where + ": " + unknown_section_message(name));
    if (!node.is_table()) throw ConfigError(where + ": [" + name + "] must be a table");
    check_table(*node.as_table(), name);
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
  for (const auto& spec : schema) {
    toml::table* t = section_table(root, spec.section, false);
    if (!t) continue;
    const toml::node* node = t->get(spec.name);
    if (!node) continue;
    const std::string where = where_of(*node, source_name, overridden);
    locations.set(spec.section + "." + spec.name, where);
    std::visit(Assigner(spec, *node, where), spec.field);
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
