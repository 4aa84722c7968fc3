#pragma once
// Every scene key that takes one of a fixed set of words, as an enum class.
// The words live here once: the schema lists them as the key's choices, the
// loader parses them (case-insensitively, to the spelling below), and the
// resolved dump and the outputs print them with to_string. Below the loader
// nothing compares a scene choice as a string.
//
// Enumerators are in the order of the words; each Choices<E>::names[i] is the
// spelling of the enumerator with value i.
#include <array>
#include <cctype>
#include <cstddef>
#include <optional>
#include <span>
#include <string_view>

#include "core/signal_choices.hpp"

namespace semta::scenario {

// [radar] r_win, d_win (the enum is shared with dsp/: core/signal_choices.hpp).
using ::semta::Window;
// [radar] detect_type.
enum class Detector { cfar, threshold };
// [radar] cfar_type (shared with dsp/: core/signal_choices.hpp).
using ::semta::CfarType;
// [radar] mti: the pulse canceller before the Doppler FFT.
enum class Mti { none, two_pulse, three_pulse };
// [radar] int_type: per frame, automatic follows the tracker's mode
// (binary in search, incoherent in track).
enum class IntegrationType { automatic, binary, incoherent };
// [radar] cluster_split: a Hoshen-Kopelman cluster gives one measurement
// (none) or one per peak of its power (peaks, measure/peak_split.hpp).
enum class ClusterSplit { none, peaks };
// [simulation] mode: the seed's FullSystem variant.
enum class SystemMode { full };
// [simulation] precision of the kernels (shared with dsp/ too).
using ::semta::Precision;
// [simulation] steering: who points the beam.
enum class Steering { tracker, truth, fixed };
// [simulation] save_format: figure files.
enum class FigureFormat { png, svg, pdf };
// [simulation] synthesis: per-element echo synthesis when the plan asks
// for it (automatic) or always (per_element).
enum class Synthesis { automatic, per_element };
// [simulation] difference_beam: the monopulse difference beam's range-Doppler
// values only at the declared cells (sparse) or as a whole cube (full).
enum class DifferenceBeam { sparse, full };
// [simulation] outside_curves: a no-simulation scene whose truth SNR or range
// leaves the curves' validity range is refused (exit 2), run with a warning, or run.
enum class OutsideCurves { refuse, warn, allow };
// [multi] fusion: track-to-track fusion of the units' tracks.
enum class FusionMethod { information, diagonal, covariance_intersection };
// [radar] motion_model, gating, association, update, initiation, deletion:
// the parts the single-unit tracker is composed of (host/track).
enum class MotionModel { constant_velocity };
enum class GatingMethod { range_mahalanobis, mahalanobis };
enum class AssociationMethod { nearest, gnn };
enum class UpdateMethod { position_radial_velocity, position };
enum class InitiationMethod { single_point };
enum class DeletionMethod { miss_count };
// [fixed_point] rounding, overflow, fft_scaling.
enum class FxpRoundingChoice { nearest, truncate };
enum class FxpOverflowChoice { saturate, wrap };
enum class FxpScalingChoice { per_stage, block_floating_point };
// [target.rcs] rcs_model.
enum class RcsModelType { model, constant };
// [target.trajectory] model.
enum class TrajectoryModel { fixed_position, linear, model, waypoints };

template <class E>
struct Choices;

template <>
struct Choices<Window> {
  static constexpr std::array<std::string_view, 6> names = {"none", "hamming", "hann", "blackman", "taylor",
                                                            "chebyshev"};
};
template <>
struct Choices<Detector> {
  static constexpr std::array<std::string_view, 2> names = {"CFAR", "threshold"};
};
template <>
struct Choices<CfarType> {
  static constexpr std::array<std::string_view, 3> names = {"ca", "go", "os"};
};
template <>
struct Choices<Mti> {
  static constexpr std::array<std::string_view, 3> names = {"none", "two_pulse", "three_pulse"};
};
template <>
struct Choices<IntegrationType> {
  static constexpr std::array<std::string_view, 3> names = {"auto", "binary", "incoherent"};
};
template <>
struct Choices<ClusterSplit> {
  static constexpr std::array<std::string_view, 2> names = {"none", "peaks"};
};
template <>
struct Choices<SystemMode> {
  static constexpr std::array<std::string_view, 1> names = {"full"};
};
template <>
struct Choices<Precision> {
  static constexpr std::array<std::string_view, 2> names = {"single", "double"};
};
template <>
struct Choices<Steering> {
  static constexpr std::array<std::string_view, 3> names = {"tracker", "truth", "fixed"};
};
template <>
struct Choices<FigureFormat> {
  static constexpr std::array<std::string_view, 3> names = {"png", "svg", "pdf"};
};
template <>
struct Choices<Synthesis> {
  static constexpr std::array<std::string_view, 2> names = {"auto", "per_element"};
};
template <>
struct Choices<DifferenceBeam> {
  static constexpr std::array<std::string_view, 2> names = {"sparse", "full"};
};
template <>
struct Choices<OutsideCurves> {
  static constexpr std::array<std::string_view, 3> names = {"refuse", "warn", "allow"};
};
template <>
struct Choices<FusionMethod> {
  static constexpr std::array<std::string_view, 3> names = {"information", "diagonal", "covariance_intersection"};
};
template <>
struct Choices<MotionModel> {
  static constexpr std::array<std::string_view, 1> names = {"constant_velocity"};
};
template <>
struct Choices<GatingMethod> {
  static constexpr std::array<std::string_view, 2> names = {"range_mahalanobis", "mahalanobis"};
};
template <>
struct Choices<AssociationMethod> {
  static constexpr std::array<std::string_view, 2> names = {"nearest", "gnn"};
};
template <>
struct Choices<UpdateMethod> {
  static constexpr std::array<std::string_view, 2> names = {"position_radial_velocity", "position"};
};
template <>
struct Choices<InitiationMethod> {
  static constexpr std::array<std::string_view, 1> names = {"single_point"};
};
template <>
struct Choices<DeletionMethod> {
  static constexpr std::array<std::string_view, 1> names = {"miss_count"};
};
template <>
struct Choices<FxpRoundingChoice> {
  static constexpr std::array<std::string_view, 2> names = {"nearest", "truncate"};
};
template <>
struct Choices<FxpOverflowChoice> {
  static constexpr std::array<std::string_view, 2> names = {"saturate", "wrap"};
};
template <>
struct Choices<FxpScalingChoice> {
  static constexpr std::array<std::string_view, 2> names = {"per_stage", "block_floating_point"};
};
template <>
struct Choices<RcsModelType> {
  static constexpr std::array<std::string_view, 2> names = {"model", "constant"};
};
template <>
struct Choices<TrajectoryModel> {
  static constexpr std::array<std::string_view, 4> names = {"static", "linear", "model", "waypoints"};
};

template <class E>
concept SceneChoice = requires { Choices<E>::names; };

template <SceneChoice E>
constexpr std::span<const std::string_view> choice_names() {
  return Choices<E>::names;
}

// The word of a choice, as the scene file and the outputs write it.
template <SceneChoice E>
constexpr std::string_view to_string(E e) {
  return Choices<E>::names[static_cast<std::size_t>(e)];
}

// Case-insensitive match of a word against names; its index, or nothing.
inline std::optional<std::size_t> choice_index(std::span<const std::string_view> names, std::string_view word) {
  auto lower = [](char c) { return static_cast<char>(std::tolower(static_cast<unsigned char>(c))); };
  for (std::size_t i = 0; i < names.size(); ++i) {
    const auto n = names[i];
    bool eq = n.size() == word.size();
    for (std::size_t k = 0; eq && k < n.size(); ++k) eq = lower(n[k]) == lower(word[k]);
    if (eq) return i;
  }
  return std::nullopt;
}

// The choice a word names (case-insensitive), or nothing.
template <SceneChoice E>
std::optional<E> parse_choice(std::string_view word) {
  const auto i = choice_index(Choices<E>::names, word);
  if (!i) return std::nullopt;
  return static_cast<E>(*i);
}

}  // namespace semta::scenario
