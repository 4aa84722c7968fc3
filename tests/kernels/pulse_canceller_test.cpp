// The MTI pulse canceller (kernels/range_doppler.cl pulse_canceller) against
// its fp64 reference, its exact cancellation of stationary returns, its
// noise statistics, and the CFAR's false-alarm rate after it on white noise.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <random>

#include "dsp/cfar_detector.hpp"
#include "dsp/detection_compactor.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/reference/pulse_canceller_reference.hpp"
#include "dsp/windows.hpp"
#include "engine/plan.hpp"
#include "scenario/loader.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;
using cd = std::complex<double>;

struct Canceller {
  scenario::Scene scene;
  sim::RadarParameters radar;
  dsp::ProcessingSetup setup;
  cl::ClContext& ctx = test::device_context();
  dsp::RangeDopplerProcessor rd;
  cl::DeviceBuffer cube;

  Canceller(const std::string& mti, const std::string& d_win)
      : scene(scenario::load_default_scene({"radar.mti=\"" + mti + "\"", "radar.d_win=\"" + d_win + "\""})),
        radar(sim::derive_radar(scene)), setup(engine::processing_setup(scene.radar)),
        rd(ctx, radar, setup, cl::fft::FftBackend::vkfft, dsp::Precision::single),
        cube(ctx, values() * 8, "channel cube") {}

  std::size_t values() const { return static_cast<std::size_t>(radar.n_p) * radar.channels * radar.n_fft; }
  std::vector<cd> run(const std::vector<cd>& in) {
    const auto bytes = dsp::to_device_complex(in, dsp::Precision::single);
    cube.write_bytes(ctx.queue(), bytes.data(), bytes.size(), 0, true);
    rd.cancel_clutter(cube);
    return dsp::read_complex(ctx.queue(), cube, dsp::Precision::single);
  }
};

std::vector<cd> white_noise(std::size_t n, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0.0, std::sqrt(0.5));  // unit-power complex Gaussian
  std::vector<cd> v(n);
  for (auto& x : v) x = {g(rng), g(rng)};
  return v;
}

// Against the reference on white noise through a hamming d_win: every value
// to 1e-6 of the unit noise level (fp32 storage and two or three fp32 adds,
// ~1e-7 each).
TEST(KernelPulseCanceller, MatchesTheFp64Reference) {
  for (auto [mti, order] : {std::pair{"two_pulse", 1}, std::pair{"three_pulse", 2}}) {
    Canceller c(mti, "hamming");
    const auto in = white_noise(c.values(), 3);
    const auto got = c.run(in);
    std::vector<cd> in32(in.size());
    for (std::size_t i = 0; i < in.size(); ++i)
      in32[i] = {static_cast<float>(in[i].real()), static_cast<float>(in[i].imag())};
    const auto window = dsp::make_window(c.setup.doppler_window, static_cast<std::size_t>(c.radar.n_p - order));
    const auto want = dsp::reference::pulse_canceller(in32, c.radar.n_p, c.radar.channels, c.radar.n_fft, order, window);
    double worst = 0;
    for (std::size_t i = 0; i < got.size(); ++i) worst = std::max(worst, std::abs(got[i] - want[i]));
    EXPECT_LT(worst, 1e-6) << mti;
  }
}

// A stationary return (the same complex value on every pulse) leaves exactly
// zero: x - x and x - 2x + x are exact in floating point; the zero-filled
// last pulses are zero too.
TEST(KernelPulseCanceller, CancelsAStationaryReturnExactly) {
  for (const char* mti : {"two_pulse", "three_pulse"}) {
    Canceller c(mti, "none");
    std::vector<cd> in(c.values());
    const std::size_t pulse = static_cast<std::size_t>(c.radar.channels) * c.radar.n_fft;
    for (std::size_t i = 0; i < in.size(); ++i) in[i] = {1e3 * std::cos(0.1 * (i % pulse)), -7.5 + (i % pulse) % 13};
    for (const auto& y : c.run(in)) EXPECT_EQ(y, cd(0, 0)) << mti;
  }
}

