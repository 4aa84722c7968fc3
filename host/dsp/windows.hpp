#pragma once
// Window functions for the range (matched filter) and Doppler weighting.
//
// All windows are SYMMETRIC (w[k] = w[n-1-k]; the "filter design" form with
// N-1 in the cosine denominators, MATLAB hamming(n)/hann(n)/blackman(n) with
// the 'symmetric' flag), as wanted for weighting a pulse or a CPI rather than
// the periodic (DFT-even) form used for spectral analysis. k = 0 .. n-1:
//
//   none       w[k] = 1
//   hamming    w[k] = 0.54 - 0.46 cos(2 pi k/(n-1))                      PSL -42.7 dB
//   hann       w[k] = 0.5  - 0.5  cos(2 pi k/(n-1))                      PSL -31.5 dB
//   blackman   w[k] = 0.42 - 0.5  cos(2 pi k/(n-1)) + 0.08 cos(4 pi k/(n-1))  PSL -58.1 dB
//              (Harris 1978, "On the use of windows for harmonic analysis
//              with the discrete Fourier transform", Proc. IEEE 66(1), sec. V
//              and Table I; the PSL column here is the exact continuous value)
//   taylor     w[k] = 1 + 2 sum_{m=1}^{nbar-1} F_m cos(2 pi m x_k),
//              x_k = (k - (n-1)/2) / n, with (Taylor 1955; the sampled form of
//              Carrara, Goodman & Majewski 1995, "Spotlight Synthetic Aperture
//              Radar: Signal Processing Algorithms", appendix D, as in MATLAB
//              taylorwin):
//                A       = acosh(10^(SLL/20)) / pi
//                sigma^2 = nbar^2 / (A^2 + (nbar - 1/2)^2)
//                F_m     = (-1)^(m+1) prod_{i=1}^{nbar-1} [1 - m^2 / (sigma^2 (A^2 + (i-1/2)^2))]
//                          / (2 prod_{i=1, i!=m}^{nbar-1} [1 - m^2 / i^2])
//              The first nbar-1 sidelobes sit near -SLL dB, the rest decay.
//              Not renormalised (the centre is slightly above 1), as taylorwin.
//   chebyshev  Dolph-Chebyshev (Dolph 1946): every sidelobe exactly at -SLL
//              dB. Built by the standard DFT construction (Lyons; MATLAB
//              chebwin, scipy chebwin): sample the Chebyshev polynomial
//              T_{n-1}(beta cos(pi k/n)), beta = cosh(acosh(10^(SLL/20))/(n-1)),
//              transform it, and take the real part, peak normalised to 1.
//
// sidelobe_db is the sidelobe level below the main lobe in dB; its sign is
// ignored (35 and -35 both mean 35 dB down). It and taylor_nbar are read only
// by taylor / chebyshev.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "core/signal_choices.hpp"

namespace semta::dsp {

using ::semta::Window;
struct WindowSpec;  // dsp/processing_setup.hpp

// Throws ConfigError naming the window for a taylor_nbar < 1 or a
// taylor/chebyshev sidelobe level of zero (the scene schema's limits keep
// both out of a loaded scene).
std::vector<double> make_window(Window window, std::size_t n, double sidelobe_db = 30.0, int taylor_nbar = 4);
// The same for a weighting of the chain's configuration.
std::vector<double> make_window(const WindowSpec& spec, std::size_t n);

// Gains of a window for SNR accounting (Harris 1978, sec. IV: coherent gain,
// equivalent noise bandwidth, processing gain):
//   coherent_gain  = sum(w) / n                      (amplitude gain on a tone at bin centre)
//   enbw_bins      = n sum(w^2) / sum(w)^2           (equivalent noise bandwidth, in bins)
//   snr_gain       = sum(w)^2 / (n sum(w^2)) = 1 / enbw_bins
//                    (the window's coherent integration gain relative to a
//                    rectangular window: output SNR = n * snr_gain * input SNR)
//   snr_loss_db    = -10 log10(snr_gain) >= 0
struct WindowGains {
  double coherent_gain = 1.0;
  double enbw_bins = 1.0;
  double snr_gain = 1.0;
  double snr_loss_db = 0.0;
};
WindowGains window_gains(const std::vector<double>& w);

}  // namespace semta::dsp
