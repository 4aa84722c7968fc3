#include "dsp/reference/fft_reference.hpp"

#include <cmath>
#include <numbers>

#include "core/errors.hpp"

namespace semta::dsp::reference {
namespace {

using cd = std::complex<double>;

// exp(sign * j * pi * num / den) for an integer phase already reduced into
// [0, 2 den): the argument of cos/sin stays below 2 pi, so it carries no
// error from a large k * n product.
cd unit_phase(std::size_t num, std::size_t den, double sign) {
  const double a = std::numbers::pi * static_cast<double>(num) / static_cast<double>(den);
  return {std::cos(a), sign * std::sin(a)};
}

void radix2(std::span<cd> x, bool inverse) {
  const std::size_t n = x.size();
  if (n < 2) return;
  // Bit-reversal permutation.
  for (std::size_t i = 1, j = 0; i < n; ++i) {
    std::size_t bit = n >> 1;
    for (; j & bit; bit >>= 1) j ^= bit;
    j ^= bit;
    if (i < j) std::swap(x[i], x[j]);
  }
  // Twiddles exp(-+j 2 pi k / n), k < n/2, each from its own exact phase.
  const double sign = inverse ? 1.0 : -1.0;
  std::vector<cd> w(n / 2);
  for (std::size_t k = 0; k < n / 2; ++k) w[k] = unit_phase(2 * k, n, sign);
  for (std::size_t len = 2; len <= n; len <<= 1) {
    const std::size_t half = len / 2, step = n / len;
    for (std::size_t start = 0; start < n; start += len) {
      for (std::size_t k = 0; k < half; ++k) {
        const cd t = w[k * step] * x[start + k + half];
        x[start + k + half] = x[start + k] - t;
        x[start + k] += t;
      }
    }
  }
}

void bluestein(std::span<cd> x, bool inverse) {
  const std::size_t n = x.size();
  std::size_t m = 1;
  while (m < 2 * n - 1) m <<= 1;
  const double sign = inverse ? 1.0 : -1.0;
  // chirp[i] = exp(sign j pi i^2 / n), with i^2 reduced mod 2n exactly by
  // the recurrence (i+1)^2 = i^2 + 2i + 1 (no overflow for any n).
  std::vector<cd> chirp(n);
  for (std::size_t i = 0, sq = 0; i < n; ++i) {
    chirp[i] = unit_phase(sq, n, sign);
    sq = (sq + 2 * i + 1) % (2 * n);
  }
  std::vector<cd> a(m, cd{}), b(m, cd{});
  for (std::size_t i = 0; i < n; ++i) a[i] = x[i] * chirp[i];
  b[0] = std::conj(chirp[0]);
  for (std::size_t i = 1; i < n; ++i) b[i] = b[m - i] = std::conj(chirp[i]);
  radix2(a, false);
  radix2(b, false);
  for (std::size_t i = 0; i < m; ++i) a[i] *= b[i];
  radix2(a, true);
  const double scale = 1.0 / static_cast<double>(m);
  for (std::size_t k = 0; k < n; ++k) x[k] = a[k] * scale * chirp[k];
}

}  // namespace

bool is_power_of_two(std::size_t n) { return n != 0 && (n & (n - 1)) == 0; }

void fft(std::span<cd> x, bool inverse) {
  if (x.size() < 2) return;
  if (is_power_of_two(x.size()))
    radix2(x, inverse);
  else
    bluestein(x, inverse);
}

void fft_rows(std::span<cd> data, std::size_t rows, std::size_t cols, bool inverse) {
  if (data.size() != rows * cols) throw InternalError("fft_rows: data size is not rows * cols");
  for (std::size_t r = 0; r < rows; ++r) fft(data.subspan(r * cols, cols), inverse);
}

void fft_columns(std::span<cd> data, std::size_t rows, std::size_t cols, bool inverse) {
  if (data.size() != rows * cols) throw InternalError("fft_columns: data size is not rows * cols");
  std::vector<cd> column(rows);
  for (std::size_t c = 0; c < cols; ++c) {
    for (std::size_t r = 0; r < rows; ++r) column[r] = data[r * cols + c];
    fft(column, inverse);
    for (std::size_t r = 0; r < rows; ++r) data[r * cols + c] = column[r];
  }
}

}  // namespace semta::dsp::reference
