#include "dsp/cfar_variant_threshold.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>

#include "core/errors.hpp"

namespace semta::dsp {

namespace {

// The root of a Pfa(alpha) that falls monotonically with alpha, by
// bisection in log alpha over [1e-12, 1e12] to 1e-15.
template <class PfaOf>
double solve_alpha(PfaOf pfa_of, double pfa) {
  double lo = std::log(1e-12), hi = std::log(1e12);
  for (int it = 0; it < 200 && hi - lo > 1e-15; ++it) {
    const double mid = 0.5 * (lo + hi);
    if (pfa_of(std::exp(mid)) > pfa) lo = mid;
    else hi = mid;
  }
  return std::exp(0.5 * (lo + hi));
}

// E[e^{-alpha m1} 1{m1 > m2}] of the header, the sum in logs.
double go_part(int n1, int n2, double alpha) {
  const double a = n1, b = n2, log_total = std::log(a + b + alpha);
  double sum = 0;
  for (int j = 0; j < n2; ++j)
    sum += std::exp(std::lgamma(a + j) - std::lgamma(j + 1.0) - std::lgamma(a) + a * std::log(a) + j * std::log(b) -
                    (a + j) * log_total);
  return cfar_pfa(n1, alpha) - sum;
}

}  // namespace

CfarHalves cfar_go_halves(const CfarWindow& w, int r, int n_s) {
  const int wr = w.guard_range + w.train_range, wd = w.guard_doppler + w.train_doppler;
  auto half = [&](int outer, int inner) { return (2 * wd + 1) * outer - (2 * w.guard_doppler + 1) * inner; };
  const int lag_outer = r - std::max(0, r - wr), lag_inner = r - std::max(0, r - w.guard_range);
  const int lead_outer = std::min(n_s - 1, r + wr) - r, lead_inner = std::min(n_s - 1, r + w.guard_range) - r;
  return {half(lag_outer, lag_inner), half(lead_outer, lead_inner)};
}

double cfar_go_pfa(int n1, int n2, double alpha) {
  if (n1 == 0) return cfar_pfa(n2, alpha);
  if (n2 == 0) return cfar_pfa(n1, alpha);
  return go_part(n1, n2, alpha) + go_part(n2, n1, alpha);
}

double cfar_go_alpha(int n1, int n2, double pfa) {
  if (n1 == 0) return cfar_alpha(n2, pfa);
  if (n2 == 0) return cfar_alpha(n1, pfa);
  return solve_alpha([&](double a) { return cfar_go_pfa(n1, n2, a); }, pfa);
}

int cfar_os_rank(int n, double fraction) {
  return std::clamp(static_cast<int>(std::lround(fraction * n)), 1, n);
}

double cfar_os_pfa(int n, int k, double alpha) {
  double log_pfa = 0;
  for (int i = 0; i < k; ++i) log_pfa -= std::log1p(alpha / (n - i));
  return std::exp(log_pfa);
}

double cfar_os_alpha(int n, int k, double pfa) {
  return solve_alpha([&](double a) { return cfar_os_pfa(n, k, a); }, pfa);
}

double cfar_os_mean(int n, int k) {
  double h = 0;
  for (int i = 0; i < k; ++i) h += 1.0 / (n - i);
  return h;
}

std::vector<double> cfar_go_alpha_table(const CfarWindow& w, int n_s, double pfa) {
  std::vector<double> alpha(static_cast<std::size_t>(n_s));
  std::map<std::pair<int, int>, double> solved;  // only the edge bins differ
  for (int r = 0; r < n_s; ++r) {
    const auto h = cfar_go_halves(w, r, n_s);
    if (h.lagging + h.leading <= 0)
      throw ConfigError("[radar] num_guard, num_train: cfar_type = \"go\" needs training cells beside the cell's range "
                        "bin (num_train[0] > 0); none at range bin " + std::to_string(r));
    auto [it, fresh] = solved.try_emplace({h.lagging, h.leading}, 0.0);
    if (fresh) it->second = cfar_go_alpha(h.lagging, h.leading, pfa);
    alpha[static_cast<std::size_t>(r)] = it->second;
  }
  return alpha;
}

std::vector<double> cfar_os_alpha_table(const CfarWindow& w, int n_s, double pfa, double rank_fraction) {
  std::vector<double> table(2 * static_cast<std::size_t>(n_s));
  std::map<int, std::pair<double, double>> solved;
  for (int r = 0; r < n_s; ++r) {
    const int n = cfar_training_cells(w, r, n_s);
    if (n <= 0) throw ConfigError("[radar] num_guard, num_train: the CFAR window leaves no training cells at range bin " +
                                    std::to_string(r));
    auto [it, fresh] = solved.try_emplace(n, std::pair{0.0, 0.0});
    if (fresh) {
      const int k = cfar_os_rank(n, rank_fraction);
      const double h = cfar_os_mean(n, k);
      it->second = {cfar_os_alpha(n, k, pfa) * h, 1.0 / h};
    }
    table[static_cast<std::size_t>(r)] = it->second.first;
    table[static_cast<std::size_t>(n_s + r)] = it->second.second;
  }
  return table;
}

}  // namespace semta::dsp
