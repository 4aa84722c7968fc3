#pragma once
// The scene schema: one row per key, naming its section, unit, meaning,
// limits and the Scene field it fills. Loading, validation, the documented
// default scene and the resolved dump all read this one table.
#include <cstdint>
#include <functional>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "scenario/scene.hpp"

namespace semta::scenario {

// Bounds of the models, shared by the schema and the cross-key checks.
inline constexpr double kMinCarrierHz = 3e6;    // HF
inline constexpr double kMaxCarrierHz = 3e11;   // top of the millimetre-wave band
inline constexpr double kMaxDistance = 1e7;     // m: flat-earth geometry
inline constexpr double kMaxSpeed = 1e5;        // m/s: first-order Doppler, v << c
// Above 1/e the CA-CFAR factor alpha falls below 1 for some window (Pfa at
// alpha = 1 is (1 + 1/N)^-N > 1/e for every N, and larger for K > 1 CPIs):
// cells under their own noise estimate would be declared, and those have no
// monopulse angle (measure/monopulse.hpp).
inline constexpr double kMaxPfa = 0.36787944117144233;

struct Limits {
  std::optional<double> min;
  std::optional<double> max;
  bool min_exclusive = false;
  bool max_exclusive = false;
};

// A field holding one scene choice (an enum of scenario/choices.hpp), seen
// through its index into the choice's names so that loading and writing need
// no code per enum.
struct ChoiceRef {
  std::span<const std::string_view> names;
  std::function<std::size_t()> get;
  std::function<void(std::size_t)> set;
};

// A field holding a list of one scene choice.
struct ChoiceListRef {
  std::span<const std::string_view> names;
  std::function<std::vector<std::size_t>()> get;
  std::function<void(const std::vector<std::size_t>&)> set;
};

template <SceneChoice E>
ChoiceRef choice_field(E* e) {
  return {choice_names<E>(), [e] { return static_cast<std::size_t>(*e); },
          [e](std::size_t i) { *e = static_cast<E>(i); }};
}

template <SceneChoice E>
ChoiceListRef choice_list_field(std::vector<E>* v) {
  return {choice_names<E>(),
          [v] {
            std::vector<std::size_t> out;
            for (E e : *v) out.push_back(static_cast<std::size_t>(e));
            return out;
          },
          [v](const std::vector<std::size_t>& in) {
            v->clear();
            for (std::size_t i : in) v->push_back(static_cast<E>(i));
          }};
}

// std::optional<double>*: a number, or the word "auto" (nullopt) for a value derived from other keys.
// std::vector<Waypoint>*: an array of [t, x, y, z] arrays (the waypoints trajectory).
using FieldRef = std::variant<double*, std::optional<double>*, int*, std::int64_t*, bool*, std::string*, std::span<double>, std::span<int>,
                              ChoiceRef, ChoiceListRef, std::vector<Waypoint>*>;

struct KeySpec {
  std::string section;  // "radar", "simulation", "target", "target.rcs", "target.trajectory", "multi"
  std::string name;     // the seed's parameter name
  std::string unit;     // "Hz", "dB", "deg", "#", "-", ...
  std::string doc;      // one line: meaning, and what the value changes
  FieldRef field;
  Limits limits;                     // numbers, and each element of numeric arrays
  std::vector<std::string> choices;  // allowed words of a ChoiceRef/ChoiceListRef field (matched case-insensitively)
  bool added = false;                // not in the seed: needed by the chain, documented as such

  std::string qualified() const { return "[" + section + "] " + name; }
};

// The schema bound to the fields of `scene`.
std::vector<KeySpec> bind_schema(Scene& scene);

// Sections in file order.
const std::vector<std::string>& section_names();

// The sections every target of a scene has ([target], [target.rcs],
// [target.trajectory]); a many-target scene holds them once per [[target]].
bool is_target_section(const std::string& section);

// Seed parameters marked OBSOLETE in the original; rejected with that reason.
struct ObsoleteKey {
  std::string section;
  std::string name;
};
const std::vector<ObsoleteKey>& obsolete_keys();

}  // namespace semta::scenario
