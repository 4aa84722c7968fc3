#pragma once
// Plain fp64 references of the greatest-of and ordered-statistic CFAR
// (kernels/cfar.cl cfar_go_slots, cfar_os_slots): direct loops over the
// window, the same edge policy (Doppler circular, range clipped) and the
// thresholds of dsp/cfar_variant_threshold.hpp.
#include "dsp/reference/cfar_reference.hpp"

namespace semta::dsp::reference {

// noise: max of the lagging and leading training means.
CfarResult cfar_go(const std::vector<double>& power, int n_p, int n_s, const CfarWindow& w, double pfa,
                   int gate_first, int gate_last);
// noise: X_(k) / E[X_(k)], k = cfar_os_rank(N, rank_fraction).
CfarResult cfar_os(const std::vector<double>& power, int n_p, int n_s, const CfarWindow& w, double pfa,
                   double rank_fraction, int gate_first, int gate_last);

}  // namespace semta::dsp::reference
