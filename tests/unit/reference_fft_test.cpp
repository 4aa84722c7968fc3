// The fp64 reference FFT against a direct O(N^2) DFT accumulated in long
// double, at every kind of length it handles (radix-2 and Bluestein).
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numbers>
#include <random>
#include <vector>

#include "core/errors.hpp"
#include "dsp/reference/fft_reference.hpp"

namespace {

using cd = std::complex<double>;
namespace ref = semta::dsp::reference;

std::vector<cd> random_signal(std::size_t n, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-0.5, 0.5);
  std::vector<cd> x(n);
  for (auto& v : x) v = {u(rng), u(rng)};
  return x;
}

// Direct DFT, twiddle phases reduced exactly (k n mod N) and sums in long double.
std::vector<cd> direct_dft(const std::vector<cd>& x, bool inverse) {
  const std::size_t n = x.size();
  const long double sign = inverse ? 1.0L : -1.0L;
  const long double pi = std::numbers::pi_v<long double>;
  std::vector<cd> out(n);
  for (std::size_t k = 0; k < n; ++k) {
    long double re = 0, im = 0;
    for (std::size_t j = 0; j < n; ++j) {
      const long double a = 2.0L * pi * static_cast<long double>((k * j) % n) / static_cast<long double>(n);
      const long double c = std::cos(a), s = sign * std::sin(a);
      re += x[j].real() * c - x[j].imag() * s;
      im += x[j].real() * s + x[j].imag() * c;
    }
    out[k] = {static_cast<double>(re), static_cast<double>(im)};
  }
  return out;
}

double relative_l2(const std::vector<cd>& a, const std::vector<cd>& b) {
  long double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += std::norm(std::complex<long double>(a[i]) - std::complex<long double>(b[i]));
    den += std::norm(std::complex<long double>(b[i]));
  }
  return den == 0 ? std::sqrt(static_cast<double>(num)) : std::sqrt(static_cast<double>(num / den));
}

class UnitReferenceFftSizes : public ::testing::TestWithParam<std::size_t> {};

// fp64 rounding of a log2 N deep butterfly tree gives errors of order
// eps * log2 N (eps = 1.1e-16); Bluestein does three such transforms of
// length M < 4N, so 4e-16 * log2 N bounds both with a small margin.
TEST_P(UnitReferenceFftSizes, MatchesDirectDft) {
  const std::size_t n = GetParam();
  const double tol = 4e-16 * std::max(1.0, std::log2(static_cast<double>(n)));
  for (bool inverse : {false, true}) {
    auto x = random_signal(n, 1234 + static_cast<unsigned>(n));
    const auto expected = direct_dft(x, inverse);
    ref::fft(x, inverse);
    EXPECT_LT(relative_l2(x, expected), tol) << "n = " << n << (inverse ? " inverse" : " forward");
  }
}

TEST_P(UnitReferenceFftSizes, RoundTripScalesByN) {
  const std::size_t n = GetParam();
  const auto x0 = random_signal(n, 99);
  auto x = x0;
  ref::fft(x, false);
  ref::fft(x, true);
  for (auto& v : x) v /= static_cast<double>(n);
  EXPECT_LT(relative_l2(x, x0), 1e-15 * std::max(1.0, std::log2(static_cast<double>(n))));
}

INSTANTIATE_TEST_SUITE_P(UnitReferenceFft, UnitReferenceFftSizes,
                         ::testing::Values(1, 2, 3, 4, 5, 7, 8, 12, 16, 17, 64, 97, 100, 128, 255, 256, 858, 1024,
                                           2205));

// The forward transform is exp(-j...): a tone exp(+j 2 pi k0 n / N) lands in
// bin k0 with amplitude N, nowhere else.
TEST(UnitReferenceFft, SignConventionPutsPositiveToneInItsBin) {
  for (std::size_t n : {16u, 97u}) {
    const std::size_t k0 = 3;
    std::vector<cd> x(n);
    for (std::size_t i = 0; i < n; ++i)
      x[i] = std::polar(1.0, 2.0 * std::numbers::pi * static_cast<double>((k0 * i) % n) / static_cast<double>(n));
    ref::fft(x, false);
    for (std::size_t k = 0; k < n; ++k)
      EXPECT_NEAR(std::abs(x[k]), k == k0 ? static_cast<double>(n) : 0.0, 1e-12) << "n " << n << " bin " << k;
  }
}

TEST(UnitReferenceFft, ColumnsAndRowsAgreeWithPerVectorTransforms) {
  const std::size_t rows = 6, cols = 5;
  const auto x0 = random_signal(rows * cols, 7);
  auto by_rows = x0, by_cols = x0;
  ref::fft_rows(by_rows, rows, cols, false);
  ref::fft_columns(by_cols, rows, cols, false);
  for (std::size_t r = 0; r < rows; ++r) {
    std::vector<cd> row(x0.begin() + static_cast<std::ptrdiff_t>(r * cols),
                        x0.begin() + static_cast<std::ptrdiff_t>((r + 1) * cols));
    ref::fft(row, false);
    for (std::size_t c = 0; c < cols; ++c) EXPECT_EQ(by_rows[r * cols + c], row[c]);
  }
  for (std::size_t c = 0; c < cols; ++c) {
    std::vector<cd> col(rows);
    for (std::size_t r = 0; r < rows; ++r) col[r] = x0[r * cols + c];
    ref::fft(col, false);
    for (std::size_t r = 0; r < rows; ++r) EXPECT_EQ(by_cols[r * cols + c], col[r]);
  }
  EXPECT_THROW(ref::fft_rows(by_rows, rows + 1, cols, false), semta::InternalError);
}

}  // namespace
