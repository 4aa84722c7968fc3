#include "dsp/windows.hpp"

#include "dsp/processing_setup.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <numbers>
#include <numeric>

#include "core/errors.hpp"
#include "dsp/reference/fft_reference.hpp"

namespace semta::dsp {
namespace {

constexpr double kPi = std::numbers::pi;

// Generalised cosine window sum_i (-1)^i a_i cos(2 pi i k / (n-1)) (Harris 1978, sec. V).
std::vector<double> cosine_sum(std::size_t n, std::initializer_list<double> a) {
  std::vector<double> w(n, 1.0);
  if (n < 2) return w;
  const double d = static_cast<double>(n - 1);
  for (std::size_t k = 0; k < n; ++k) {
    double s = 0.0, sign = 1.0;
    int i = 0;
    for (double ai : a) {
      s += sign * ai * std::cos(2.0 * kPi * i * static_cast<double>(k) / d);
      sign = -sign;
      ++i;
    }
    w[k] = s;
  }
  // Exact symmetry: mirror the first half so rounding cannot break w[k] = w[n-1-k].
  for (std::size_t k = 0; k < n / 2; ++k) w[n - 1 - k] = w[k];
  return w;
}

std::vector<double> taylor(std::size_t n, double sll_db, int nbar) {
  const double a = std::acosh(std::pow(10.0, sll_db / 20.0)) / kPi;
  const double nb = static_cast<double>(nbar);
  const double sigma2 = nb * nb / (a * a + (nb - 0.5) * (nb - 0.5));
  std::vector<double> f(static_cast<std::size_t>(nbar), 0.0);  // f[m], m = 1 .. nbar-1
  for (int m = 1; m < nbar; ++m) {
    const double m2 = static_cast<double>(m) * m;
    double num = 1.0, den = 1.0;
    for (int i = 1; i < nbar; ++i) {
      num *= 1.0 - m2 / (sigma2 * (a * a + (i - 0.5) * (i - 0.5)));
      if (i != m) den *= 1.0 - m2 / (static_cast<double>(i) * i);
    }
    f[static_cast<std::size_t>(m)] = ((m % 2 == 1) ? 1.0 : -1.0) * num / (2.0 * den);
  }
  std::vector<double> w(n);
  const double dn = static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = (static_cast<double>(k) - (dn - 1.0) / 2.0) / dn;
    double s = 1.0;
    for (int m = 1; m < nbar; ++m) s += 2.0 * f[static_cast<std::size_t>(m)] * std::cos(2.0 * kPi * m * x);
    w[k] = s;
  }
  for (std::size_t k = 0; k < n / 2; ++k) w[n - 1 - k] = w[k];
  return w;
}

// Dolph-Chebyshev by the frequency-sampling construction: the window's
// spectrum is T_{n-1}(beta cos(pi k / n)); its inverse DFT (real, even) is
// the window. For even n a half-sample phase shift exp(j pi k / n) centres it.
std::vector<double> chebyshev(std::size_t n, double sll_db) {
  if (n == 1) return {1.0};
  const double order = static_cast<double>(n - 1);
  const double beta = std::cosh(std::acosh(std::pow(10.0, sll_db / 20.0)) / order);
  std::vector<std::complex<double>> p(n);
  const double dn = static_cast<double>(n);
  for (std::size_t k = 0; k < n; ++k) {
    const double x = beta * std::cos(kPi * static_cast<double>(k) / dn);
    double t;
    if (x > 1.0)
      t = std::cosh(order * std::acosh(x));
    else if (x < -1.0)
      t = ((n % 2 == 1) ? 1.0 : -1.0) * std::cosh(order * std::acosh(-x));  // (-1)^(n-1) T(|x|)
    else
      t = std::cos(order * std::acos(x));
    p[k] = t;
    if (n % 2 == 0) p[k] *= std::polar(1.0, kPi * static_cast<double>(k) / dn);
  }
  reference::fft(p, false);
  std::vector<double> w(n);
  if (n % 2 == 1) {
    const std::size_t h = (n + 1) / 2;  // w = [p[h-1] .. p[1], p[0] .. p[h-1]]
    for (std::size_t i = 0; i < h; ++i) w[h - 1 + i] = w[h - 1 - i] = p[i].real();
  } else {
    const std::size_t h = n / 2 + 1;  // w = [p[h-1] .. p[1], p[1] .. p[h-1]]
    for (std::size_t i = 1; i < h; ++i) w[h - 1 - i] = w[n / 2 - 1 + i] = p[i].real();
  }
  const double peak = *std::max_element(w.begin(), w.end());
  for (double& v : w) v /= peak;
  return w;
}

}  // namespace

std::vector<double> make_window(Window window, std::size_t n, double sidelobe_db, int taylor_nbar) {
  const double sll = std::abs(sidelobe_db);
  switch (window) {
    case Window::none: return std::vector<double>(n, 1.0);
    case Window::hamming: return cosine_sum(n, {0.54, 0.46});
    case Window::hann: return cosine_sum(n, {0.5, 0.5});
    case Window::blackman: return cosine_sum(n, {0.42, 0.5, 0.08});
    case Window::taylor:
    case Window::chebyshev: break;
  }
  if (!(sll > 0.0) || !std::isfinite(sll))
    throw ConfigError(std::string("window ") + (window == Window::taylor ? "taylor" : "chebyshev") +
                      ": sidelobe level must be a finite non-zero dB value, got " + std::to_string(sidelobe_db));
  if (n == 0) return {};
  if (window == Window::chebyshev) return chebyshev(n, sll);
  if (taylor_nbar < 1)
    throw ConfigError("window taylor: nbar must be at least 1, got " + std::to_string(taylor_nbar));
  return taylor(n, sll, taylor_nbar);
}

std::vector<double> make_window(const WindowSpec& spec, std::size_t n) {
  return make_window(spec.window, n, spec.sidelobe_db, spec.taylor_nbar);
}

WindowGains window_gains(const std::vector<double>& w) {
  WindowGains g;
  if (w.empty()) return g;
  const double n = static_cast<double>(w.size());
  const double s1 = std::accumulate(w.begin(), w.end(), 0.0);
  const double s2 = std::inner_product(w.begin(), w.end(), w.begin(), 0.0);
  if (s1 == 0.0 || s2 == 0.0) throw NumericalError("window_gains: the window sums to zero");
  g.coherent_gain = s1 / n;
  g.enbw_bins = n * s2 / (s1 * s1);
  g.snr_gain = 1.0 / g.enbw_bins;
  g.snr_loss_db = 10.0 * std::log10(g.enbw_bins);
  return g;
}

}  // namespace semta::dsp
