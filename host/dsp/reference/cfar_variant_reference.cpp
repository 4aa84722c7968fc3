#include "dsp/reference/cfar_variant_reference.hpp"

#include <algorithm>
#include <cstdlib>
#include <map>
#include <utility>

#include "dsp/cfar_variant_threshold.hpp"

namespace semta::dsp::reference {

namespace {

// Training cells of (d, r) with range offset in [i_lo, i_hi].
template <class Visit>
void training_cells(const std::vector<double>& power, int n_p, int n_s, const CfarWindow& w, int d, int r, int i_lo,
                    int i_hi, Visit visit) {
  const int wd = w.guard_doppler + w.train_doppler;
  for (int j = -wd; j <= wd; ++j)
    for (int i = i_lo; i <= i_hi; ++i) {
      const int rr = r + i;
      if (rr < 0 || rr >= n_s) continue;
      if (std::abs(j) <= w.guard_doppler && std::abs(i) <= w.guard_range) continue;
      const int dd = ((d + j) % n_p + n_p) % n_p;
      visit(power[static_cast<std::size_t>(dd) * n_s + rr]);
    }
}

}  // namespace

CfarResult cfar_go(const std::vector<double>& power, int n_p, int n_s, const CfarWindow& w, double pfa,
                   int gate_first, int gate_last) {
  CfarResult out;
  out.noise.assign(power.size(), 0.0);
  const int wr = w.guard_range + w.train_range;
  std::map<std::pair<int, int>, double> alphas;  // the threshold depends on the halves' sizes only
  for (int d = 0; d < n_p; ++d)
    for (int r = gate_first; r <= gate_last; ++r) {
      double lag = 0, lead = 0;
      int n_lag = 0, n_lead = 0;
      training_cells(power, n_p, n_s, w, d, r, -wr, -1, [&](double v) { lag += v, ++n_lag; });
      training_cells(power, n_p, n_s, w, d, r, 1, wr, [&](double v) { lead += v, ++n_lead; });
      const double mu = std::max(n_lag ? lag / n_lag : 0.0, n_lead ? lead / n_lead : 0.0);
      const std::size_t cell = static_cast<std::size_t>(d) * n_s + r;
      out.noise[cell] = mu;
      auto [a, fresh] = alphas.try_emplace({n_lag, n_lead}, 0.0);
      if (fresh) a->second = cfar_go_alpha(n_lag, n_lead, pfa);
      if (power[cell] > a->second * mu) out.cells.push_back(static_cast<std::uint32_t>(cell));
    }
  return out;
}

CfarResult cfar_os(const std::vector<double>& power, int n_p, int n_s, const CfarWindow& w, double pfa,
                   double rank_fraction, int gate_first, int gate_last) {
  CfarResult out;
  out.noise.assign(power.size(), 0.0);
  const int wr = w.guard_range + w.train_range;
  std::vector<double> cells;
  std::map<int, double> alphas;
  for (int d = 0; d < n_p; ++d)
    for (int r = gate_first; r <= gate_last; ++r) {
      cells.clear();
      training_cells(power, n_p, n_s, w, d, r, -wr, wr, [&](double v) { cells.push_back(v); });
      const int n = static_cast<int>(cells.size()), k = cfar_os_rank(n, rank_fraction);
      std::nth_element(cells.begin(), cells.begin() + (k - 1), cells.end());
      const double x_k = cells[static_cast<std::size_t>(k - 1)];
      const double mu = x_k / cfar_os_mean(n, k);
      const std::size_t cell = static_cast<std::size_t>(d) * n_s + r;
      out.noise[cell] = mu;
      auto [a, fresh] = alphas.try_emplace(n, 0.0);
      if (fresh) a->second = cfar_os_alpha(n, k, pfa);
      if (power[cell] > a->second * x_k) out.cells.push_back(static_cast<std::uint32_t>(cell));
    }
  return out;
}

}  // namespace semta::dsp::reference
