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
};

}  // namespace

std::string write_scene_toml(const Scene& scene_in, const std::string& header_comment) {
  Scene scene = scene_in;  // bind_schema needs mutable fields; nothing is changed
  const auto schema = bind_schema(scene);
  std::ostringstream os;
  std::istringstream header(header_comment);
  for (std::string line; std::getline(header, line);) os << "# " << line << "\n";
  for (const auto& section : section_names()) {
    os << "\n[" << section << "]\n";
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
  return os.str();
}

}  // namespace semta::scenario
