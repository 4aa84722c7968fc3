// Range and Doppler processing on the device (kernels/range_doppler.cl and
// the FFT backends) against the fp64 reference and the closed forms.
#include <gtest/gtest.h>

#include <cmath>

#include "core/constants.hpp"
#include "dsp/beamformer.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/reference/range_doppler_reference.hpp"
#include "dsp/windows.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_table.hpp"
#include "support/device.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;
using cd = std::complex<double>;

struct Pipeline {
  scenario::Scene scene;
  sim::RadarParameters radar;
  cl::ClContext& ctx = test::device_context();

  explicit Pipeline(const std::vector<std::string>& overrides, bool noiseless = true)
      : scene(scenario::load_default_scene(overrides)), radar(sim::derive_radar(scene)) {
    if (noiseless) radar.noise_power_w = 0;
  }

  // Synthesise + beamform `echo` and run range + Doppler + power on the device.
  struct Out {
    std::vector<cd> channel_cube, range_cube;
    std::vector<double> power, cross;
  };
  Out run(const sim::CpiEcho& echo, cl::fft::FftBackend backend = cl::fft::FftBackend::vkfft) {
    dsp::EchoSynthesizer synth(ctx, radar, echo.tables, echo.scatterers, dsp::Precision::single);
    synth.synthesize(sim::build_echo_table(echo, radar));
    dsp::Beamformer bf(ctx, radar, false, false, dsp::Precision::single);
    const sim::UniformLinearArray array(radar);
    dsp::BeamSet beams{array.sum_weights(0.0), {}};
    beams.difference = array.difference_weights(beams.sum);
    const std::size_t cells = static_cast<std::size_t>(radar.n_p) * radar.samples_per_pri;
    cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(radar.n_p) * radar.channels * radar.n_fft * 8, "channel cube"),
        power(ctx, cells * 4, "power cube"), cross(ctx, cells * 4, "cross cube"), status(ctx, 4, "chain status");
    status.fill_zero(ctx.queue());
    bf.form_factorised(synth.signal(), echo.channel_gains, beams, {{3, 0}, 0, 0}, cube);
    Out out;
    out.channel_cube = dsp::read_complex(ctx.queue(), cube, dsp::Precision::single);
    dsp::RangeDopplerProcessor rd(ctx, radar, engine::processing_setup(scene.radar), backend, dsp::Precision::single);
    rd.compress_range(cube);
    out.range_cube = dsp::read_complex(ctx.queue(), cube, dsp::Precision::single);
    rd.doppler(cube);
    rd.power_cross(cube, power, &cross, status, false);
    out.power = dsp::read_reals(ctx.queue(), power, dsp::Precision::single);
    out.cross = dsp::read_reals(ctx.queue(), cross, dsp::Precision::single);
    return out;
  }

  // Point returns with the given first-pulse delay, Doppler and amplitude;
  // the delay moves from pulse to pulse as a constant Doppler implies,
  // tau(p) = tau_0 - (f_D / f_c) p PRI (the pulse-to-pulse phase). Beam gains
  // 1 (sum) and 0 (difference).
  sim::CpiEcho point(std::vector<std::tuple<double, double, double>> returns) const {
    sim::CpiEcho e;
    e.tables = 1;
    e.pulses = radar.n_p;
    e.scatterers = static_cast<int>(returns.size());
    for (int p = 0; p < radar.n_p; ++p)
      for (auto [delay, doppler, amp] : returns)
        e.returns.push_back({delay - doppler / radar.f_c * p * radar.pri, doppler, amp});
    e.channel_gains.assign(static_cast<std::size_t>(radar.n_p) * radar.channels, 0.0);
    for (int p = 0; p < radar.n_p; ++p) e.channel_gains[static_cast<std::size_t>(p) * radar.channels] = 1.0;
    return e;
  }
};

