#pragma once
// The choices of the signal processing that both the scene and the
// device chain name: the window of a weighting and the precision of the
// kernels. They live here, below both, so that dsp/ takes its configuration
// in its own terms (dsp::ProcessingSetup) and never includes a scenario
// header; scenario/choices.hpp gives them their scene-file words.
namespace semta {

// [radar] r_win, d_win (dsp/windows.hpp has the equations).
enum class Window { none, hamming, hann, blackman, taylor, chebyshev };
// [radar] cfar_type: cell averaging, greatest-of, ordered statistic
// (dsp/cfar_variant_threshold.hpp has the equations).
enum class CfarType { ca, go, os };
// [simulation] precision of the kernels: fp32, or fp64 where the device has it.
enum class Precision { single, fp64 };

}  // namespace semta
