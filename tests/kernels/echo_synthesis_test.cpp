// Echo synthesis and beamforming kernels against the fp64 references
// (host/dsp/reference/echo_reference.cpp), with the tolerances stated at each test.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <numeric>

#include "core/constants.hpp"
#include "dsp/beamformer.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/reference/echo_reference.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_table.hpp"
#include "sim/radar_equation.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;
using cd = std::complex<double>;

sim::RadarParameters radar_for(const std::vector<std::string>& overrides) {
  return sim::derive_radar(scenario::load_default_scene(overrides));
}

std::vector<cd> synthesize_on_device(const sim::CpiEcho& echo, const sim::RadarParameters& r,
                                     dsp::Precision p = dsp::Precision::single) {
  auto& ctx = test::device_context();
  dsp::EchoSynthesizer synth(ctx, r, echo.tables, echo.scatterers, p);
  synth.synthesize(sim::build_echo_table(echo, r));
  return dsp::read_complex(ctx.queue(), synth.signal(), p);
}

double relative_l2(const std::vector<cd>& a, const std::vector<cd>& b) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += std::norm(a[i] - b[i]);
    den += std::norm(b[i]);
  }
  return den > 0 ? std::sqrt(num / den) : std::sqrt(num);
}

sim::CpiEcho single_return(const sim::RadarParameters& r, double delay_s, double doppler_hz, cd amplitude) {
  sim::CpiEcho e;
  e.tables = 1;
  e.pulses = r.n_p;
  e.scatterers = 1;
  for (int p = 0; p < r.n_p; ++p) e.returns.push_back({delay_s, doppler_hz, amplitude});
  return e;
}

// Long range in fp32 at 10 GHz: every in-window sample's phase within 1e-3 rad
// and magnitude within 1e-5 relative of the fp64 reference. The PRF is set so
// the range is inside the unambiguous window.
TEST(KernelEchoSynthesis, LongRangeFp32PhaseAndMagnitude) {
  for (double range_km : {1.0, 10.0, 30.0, 100.0}) {
    const double range = range_km * 1e3;
    const double prf = std::floor(kSpeedOfLight / (2 * (range + 3000.0)) / 10) * 10;
    const auto r = radar_for({"radar.prf=" + std::to_string(std::min(prf, 10000.0)), "radar.n_p=4",
                              "radar.rng_limits=[100.0, 500.0]", "radar.detect_type=threshold"});
    const auto echo = single_return(r, 2 * range / kSpeedOfLight, 1873.25, cd(3e-7, -1e-7));
    const auto got = synthesize_on_device(echo, r);
    const auto ref = dsp::reference::synthesize_signal(echo, r);
    double worst_phase = 0, worst_mag = 0;
    int compared = 0;
    for (std::size_t i = 0; i < ref.size(); ++i) {
      if (std::abs(ref[i]) == 0) {
        EXPECT_EQ(std::abs(got[i]), 0.0) << "sample " << i << " outside the pulse must be exactly zero";
        continue;
      }
      ++compared;
      worst_phase = std::max(worst_phase, std::abs(std::arg(got[i] / ref[i])));
      worst_mag = std::max(worst_mag, std::abs(std::abs(got[i]) / std::abs(ref[i]) - 1));
    }
    EXPECT_EQ(compared, 4 * r.pulse_samples) << range_km << " km";
    EXPECT_LT(worst_phase, 1e-3) << range_km << " km";
    EXPECT_LT(worst_mag, 1e-5) << range_km << " km";
  }
}