// White noise in, unit power: the canceller's normalisation keeps the power
// (E|y|^2 = 1, d_win none) and correlates neighbouring pulses,
// E[y_p conj(y_{p+1})] = -1/2 (two-pulse) and -2/3, lag 2: +1/6
// (three-pulse), from the weights' autocorrelation over sum c_k^2. Each
// estimate averages n ~ 1e5 products of unit-variance scale; 6 / sqrt(n)
// bounds it (about 4 sigma for the product's variance <= 2).
TEST(KernelPulseCanceller, KeepsTheNoisePowerAndCorrelatesNeighbouringPulses) {
  for (auto [mti, order, lag1, lag2] :
       {std::tuple{"two_pulse", 1, -0.5, 0.0}, std::tuple{"three_pulse", 2, -2.0 / 3, 1.0 / 6}}) {
    Canceller c(mti, "none");
    const auto y = c.run(white_noise(c.values(), 4));
    const std::size_t pulse = static_cast<std::size_t>(c.radar.channels) * c.radar.n_fft;
    const int outputs = c.radar.n_p - order;
    double power = 0, r1 = 0, r2 = 0;
    for (int p = 0; p + 2 < outputs; ++p)
      for (std::size_t i = 0; i < pulse; ++i) {
        const cd a = y[p * pulse + i];
        power += std::norm(a);
        r1 += (a * std::conj(y[(p + 1) * pulse + i])).real();
        r2 += (a * std::conj(y[(p + 2) * pulse + i])).real();
      }
    const double n = static_cast<double>(outputs - 2) * pulse, bound = 6 / std::sqrt(n);
    EXPECT_NEAR(power / n, 1.0, bound) << mti;
    EXPECT_NEAR(r1 / n, lag1, bound) << mti;
    EXPECT_NEAR(r2 / n, lag2, bound) << mti;
  }
}

// CA-CFAR false alarms after the canceller and the Doppler FFT on white
// noise, Pfa = 1e-3. The canceller colours the noise along Doppler
// (|H(f)|^2 = 4 sin^2(pi f / prf) / 2 for two-pulse), so a training window
// that reaches over Doppler rows averages other noise levels than the cell's
// and the design Pfa no longer holds; along range every Doppler row is still
// white (the canceller acts per range bin), so a range-only window
// (num_guard / num_train Doppler = 0) keeps it exactly. 40 cubes of
// n_p x n_s; the count is binomial within 4 sigma of n Pfa, fixed seed.
TEST(KernelPulseCanceller, RangeOnlyCfarKeepsItsFalseAlarmRateAfterMti) {
  for (const char* mti : {"two_pulse", "three_pulse"}) {
    Canceller c(mti, "hamming");
    const int n_p = c.radar.n_p, n_s = c.radar.samples_per_pri;
    const dsp::CfarWindow range_only{2, 8, 0, 0};
    const double pfa = 1e-3;
    dsp::CfarDetector cfar(c.ctx, dsp::CfarConfig{range_only, pfa, n_s, n_p, 0, n_s - 1, 1}, dsp::Precision::single);
    dsp::DetectionCompactor compactor(c.ctx, n_s, n_p, 0, n_s - 1, dsp::Precision::single);
    const std::size_t cells = static_cast<std::size_t>(n_p) * n_s;
    cl::DeviceBuffer power(c.ctx, cells * 4, "power"), cross(c.ctx, cells * 4, "cross"), mask(c.ctx, cells * 4, "mask"),
        status(c.ctx, 4, "status");
    status.fill_zero(c.ctx.queue());
    double hits = 0, tested = 0;
    const int cubes = 40;
    for (int k = 0; k < cubes; ++k) {
      c.run(white_noise(c.values(), 100 + k));
      c.rd.doppler(c.cube);
      c.rd.power_cross(c.cube, power, &cross, status, false);
      mask.fill_zero(c.ctx.queue());
      cfar.detect(power, mask, status, dsp::MarkParams{}, false);
      hits += static_cast<double>(compactor.compact(mask, {&power, nullptr, &cfar.noise_estimate(), nullptr, 1, 1.0}).size());
      tested += static_cast<double>(cells);
    }
    const double sigma = std::sqrt(tested * pfa * (1 - pfa));
    EXPECT_NEAR(hits, tested * pfa, 4 * sigma) << mti << ": " << hits << " of " << tested;
  }
}

}  // namespace