// A return at a known delay peaks at its range bin (and zero Doppler) with the
// compression gain: peak power / (input power x output noise gain) equals the
// number of pulse samples L = t_p f_s times the n_p coherent pulses, which is
// bw t_p x (f_s / bw) x n_p: the time-bandwidth product referred to noise in
// the signal band. Within 0.1 dB.
TEST(KernelRangeDoppler, MatchedFilterPeakBinAndCompressionGain) {
  Pipeline pl({"radar.r_win=none", "radar.d_win=none"});
  const int bin = 731;
  const double amp = 1e-6;
  const auto out = pl.run(pl.point({{bin / pl.radar.f_s, 0.0, amp}}));
  const auto& r = pl.radar;
  std::size_t best = 0;
  for (std::size_t i = 0; i < out.power.size(); ++i)
    if (out.power[i] > out.power[best]) best = i;
  EXPECT_EQ(best % r.samples_per_pri, static_cast<std::size_t>(bin));
  EXPECT_EQ(static_cast<int>(best / r.samples_per_pri), r.n_p / 2);
  // The beam sum of the factorised path has gain 1 here; the output noise
  // gain of the unwindowed filter and DFT is sum |h|^2 * n_p = L n_p.
  const double L = r.pulse_samples;
  const double gain = out.power[best] / (amp * amp * L * r.n_p);
  const double expected = r.bw * r.t_p * (r.f_s / r.bw) * r.n_p;
  EXPECT_NEAR(power_to_db(gain), power_to_db(expected), 0.1);
  // Range-only: one pulse of the range cube peaks at the bin with amplitude L A.
  EXPECT_NEAR(std::abs(out.range_cube[bin]) / (L * amp), 1.0, 0.0116);  // 0.1 dB
}

// Two returns 120 dB apart (range bins 500 and 1300, Doppler bins +10 and -7,
// bin centres, no window) are both found: the weak one is a local maximum at
// its cell, 120 dB under the strong one, and what the strong return alone
// leaves in that cell (its range and Doppler nulls, plus fp32 rounding) is
// more than 20 dB below the weak return.
TEST(KernelRangeDoppler, TwoReturns120dBApartAreBothFound) {
  Pipeline pl({"radar.r_win=none", "radar.d_win=none"});
  const auto& r = pl.radar;
  const double fd_bin = r.prf / r.n_p;
  const auto both = pl.run(pl.point({{500 / r.f_s, 10 * fd_bin, 1.0}, {1300 / r.f_s, -7 * fd_bin, 1e-6}}));
  const auto strong_only = pl.run(pl.point({{500 / r.f_s, 10 * fd_bin, 1.0}}));
  const std::size_t n_s = static_cast<std::size_t>(r.samples_per_pri);
  const std::size_t strong = static_cast<std::size_t>(r.n_p / 2 + 10) * n_s + 500;
  const std::size_t weak = static_cast<std::size_t>(r.n_p / 2 - 7) * n_s + 1300;
  EXPECT_NEAR(power_to_db(both.power[strong] / both.power[weak]), 120.0, 0.1);
  EXPECT_GT(power_to_db(both.power[weak] / std::max(strong_only.power[weak], 1e-300)), 20.0);
  for (int dd = -1; dd <= 1; ++dd)
    for (int rr = -1; rr <= 1; ++rr)
      if (dd || rr) EXPECT_LT(both.power[weak + static_cast<std::ptrdiff_t>(dd) * n_s + rr], both.power[weak]);
}

// Doppler sidelobes of each window against its design level, within 1 dB: a
// tone swept over 16 sub-bin offsets so the DFT samples the sidelobes' peaks;
// levels relative to the coherent peak (sum w)^2 A^2 (L A after range),
// outside the main lobe (first nulls at 2 bins for hamming and hann, 3 for
// blackman; 3 for the 35 dB taylor and chebyshev, whose skirts reach further).
TEST(KernelRangeDoppler, DopplerSidelobesMatchTheWindowDesign) {
  for (auto [name, design_db, mainlobe_bins] : {std::tuple{"hamming", -42.7, 2}, std::tuple{"hann", -31.5, 2},
                                                std::tuple{"blackman", -58.1, 3}, std::tuple{"taylor", -35.0, 3},
                                                std::tuple{"chebyshev", -35.0, 3}}) {
    Pipeline pl({"radar.r_win=none", std::string("radar.d_win=") + name, "radar.d_win_sll_db=35.0"});
    const auto& r = pl.radar;
    const auto w = dsp::make_window(*scenario::parse_choice<scenario::Window>(name), static_cast<std::size_t>(r.n_p), 35.0, 4);
    double sum_w = 0;
    for (double v : w) sum_w += v;
    const std::size_t n_s = static_cast<std::size_t>(r.samples_per_pri);
    const int bin = 900;
    double worst = 0;
    for (int k = 0; k < 16; ++k) {
      const double offset = 5 + k / 16.0;  // Doppler bins
      const auto out = pl.run(pl.point({{bin / r.f_s, offset * r.prf / r.n_p, 1e-3}}));
      const double peak = std::pow(sum_w * r.pulse_samples * 1e-3, 2);
      for (int dd = 0; dd < r.n_p; ++dd) {
        const double dist = std::abs(dd - (r.n_p / 2 + offset));
        if (std::min(dist, r.n_p - dist) <= mainlobe_bins) continue;
        worst = std::max(worst, out.power[static_cast<std::size_t>(dd) * n_s + bin] / peak);
      }
    }
    EXPECT_NEAR(power_to_db(worst), design_db, 1.0) << name;
  }
}

