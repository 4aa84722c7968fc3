#include "dsp/cfar_threshold.hpp"

#include <algorithm>
#include <cmath>

#include "core/errors.hpp"

namespace semta::dsp {

double cfar_alpha(int n, double pfa) {
  // N (Pfa^(-1/N) - 1) = N expm1(-ln(Pfa) / N): no cancellation for large N.
  return n * std::expm1(-std::log(pfa) / n);
}

double cfar_pfa(int n, double alpha) { return std::exp(-n * std::log1p(alpha / n)); }

double cfar_pfa_integrated(int n, int k, double alpha) {
  const double b = alpha / n;
  const double nk = static_cast<double>(n) * k;
  double sum = 0;
  for (int j = 0; j < k; ++j) {
    // log C(NK + j - 1, j) + j log b - (NK + j) log(1 + b)
    const double log_term = std::lgamma(nk + j) - std::lgamma(j + 1.0) - std::lgamma(nk) + j * std::log(b) -
                            (nk + j) * std::log1p(b);
    sum += std::exp(log_term);
  }
  return sum;
}

double cfar_alpha_integrated(int n, int k, double pfa) {
  if (k == 1) return cfar_alpha(n, pfa);
  // Pfa falls monotonically with alpha: bisect log(alpha).
  double lo = std::log(1e-12), hi = std::log(1e12);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (cfar_pfa_integrated(n, k, std::exp(mid)) > pfa) lo = mid;
    else hi = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

int cfar_training_cells(const CfarWindow& w, int r, int n_s) {
  const int wr = w.guard_range + w.train_range, wd = w.guard_doppler + w.train_doppler;
  const int outer = std::min(n_s - 1, r + wr) - std::max(0, r - wr) + 1;
  const int inner = std::min(n_s - 1, r + w.guard_range) - std::max(0, r - w.guard_range) + 1;
  return (2 * wd + 1) * outer - (2 * w.guard_doppler + 1) * inner;
}

std::vector<double> cfar_alpha_table(const CfarWindow& w, int n_s, double pfa, int cpis) {
  std::vector<double> alpha(static_cast<std::size_t>(n_s));
  for (int r = 0; r < n_s; ++r) {
    const int n = cfar_training_cells(w, r, n_s);
    if (n <= 0) throw ConfigError("[radar] num_guard, num_train: the CFAR window leaves no training cells at range bin " +
                                    std::to_string(r));
    alpha[static_cast<std::size_t>(r)] = cfar_alpha_integrated(n, cpis, pfa);
  }
  return alpha;
}

double gamma_median_over_mean(int k) {
  // P(K, x) = 1 - exp(-x) sum_{i<K} x^i / i! (integer K); bisect P = 1/2.
  auto cdf = [k](double x) {
    double term = 1, sum = 1;
    for (int i = 1; i < k; ++i) {
      term *= x / i;
      sum += term;
    }
    return 1 - std::exp(-x) * sum;
  };
  double lo = 0, hi = 2.0 * k + 10;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (cdf(mid) < 0.5) lo = mid;
    else hi = mid;
  }
  return 0.5 * (lo + hi) / k;
}

}  // namespace semta::dsp
