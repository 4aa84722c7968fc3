#pragma once
// Threshold factors of the greatest-of (GO) and ordered-statistic (OS)
// CFAR for one CPI of square-law detected (exponential) noise, in double.
//
// GO-CFAR (kernels/cfar.cl cfar_go_slots): the training cells of the 2-D
// window split by range into the lagging half (range offset < 0) and the
// leading half (offset > 0); the Doppler-only training cells at the cell
// under test's own range bin belong to neither. With m1, m2 the means of the
// n1, n2 cells of the halves, the cell is declared when P > alpha max(m1, m2)
// (Richards, Fundamentals of Radar Signal Processing, 2nd ed., sec. 6.5.4;
// Gandhi & Kassam, IEEE Trans. AES 24(4), 1988). For unit-mean exponential
// noise, m_i = S_i / n_i with S_i ~ Gamma(n_i), and
//   Pfa = E[exp(-alpha max(m1, m2))] = E[e^{-alpha m1} 1{m1 > m2}] + (1 <-> 2),
//   E[e^{-alpha m1} 1{m1 > m2}]
//       = (1 + alpha/n1)^(-n1) - sum_{j<n2} C(n1 + j - 1, j) n1^n1 n2^j / (n1 + n2 + alpha)^(n1 + j),
// which at n1 = n2 = n is Gandhi & Kassam's
//   Pfa = 2 (1 + T)^(-n) - 2 sum_{j<n} C(n - 1 + j, j) (2 + T)^(-(n + j)),  T = alpha / n.
// alpha is its root (bisection in log alpha). Where one half is empty (a
// range edge) GO is the CA-CFAR of the other half.
//
// OS-CFAR (Rohling, IEEE Trans. AES 19(4), 1983): the k-th smallest X_(k)
// of the N training cells (the CA window), P > alpha X_(k), and
//   Pfa = prod_{i=0}^{k-1} (N - i) / (N - i + alpha),
// solved for alpha by bisection in log alpha. X_(k) / H, H = sum_{i<k}
// 1 / (N - i) = E[X_(k)] of unit-mean exponential cells (Renyi's
// representation), is the unbiased noise estimate the kernel writes.
#include <vector>

#include "dsp/cfar_threshold.hpp"

namespace semta::dsp {

// The most training cells the OS kernel copies per cell (kernels/cfar.cl
// SEMTA_OS_MAX_CELLS).
inline constexpr int kCfarOsMaxCells = 1024;

// Training cells of the lagging (range offset < 0) and leading (> 0) halves
// of the window at range bin r (range clipped at the cube edges).
struct CfarHalves {
  int lagging = 0, leading = 0;
};
CfarHalves cfar_go_halves(const CfarWindow& w, int r, int n_s);

double cfar_go_pfa(int n1, int n2, double alpha);
double cfar_go_alpha(int n1, int n2, double pfa);

// k of an OS-CFAR of n training cells for a rank given as a fraction of n:
// round(fraction n), at least 1 and at most n.
int cfar_os_rank(int n, double fraction);
double cfar_os_pfa(int n, int k, double alpha);
double cfar_os_alpha(int n, int k, double pfa);
// E[X_(k)] of n unit-mean exponential cells.
double cfar_os_mean(int n, int k);

// Per range bin: GO's alpha; OS's alpha H (so P > (alpha H) (X_(k) / H))
// followed by 1 / H, 2 n_s values, so the kernel writes X_(k) / H.
std::vector<double> cfar_go_alpha_table(const CfarWindow& w, int n_s, double pfa);
std::vector<double> cfar_os_alpha_table(const CfarWindow& w, int n_s, double pfa, double rank_fraction);

}  // namespace semta::dsp