// R and R + lambda/2: the carrier phase differs by exactly 2 pi, so the two
// echoes differ only by the physical envelope shift of lambda/c (a few 1e-3
// of the chirp phase at the pulse edges). The kernel must reproduce that
// difference to 1e-5 relative: a fp32 carrier phase would make it O(1).
TEST(KernelEchoSynthesis, HalfWavelengthApartGiveTheSameEcho) {
  for (double range_km : {1.0, 10.0, 30.0, 100.0}) {
    const double range = range_km * 1e3;
    const double prf = std::floor(kSpeedOfLight / (2 * (range + 3000.0)) / 10) * 10;
    const auto r = radar_for({"radar.prf=" + std::to_string(std::min(prf, 10000.0)), "radar.n_p=2",
                              "radar.rng_limits=[100.0, 500.0]", "radar.detect_type=threshold"});
    const double tau1 = 2 * range / kSpeedOfLight, tau2 = 2 * (range + r.lambda / 2) / kSpeedOfLight;
    // Both delays must select the same samples for a like-for-like comparison.
    ASSERT_EQ(sim::pulse_sample_window(tau1, r.t_p, r.f_s).first, sim::pulse_sample_window(tau2, r.t_p, r.f_s).first);
    const auto e1 = single_return(r, tau1, 0.0, 1e-6), e2 = single_return(r, tau2, 0.0, 1e-6);
    const auto g1 = synthesize_on_device(e1, r), g2 = synthesize_on_device(e2, r);
    const auto r1 = dsp::reference::synthesize_signal(e1, r), r2 = dsp::reference::synthesize_signal(e2, r);
    double physical = 0, excess = 0, norm = 0;
    for (std::size_t i = 0; i < r1.size(); ++i) {
      physical += std::norm(r2[i] - r1[i]);
      excess += std::norm((g2[i] - g1[i]) - (r2[i] - r1[i]));
      norm += std::norm(r1[i]);
    }
    EXPECT_LT(std::sqrt(physical / norm), 5e-3) << range_km << " km: the envelope shift of lambda/c";
    EXPECT_LT(std::sqrt(excess / norm), 1e-5) << range_km << " km";
  }
}

// A moving scatterer's pulse-to-pulse phase at a fixed sample is a straight
// line (per-pulse geometry, no per-CPI staircase), with the Doppler slope.
TEST(KernelEchoSynthesis, MovingScattererPhaseIsAStraightLine) {
  const auto scene = scenario::load_default_scene({"target.trajectory.model=linear",
                                                   "target.trajectory.pos_st=[0.0, 0.0, 0.0]",
                                                   "target.trajectory.vel_st=[-30.0, 0.0, 0.0]",
                                                   "target.rcs.rcs_model=constant", "multi.num_receivers=1"});
  const auto r = sim::derive_radar(scene);
  const sim::Trajectory traj(scene.trajectory);
  const sim::TargetRcsModel rcs(scene.rcs, {1, 0});
  const sim::EchoModel model(r, traj, rcs, false);
  const auto unit = sim::make_units(scene.multi)[0];
  const auto echo = model.cpi(unit, 0.0, 0.0);
  const auto got = synthesize_on_device(echo, r);
  const auto win = sim::pulse_sample_window(echo.at(0, 0, 0).delay_s, r.t_p, r.f_s);
  const std::size_t n = static_cast<std::size_t>(win.first + r.pulse_samples / 2);
  std::vector<double> phase(static_cast<std::size_t>(r.n_p));
  for (int p = 0; p < r.n_p; ++p) phase[p] = std::arg(got[static_cast<std::size_t>(p) * r.samples_padded + n]);
  for (std::size_t p = 1; p < phase.size(); ++p) phase[p] = phase[p - 1] + wrap_pi(phase[p] - phase[p - 1]);
  // Least-squares line.
  const double m = static_cast<double>(phase.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t p = 0; p < phase.size(); ++p) {
    sx += p;
    sy += phase[p];
    sxx += static_cast<double>(p * p);
    sxy += p * phase[p];
  }
  const double slope = (m * sxy - sx * sy) / (m * sxx - sx * sx), icept = (sy - slope * sx) / m;
  double worst = 0;
  for (std::size_t p = 0; p < phase.size(); ++p) worst = std::max(worst, std::abs(phase[p] - (icept + slope * p)));
  EXPECT_LT(worst, 1e-3);
  // Closing at 30 m/s: f_D = 2 v / lambda; phase advance 2 pi f_D PRI per pulse
  // (the unit at x = -4 km sees the target at x = 0 approach along -x ... receding here).
  const double expected = kTwoPi * echo.at(0, 0, 0).doppler_hz * r.pri;
  EXPECT_NEAR(slope, wrap_pi(expected), 1e-3 * std::abs(expected) + 1e-6);
}

