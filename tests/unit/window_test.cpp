// Windows: peak sidelobe levels of the zero-padded spectra against their
// design values, symmetry, and the gains used for SNR-loss accounting.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

#include "dsp/reference/fft_reference.hpp"
#include "core/errors.hpp"
#include "dsp/windows.hpp"
#include "scenario/choices.hpp"

namespace {

// Windows by their scene-file word (the loader's parse), so the cases read
// as the scene does.
std::vector<double> make_window(std::string_view name, std::size_t n, double sidelobe_db, int taylor_nbar) {
  const auto window = semta::scenario::parse_choice<semta::scenario::Window>(name);
  if (!window) throw std::logic_error("test: no window " + std::string(name));
  return semta::dsp::make_window(*window, n, sidelobe_db, taylor_nbar);
}

// |W(f)|^2 in dB relative to its peak, sampled 64x finer than the DFT grid,
// over [0, 1/2) cycles per sample (the windows are real and even).
std::vector<double> spectrum_db(const std::vector<double>& w) {
  std::size_t len = 1;
  while (len < 64 * w.size()) len <<= 1;
  std::vector<std::complex<double>> x(len);
  std::copy(w.begin(), w.end(), x.begin());
  semta::dsp::reference::fft(x, false);
  std::vector<double> db(len / 2);
  double peak = 0;
  for (std::size_t k = 0; k < db.size(); ++k) peak = std::max(peak, std::norm(x[k]));
  for (std::size_t k = 0; k < db.size(); ++k) db[k] = 10.0 * std::log10(std::max(std::norm(x[k]) / peak, 1e-300));
  return db;
}

// Highest sidelobe: the maximum beyond the first null (first local minimum).
double peak_sidelobe_db(const std::vector<double>& w) {
  const auto db = spectrum_db(w);
  std::size_t k = 1;
  while (k + 1 < db.size() && db[k + 1] < db[k]) ++k;
  return *std::max_element(db.begin() + static_cast<std::ptrdiff_t>(k), db.end());
}

struct SidelobeCase {
  std::string name;
  double design_db;  // peak sidelobe the window is designed for / known to have
  double sll_db;     // the argument to make_window (taylor, chebyshev)
  int nbar;
  double tolerance_db;
};

class UnitWindowSidelobes : public ::testing::TestWithParam<SidelobeCase> {};

TEST_P(UnitWindowSidelobes, PeakSidelobeAtDesignLevel) {
  const auto& c = GetParam();
  for (std::size_t n : {64u, 255u, 1024u}) {
    const auto w = make_window(c.name, n, c.sll_db, c.nbar);
    ASSERT_EQ(w.size(), n);
    EXPECT_NEAR(peak_sidelobe_db(w), c.design_db, c.tolerance_db) << c.name << " n = " << n;
  }
}

// Harris 1978 Table I (exact values: hamming -42.7, hann -31.5, blackman
// -58.1 dB); taylor's nbar-1 nearest sidelobes sit at the requested level;
// Dolph-Chebyshev is equiripple at exactly the requested level.
INSTANTIATE_TEST_SUITE_P(UnitWindow, UnitWindowSidelobes,
                         ::testing::Values(SidelobeCase{"hamming", -42.7, 0, 0, 1.0},
                                           SidelobeCase{"hann", -31.5, 0, 0, 1.0},
                                           SidelobeCase{"blackman", -58.1, 0, 0, 1.0},
                                           SidelobeCase{"taylor", -35.0, 35.0, 4, 1.0},
                                           SidelobeCase{"taylor", -30.0, -30.0, 5, 1.0},
                                           SidelobeCase{"taylor", -40.0, 40.0, 6, 1.0},
                                           SidelobeCase{"chebyshev", -35.0, 35.0, 0, 0.05},
                                           SidelobeCase{"chebyshev", -60.0, 60.0, 0, 0.05},
                                           SidelobeCase{"chebyshev", -100.0, 100.0, 0, 0.05}),
                         [](const auto& info) {
                           return info.param.name + "_" + std::to_string(static_cast<int>(-info.param.design_db));
                         });

// Dolph-Chebyshev: every sidelobe, not just the highest, is at the design level.
TEST(UnitWindowChebyshev, SidelobesAreEquiripple) {
  const auto w = make_window("chebyshev", 32, 50.0, 0);
  const auto db = spectrum_db(w);
  std::size_t k = 1;
  while (k + 1 < db.size() && db[k + 1] < db[k]) ++k;
  int peaks = 0;
  for (std::size_t i = k + 1; i + 1 < db.size(); ++i) {
    if (db[i] > db[i - 1] && db[i] >= db[i + 1]) {
      EXPECT_NEAR(db[i], -50.0, 0.05) << "sidelobe at spectrum index " << i;
      ++peaks;
    }
  }
  EXPECT_GE(peaks, 10);
}

TEST(UnitWindowShape, SymmetricForEvenAndOddLengths) {
  for (const auto name : semta::scenario::choice_names<semta::scenario::Window>()) {
    for (std::size_t n : {1u, 2u, 7u, 64u, 65u, 2205u}) {
      const auto w = make_window(name, n, 35.0, 4);
      ASSERT_EQ(w.size(), n) << name;
      for (std::size_t k = 0; k < n; ++k) {
        EXPECT_EQ(w[k], w[n - 1 - k]) << name << " n " << n << " k " << k;
        EXPECT_TRUE(std::isfinite(w[k])) << name;
      }
    }
  }
}

TEST(UnitWindowShape, NoneIsAllOnesAndCosineWindowsHaveTheirEndpoints) {
  for (double v : make_window("none", 100, 0, 0)) EXPECT_EQ(v, 1.0);
  const auto hann = make_window("hann", 65, 0, 0);
  EXPECT_NEAR(hann.front(), 0.0, 1e-15);
  EXPECT_NEAR(hann[32], 1.0, 1e-15);
  const auto hamming = make_window("hamming", 65, 0, 0);
  EXPECT_NEAR(hamming.front(), 0.08, 1e-15);
  EXPECT_NEAR(hamming[32], 1.0, 1e-15);
  const auto blackman = make_window("blackman", 65, 0, 0);
  EXPECT_NEAR(blackman.front(), 0.0, 1e-15);
  EXPECT_NEAR(blackman[32], 1.0, 1e-15);
  const auto cheb = make_window("chebyshev", 64, 40, 0);
  EXPECT_DOUBLE_EQ(*std::max_element(cheb.begin(), cheb.end()), 1.0);
  // taylor with nbar = 1 has no correction terms: rectangular.
  for (double v : make_window("taylor", 16, 30, 1)) EXPECT_EQ(v, 1.0);
}

// An unknown window name cannot reach make_window (the scene loader rejects
// it: UnitSceneCatalogue unknown_window); bad parameters are ConfigErrors
// that name the window.
TEST(UnitWindowShape, BadArgumentsNameTheWindow) {
  try {
    make_window("chebyshev", 16, 0, 4);
    FAIL() << "expected an error";
  } catch (const semta::ConfigError& e) {
    EXPECT_NE(std::string(e.what()).find("chebyshev"), std::string::npos);
  }
  EXPECT_THROW(make_window("taylor", 16, 30, 0), semta::ConfigError);
}

// Harris 1978 Table I: coherent gain and equivalent noise bandwidth (bins).
TEST(UnitWindowGains, MatchHarrisTable) {
  struct Row {
    const char* name;
    double cg, enbw;
  };
  for (const Row& r : {Row{"none", 1.0, 1.0}, Row{"hamming", 0.54, 1.36}, Row{"hann", 0.50, 1.50},
                       Row{"blackman", 0.42, 1.73}}) {
    const auto g = semta::dsp::window_gains(make_window(r.name, 4096, 0, 0));
    EXPECT_NEAR(g.coherent_gain, r.cg, 0.005) << r.name;
    EXPECT_NEAR(g.enbw_bins, r.enbw, 0.005) << r.name;
    EXPECT_NEAR(g.snr_gain * g.enbw_bins, 1.0, 1e-12) << r.name;
    EXPECT_NEAR(g.snr_loss_db, 10.0 * std::log10(r.enbw), 0.02) << r.name;
  }
  // Chebyshev / taylor at the same SLL: taylor's ENBW is the smaller (its
  // far sidelobes decay, so less noise is collected through them).
  const auto cheb = semta::dsp::window_gains(make_window("chebyshev", 1024, 35, 0));
  const auto tay = semta::dsp::window_gains(make_window("taylor", 1024, 35, 4));
  EXPECT_GT(tay.enbw_bins, 1.0);
  EXPECT_LT(tay.enbw_bins, cheb.enbw_bins);
}

}  // namespace
