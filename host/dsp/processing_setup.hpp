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
  double pfa = 0.0;           // Pfa of the CFAR
  CfarType cfar_type = CfarType::ca;
  double cfar_os_rank = 0.75;  // OS: k as a fraction of the training cells
  double threshold_db = 0.0;  // thresh_db of the fixed-threshold detector
  int det_m = 0;              // M of the binary M-of-N integration
  int mti_order = 0;          // MTI pulse canceller: 0 none, 1 two-pulse [1, -1], 2 three-pulse [1, -2, 1]
};

}  // namespace semta::dsp