TEST(KernelEchoSynthesis, DegenerateScenesGiveExactZerosOrPartialPulses) {
  const auto r = radar_for({"radar.n_p=4", "radar.detect_type=threshold"});
  // Zero scatterers.
  sim::CpiEcho none;
  none.tables = 1;
  none.pulses = r.n_p;
  none.scatterers = 0;
  for (const auto& v : synthesize_on_device(none, r)) ASSERT_EQ(v, cd(0, 0));
  // Zero amplitude.
  for (const auto& v : synthesize_on_device(single_return(r, 3e-5, 100.0, 0.0), r)) ASSERT_EQ(v, cd(0, 0));
  // Beyond the receive window.
  for (const auto& v : synthesize_on_device(single_return(r, 1.5 * r.pri, 0.0, 1.0), r)) ASSERT_EQ(v, cd(0, 0));
  // Straddling the end of the window: a partial pulse.
  const double straddle = (r.samples_per_pri - r.pulse_samples / 2) / r.f_s;
  const auto e = single_return(r, straddle, 500.0, 1e-3);
  const auto got = synthesize_on_device(e, r), ref = dsp::reference::synthesize_signal(e, r);
  int nonzero = 0;
  for (std::size_t i = 0; i < got.size(); ++i) {
    ASSERT_TRUE(std::isfinite(got[i].real()) && std::isfinite(got[i].imag()));
    if (ref[i] == cd(0, 0)) {
      ASSERT_EQ(got[i], cd(0, 0)) << i;
    } else {
      ++nonzero;
      ASSERT_LT(std::abs(got[i] - ref[i]) / std::abs(ref[i]), 2e-5) << i;
    }
  }
  EXPECT_EQ(nonzero, r.n_p * (r.pulse_samples / 2));
}

// The default scene (factorised and per-element): kernel cube vs fp64
// reference, relative L2 error below 1e-5, signal and beamformed cube with noise.
TEST(KernelEchoSynthesis, DefaultSceneMatchesReference) {
  const auto scene = scenario::load_default_scene();
  const auto r = sim::derive_radar(scene);
  const sim::Trajectory traj(scene.trajectory);
  const sim::TargetRcsModel rcs(scene.rcs, {1, 0});
  const auto unit = sim::make_units(scene.multi)[0];
  const double t0 = 2.0;
  const double steer = sim::line_of_sight(unit, traj.at(t0).position).angle_rad;
  auto& ctx = test::device_context();
  for (bool per_element : {false, true}) {
    const sim::EchoModel model(r, traj, rcs, per_element);
    const auto echo = model.cpi(unit, t0, steer);
    dsp::EchoSynthesizer synth(ctx, r, echo.tables, echo.scatterers, dsp::Precision::single);
    synth.synthesize(sim::build_echo_table(echo, r));
    const auto signal = dsp::read_complex(ctx.queue(), synth.signal(), dsp::Precision::single);
    const auto ref_signal = dsp::reference::synthesize_signal(echo, r);
    EXPECT_LT(relative_l2(signal, ref_signal), 1e-5) << (per_element ? "per element" : "factorised");

    dsp::BeamSet beams{model.array().sum_weights(steer), {}};
    beams.difference = model.array().difference_weights(beams.sum);
    const dsp::NoiseCounter noise{{7, 1}, 0, 5};
    cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(r.n_p) * r.channels * r.n_fft * 8, "channel cube");
    dsp::Beamformer bf(ctx, r, per_element, true, dsp::Precision::single);
    if (per_element) bf.form_elements(synth.signal(), beams, noise, cube);
    else bf.form_factorised(synth.signal(), echo.channel_gains, beams, noise, cube);
    const auto got = dsp::read_complex(ctx.queue(), cube, dsp::Precision::single);
    const auto ref = dsp::reference::beamform(ref_signal, echo, beams, r, noise, per_element);
    EXPECT_LT(relative_l2(got, ref), 1e-5) << (per_element ? "per element" : "factorised");

    const auto basis = model.array().noise_basis(beams.sum, beams.difference);
    bf.materialise_elements(synth.signal(), per_element ? std::span<const cd>() : std::span<const cd>(echo.element_gains),
                            beams, basis, noise);
    const auto elements = dsp::read_complex(ctx.queue(), bf.element_cube(), dsp::Precision::single);
    const auto ref_elements = dsp::reference::element_cube(ref_signal, echo, basis, r, noise, per_element);
    EXPECT_LT(relative_l2(elements, ref_elements), 1e-5) << (per_element ? "per element" : "factorised");
  }
}