// Range sidelobes of the windowed matched filter: with a time-bandwidth
// product of 500 the LFM maps time onto frequency closely enough that the
// compressed pulse's sidelobes follow the window's design level (within
// 1 dB). Delays swept over 8 sub-sample offsets to sample the lobes' peaks;
// relative to the coherent peak (sum w_r)^2 A^2. (Chebyshev's equal far
// sidelobes are lifted ~1.7 dB by the chirp's Fresnel ripple in range; its
// design level holds in Doppler, above.)
TEST(KernelRangeDoppler, RangeSidelobesMatchTheWindowDesign) {
  for (auto [name, design_db, mainlobe_bins] : {std::tuple{"taylor", -35.0, 4}, std::tuple{"hamming", -42.7, 4}}) {
    Pipeline pl({std::string("radar.r_win=") + name, "radar.r_win_sll_db=35.0", "radar.d_win=none",
                 "radar.t_p=50e-6"});
    const auto& r = pl.radar;
    const auto w = dsp::make_window(*scenario::parse_choice<scenario::Window>(name), static_cast<std::size_t>(r.pulse_samples), 35.0, 4);
    double sum_w = 0;
    for (double v : w) sum_w += v;
    const std::size_t n_s = static_cast<std::size_t>(r.samples_per_pri);
    double worst = 0;
    for (int k = 0; k < 8; ++k) {
      const double delay_bins = 900 + k / 8.0;
      const auto out = pl.run(pl.point({{delay_bins / r.f_s, 0.0, 1e-3}}));
      const double peak = std::pow(sum_w * 1e-3 * r.n_p, 2);
      const std::size_t row = static_cast<std::size_t>(r.n_p / 2) * n_s;
      for (int rr = 600; rr < 1200; ++rr)
        if (std::abs(rr - delay_bins) > mainlobe_bins) worst = std::max(worst, out.power[row + rr] / peak);
    }
    EXPECT_NEAR(power_to_db(worst), design_db, 1.0) << name;
  }
}

// Each kernel against its fp64 reference on the default scene (noise on):
// the range cube and the power cube, relative L2 error, for every backend.
TEST(KernelRangeDoppler, DefaultSceneMatchesTheReference) {
  Pipeline pl({}, false);
  const auto& r = pl.radar;
  const sim::Trajectory traj(pl.scene.trajectory);
  const sim::TargetRcsModel rcs(pl.scene.rcs, {1, 0});
  const auto unit = sim::make_units(pl.scene.multi)[0];
  const sim::EchoModel model(r, traj, rcs, false);
  auto echo = model.cpi(unit, 2.0, 0.0);
  for (auto backend : {cl::fft::FftBackend::vkfft, cl::fft::FftBackend::clfft, cl::fft::FftBackend::fftw}) {
    const auto out = pl.run(echo, backend);
    const auto ref = dsp::reference::range_doppler(out.channel_cube, r, engine::processing_setup(pl.scene.radar));
    auto rel = [](const auto& a, const auto& b) {
      double num = 0, den = 0;
      for (std::size_t i = 0; i < a.size(); ++i) {
        num += std::norm(a[i] - b[i]);
        den += std::norm(b[i]);
      }
      return std::sqrt(num / den);
    };
    // fp32 FFTs: 1e-6 log2(n_fft) for each of the three transforms.
    EXPECT_LT(rel(out.range_cube, ref.range_cube), 3e-6 * std::log2(r.n_fft)) << cl::fft::backend_name(backend);
    EXPECT_LT(rel(out.power, ref.power), 6e-6 * std::log2(r.n_fft)) << cl::fft::backend_name(backend);
    EXPECT_LT(rel(out.cross, ref.cross), 6e-6 * std::log2(r.n_fft)) << cl::fft::backend_name(backend);
  }
}

}  // namespace
