#pragma once
// What the device chain's processing stages take from the scene, in the
// chain's own terms: the range and Doppler weightings and the detector's
// settings. engine::processing_setup builds it once from the [radar] keys
// (the Plan's file, engine/plan.cpp); dsp/ never reads a scene.
#include <cstddef>
#include <vector>

#include "core/signal_choices.hpp"
#include "dsp/cfar_threshold.hpp"

namespace semta::dsp {

// One weighting: the window and the two parameters only taylor / chebyshev
// read (dsp/windows.hpp).
struct WindowSpec {
  Window window = Window::none;
  double sidelobe_db = 0.0;
  int taylor_nbar = 0;
};

struct ProcessingSetup {
  WindowSpec range_window;    // r_win: weights the matched filter
  WindowSpec doppler_window;  // d_win: weights the pulses of the Doppler FFT
  CfarWindow cfar_window;     // num_guard, num_train ([range, Doppler])
  double pfa = 0.0;           // Pfa of the CA-CFAR
  double threshold_db = 0.0;  // thresh_db of the fixed-threshold detector
  int det_m = 0;              // M of the binary M-of-N integration
};

}  // namespace semta::dsp