// The factorised path equals the per-element path to the phase bound the
// plan uses (0.05 rad across the array) for a compact target.
TEST(KernelEchoSynthesis, FactorisedAgreesWithPerElementForACompactTarget) {
  const auto scene = scenario::load_default_scene();
  const auto r = sim::derive_radar(scene);
  const sim::Trajectory traj(scene.trajectory);
  const sim::TargetRcsModel rcs(scene.rcs, {1, 0});
  const auto unit = sim::make_units(scene.multi)[1];
  const double t0 = 1.0, steer = sim::line_of_sight(unit, traj.at(t0).position).angle_rad;
  const sim::EchoModel fact(r, traj, rcs, false), elem(r, traj, rcs, true);
  const auto ef = fact.cpi(unit, t0, steer), ee = elem.cpi(unit, t0, steer);
  dsp::BeamSet beams{fact.array().sum_weights(steer), {}};
  beams.difference = fact.array().difference_weights(beams.sum);
  const dsp::NoiseCounter quiet{{1, 0}, 0, 0};
  auto rq = r;
  rq.noise_power_w = 0;  // compare signals only
  const auto cf = dsp::reference::beamform(dsp::reference::synthesize_signal(ef, r), ef, beams, rq, quiet, false);
  const auto ce = dsp::reference::beamform(dsp::reference::synthesize_signal(ee, r), ee, beams, rq, quiet, true);
  EXPECT_LT(relative_l2(cf, ce), 0.05);
}

// A noise-only element cube (>= 1e6 samples) has power k T0 f_s F per
// sample within 1%, independent real and imaginary parts of equal power, and
// beams with N (sum) times that power. 1% is > 6 sigma of the estimate
// (relative std sqrt(1/N) ~ 1e-3 for N = 1e6 complex samples).
TEST(KernelEchoSynthesis, NoiseHasThermalPowerAndIndependentQuadratures) {
  const auto scene = scenario::load_default_scene();
  const auto r = sim::derive_radar(scene);
  auto& ctx = test::device_context();
  sim::CpiEcho none;
  none.tables = 1;
  none.pulses = r.n_p;
  none.scatterers = 0;
  none.element_gains.assign(static_cast<std::size_t>(r.n_p) * r.n_ant, 1.0);
  none.channel_gains.assign(static_cast<std::size_t>(r.n_p) * r.channels, 1.0);
  dsp::EchoSynthesizer synth(ctx, r, 1, 0, dsp::Precision::single);
  synth.synthesize(sim::build_echo_table(none, r));
  const sim::UniformLinearArray array(r);
  dsp::BeamSet beams{array.sum_weights(deg_to_rad(17.0)), {}};
  beams.difference = array.difference_weights(beams.sum);
  dsp::Beamformer bf(ctx, r, false, true, dsp::Precision::single);
  const dsp::NoiseCounter noise{{2024, 0}, 1, 3};
  bf.materialise_elements(synth.signal(), none.element_gains, beams, array.noise_basis(beams.sum, beams.difference),
                          noise);
  const auto x = dsp::read_complex(ctx.queue(), bf.element_cube(), dsp::Precision::single);
  ASSERT_GE(x.size(), 1000000u);
  double re2 = 0, im2 = 0, reim = 0;
  for (const auto& v : x) {
    re2 += v.real() * v.real();
    im2 += v.imag() * v.imag();
    reim += v.real() * v.imag();
  }
  const double n = static_cast<double>(x.size());
  const double ktbf = kBoltzmann * kReferenceTemperature * r.f_s * r.noise_figure;
  EXPECT_NEAR((re2 + im2) / n / ktbf, 1.0, 0.01);
  EXPECT_NEAR(re2 / im2, 1.0, 0.01);
  EXPECT_LT(std::abs(reim / n) / (ktbf / 2), 4.0 / std::sqrt(n));  // correlation coefficient within 4 sigma of 0
  // Neighbouring elements independent too (B unitary).
  double cross = 0;
  const std::size_t plane = static_cast<std::size_t>(r.n_p) * r.samples_per_pri;
  for (std::size_t i = 0; i < plane; ++i) cross += std::real(x[i] * std::conj(x[plane + i]));
  EXPECT_LT(std::abs(cross / static_cast<double>(plane)) / (ktbf / 2), 4.0 / std::sqrt(static_cast<double>(plane)) * 2);

  cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(r.n_p) * r.channels * r.n_fft * 8, "channel cube");
  bf.form_factorised(synth.signal(), none.channel_gains, beams, noise, cube);
  const auto y = dsp::read_complex(ctx.queue(), cube, dsp::Precision::single);
  double sum_power = 0;
  for (int p = 0; p < r.n_p; ++p)
    for (int s = 0; s < r.samples_per_pri; ++s)
      sum_power += std::norm(y[static_cast<std::size_t>(p) * r.channels * r.n_fft + s]);
  EXPECT_NEAR(sum_power / (r.n_p * r.samples_per_pri) / (r.n_ant * ktbf), 1.0, 0.02);
  // The beams equal the beamformed element cube (same noise numbers).
  for (int s : {0, 777, 1999}) {
    cd beam = 0;
    for (int e = 0; e < r.n_ant; ++e)
      beam += std::conj(beams.sum[static_cast<std::size_t>(e)]) * x[static_cast<std::size_t>(e) * plane + s];
    EXPECT_LT(std::abs(beam - y[static_cast<std::size_t>(s)]), 1e-4 * std::sqrt(ktbf * r.n_ant)) << s;
  }
}

}  // namespace

namespace {

// The seed's CalculateSNR against the simulation: a constant-RCS point target
// on broadside, at a range-bin centre and zero Doppler, beam on it; a plain
// fp64 matched filter and Doppler DFT of the synthesised channel cube (not
// the processing kernels). Mean over 8 seeds: E|peak|^2 / E|noise|^2 - 1
// equals the radar-equation SNR within 0.5 dB.
TEST(KernelEchoSynthesis, PeakSnrMatchesRadarEquation) {
  using namespace semta;
  const int range_bin = 534;
  const double bin_m = kSpeedOfLight / (2 * 20e6);
  const double x = range_bin * bin_m - 4000.0;
  const auto scene = scenario::load_default_scene({"target.trajectory.model=static",
                                                   "target.trajectory.pos_st=[" + std::to_string(x) + ", 0.0, 0.0]",
                                                   "target.rcs.rcs_model=constant", "target.rcs.ave_rcs=10.0",
                                                   "multi.num_receivers=1", "multi.timing_jitter=0.0"});
  const auto r = sim::derive_radar(scene);
  const sim::Trajectory traj(scene.trajectory);
  const sim::TargetRcsModel rcs(scene.rcs, {1, 0});
  const sim::EchoModel model(r, traj, rcs, false);
  const auto unit = sim::make_units(scene.multi)[0];
  const auto echo = model.cpi(unit, 0.0, 0.0);
  ASSERT_NEAR(echo.at(0, 0, 0).delay_s * r.f_s, range_bin, 1e-6);
  auto& ctx = test::device_context();
  dsp::EchoSynthesizer synth(ctx, r, 1, 1, dsp::Precision::single);
  synth.synthesize(sim::build_echo_table(echo, r));
  dsp::BeamSet beams{model.array().sum_weights(0.0), {}};
  beams.difference = model.array().difference_weights(beams.sum);
  dsp::Beamformer bf(ctx, r, false, false, dsp::Precision::single);
  cl::DeviceBuffer cube(ctx, static_cast<std::size_t>(r.n_p) * r.channels * r.n_fft * 8, "channel cube");

  std::vector<std::complex<double>> ref_pulse(static_cast<std::size_t>(r.pulse_samples));
  for (int n = 0; n < r.pulse_samples; ++n) {
    const double t = n / r.f_s - 0.5 * r.t_p;
    ref_pulse[static_cast<std::size_t>(n)] = std::polar(1.0, kPi * r.chirp_rate * t * t);
  }
  auto cell = [&](const std::vector<std::complex<double>>& y, int bin, int doppler) {
    std::complex<double> acc = 0;
    for (int p = 0; p < r.n_p; ++p) {
      std::complex<double> mf = 0;
      for (int n = 0; n < r.pulse_samples && bin + n < r.samples_per_pri; ++n)
        mf += y[static_cast<std::size_t>(p) * r.channels * r.n_fft + bin + n] * std::conj(ref_pulse[static_cast<std::size_t>(n)]);
      acc += mf * std::polar(1.0, -kTwoPi * p * doppler / r.n_p);
    }
    return std::norm(acc);
  };
  double peak = 0, noise = 0;
  int noise_cells = 0;
  for (std::uint32_t seed = 1; seed <= 8; ++seed) {
    bf.form_factorised(synth.signal(), echo.channel_gains, beams, {{seed, 0}, 0, 0}, cube);
    const auto y = dsp::read_complex(ctx.queue(), cube, dsp::Precision::single);
    peak += cell(y, range_bin, 0);
    for (int k = 0; k < 400; ++k) {
      noise += cell(y, 700 + 3 * k, (k * 5) % r.n_p);
      ++noise_cells;
    }
  }
  const double measured = (peak / 8) / (noise / noise_cells) - 1;
  const double expected = sim::radar_equation_snr(r, db_to_power(10.0), range_bin * bin_m);
  EXPECT_NEAR(power_to_db(measured), power_to_db(expected), 0.5)
      << "measured " << power_to_db(measured) << " dB, CalculateSNR " << power_to_db(expected) << " dB";
}

}  // namespace
