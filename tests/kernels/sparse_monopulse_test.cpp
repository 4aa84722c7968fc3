// The sparse difference beam (kernels/sparse_monopulse.cl, dsp/sparse_monopulse.hpp)
// against the full path's cross cube on the device and against the fp64
// direct-transform reference, with receiver noise on.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "dsp/beamformer.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/reference/range_doppler_reference.hpp"
#include "dsp/reference/sparse_monopulse_reference.hpp"
#include "dsp/sparse_monopulse.hpp"
#include "scenario/loader.hpp"
#include "sim/array.hpp"
#include "sim/echo_table.hpp"
#include "support/device.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;
using cd = std::complex<double>;

struct Frame {
  scenario::Scene scene = scenario::load_default_scene({});
  sim::RadarParameters radar = sim::derive_radar(scene);
  sim::RadarParameters sum_only = [this] {
    auto r = radar;
    r.channels = 1;
    return r;
  }();
  cl::ClContext& ctx = test::device_context();
  std::size_t cells = static_cast<std::size_t>(radar.n_p) * radar.samples_per_pri;

  // Two returns (one strong, one near the end of the range window) with a
  // difference gain unlike the sum's, so cross is not a multiple of power.
  sim::CpiEcho echo() const {
    sim::CpiEcho e;
    e.tables = 1;
    e.pulses = radar.n_p;
    e.scatterers = 2;
    const double tau[2] = {2 * 6000.0 / 299792458.0, 2 * 14800.0 / 299792458.0};
    const double fd[2] = {900.0, -2100.0};
    for (int p = 0; p < radar.n_p; ++p)
      for (int s = 0; s < 2; ++s) e.returns.push_back({tau[s] - fd[s] / radar.f_c * p * radar.pri, fd[s], s ? 3e-6 : 1e-5});
    e.channel_gains.resize(static_cast<std::size_t>(radar.n_p) * radar.channels);
    for (int p = 0; p < radar.n_p; ++p) {
      e.channel_gains[2 * p] = cd(1.0, 0.0);
      e.channel_gains[2 * p + 1] = cd(0.31, -0.17);
    }
    return e;
  }

  // The tested cells: the strong return's peak region, cells of the last
  // range bins (the correlation runs past n_s there), Doppler rows 0 and
  // n_p - 1, and random cells (noise only).
  std::vector<std::uint32_t> test_cells(const std::vector<double>& power) const {
    const auto n_s = static_cast<std::uint32_t>(radar.samples_per_pri), n_p = static_cast<std::uint32_t>(radar.n_p);
    std::vector<std::uint32_t> out;
    std::uint32_t peak = 0;
    for (std::uint32_t i = 0; i < power.size(); ++i)
      if (power[i] > power[peak]) peak = i;
    for (int dr = -2; dr <= 2; ++dr) out.push_back(static_cast<std::uint32_t>(static_cast<int>(peak) + dr));
    for (std::uint32_t r : {0u, n_s - 300, n_s - 150, n_s - 2, n_s - 1}) out.push_back(r);
    for (std::uint32_t r : {7u, 999u}) out.push_back((n_p - 1) * n_s + r);
    std::mt19937 rng(5);
    for (int i = 0; i < 40; ++i) out.push_back(static_cast<std::uint32_t>(rng() % (n_p * n_s)));
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
  }
};

dsp::BeamSet beams_for(const sim::RadarParameters& radar) {
  const sim::UniformLinearArray array(radar);
  dsp::BeamSet b{array.sum_weights(0.0), {}};
  b.difference = array.difference_weights(b.sum);
  return b;
}

// Three CPIs (noise epochs 0..2) through the full path (cross accumulated as
// an incoherent frame does) and through the sparse path; the cross terms at
// the tested cells agree within fp32 rounding, and each agrees with the fp64
// direct transform of the very samples the beamformer wrote.
TEST(KernelSparseMonopulse, CrossAtCellsEqualsTheFullCubeAndTheFp64Reference) {
  Frame f;
  const auto& radar = f.radar;
  const int cpis = 3;
  const auto echo = f.echo();
  const auto beams = beams_for(radar);
  dsp::EchoSynthesizer synth(f.ctx, radar, 1, echo.scatterers, dsp::Precision::single);
  synth.synthesize(sim::build_echo_table(echo, radar));
  dsp::Beamformer bf(f.ctx, radar, false, false, dsp::Precision::single);
  const auto fft = cl::fft::FftBackend::fftw;
  dsp::RangeDopplerProcessor full(f.ctx, radar, engine::processing_setup(f.scene.radar), fft, dsp::Precision::single);
  dsp::RangeDopplerProcessor sum_only(f.ctx, f.sum_only, engine::processing_setup(f.scene.radar), fft, dsp::Precision::single);
  dsp::SparseMonopulse sparse(f.ctx, radar, engine::processing_setup(f.scene.radar), dsp::Precision::single);
  const std::size_t n_p = radar.n_p, n_s = radar.samples_per_pri, n_fft = radar.n_fft;
  cl::DeviceBuffer cube2(f.ctx, n_p * 2 * n_fft * 8, "channel cube"), cube1(f.ctx, n_p * n_fft * 8, "channel cube"),
      power(f.ctx, f.cells * 4, "power"), cross(f.ctx, f.cells * 4, "cross"), power1(f.ctx, f.cells * 4, "power"),
      status(f.ctx, 4, "status");
  status.fill_zero(f.ctx.queue());
  std::vector<std::vector<cd>> sum_beams, difference_beams;
  std::vector<double> last_power;
  for (int k = 0; k < cpis; ++k) {
    const dsp::NoiseCounter noise{{11, 2}, 1, static_cast<std::uint32_t>(k)};
    bf.form_factorised(synth.signal(), echo.channel_gains, beams, noise, cube2);
    const auto raw = dsp::read_complex(f.ctx.queue(), cube2, dsp::Precision::single);
    std::vector<cd> s(n_p * n_s), d(n_p * n_s);
    for (std::size_t p = 0; p < n_p; ++p)
      for (std::size_t n = 0; n < n_s; ++n) {
        s[p * n_s + n] = raw[p * 2 * n_fft + n];
        d[p * n_s + n] = raw[p * 2 * n_fft + n_fft + n];
      }
    sum_beams.push_back(s);
    difference_beams.push_back(d);
    full.compress_range(cube2);
    full.doppler(cube2);
    full.power_cross(cube2, power, &cross, status, k > 0);

    bf.form_factorised(synth.signal(), echo.channel_gains, beams, noise, cube1, nullptr,
                       {&sparse.difference_beam(), sparse.difference_offset(k)});
    sum_only.compress_range(cube1);
    sum_only.doppler(cube1);
    sum_only.power_cross(cube1, power1, nullptr, status, false, nullptr, &sparse.sum_spectra(),
                         static_cast<cl_uint>(k * f.cells));
    if (k == 0) last_power = dsp::read_reals(f.ctx.queue(), power1, dsp::Precision::single);
  }
  // The kept difference beam is the full cube's channel 1, noise included, bit for bit.
  const auto kept = dsp::read_complex(f.ctx.queue(), sparse.difference_beam(), dsp::Precision::single);
  const std::size_t pad = radar.samples_padded;
  for (int k = 0; k < cpis; ++k)
    for (std::size_t p = 0; p < n_p; ++p)
      for (std::size_t n = 0; n < n_s; ++n)
        ASSERT_EQ(kept[(k * n_p + p) * pad + n], difference_beams[k][p * n_s + n]) << "cpi " << k << " p " << p << " n " << n;

  const auto full_cross = dsp::read_reals(f.ctx.queue(), cross, dsp::Precision::single);
  const auto ids = f.test_cells(last_power);
  std::vector<dsp::DetectedCell> cells;
  for (auto id : ids) cells.push_back({id, 0, 0, 0});
  sparse.cross_at(cells, 0, cpis, 1.0);
  // Binary frames read one slot: the last CPI alone.
  std::vector<dsp::DetectedCell> last = cells;
  sparse.cross_at(last, cpis - 1, 1, 1.0);

  // Tolerance: fp32 rounding of an FFT bin is relative to the energy of the
  // whole transform, not to the bin (cells at the end of the range window,
  // where the correlation covers a few samples, are small), so the bound is
  // 1e-5 (|S| + rms S)(|D| + rms D) per CPI, rms over the tested cells: ~10x
  // the observed worst case, and far below any monopulse effect (the
  // ratio's noise is ~1e-1).
  std::vector<std::vector<cd>> S(cells.size()), D(cells.size());
  std::vector<double> rms_s(cpis, 0.0), rms_d(cpis, 0.0);
  for (std::size_t i = 0; i < cells.size(); ++i)
    for (int k = 0; k < cpis; ++k) {
      S[i].push_back(dsp::reference::beam_value_at_cell(sum_beams[k], radar, engine::processing_setup(f.scene.radar), cells[i].cell));
      D[i].push_back(dsp::reference::beam_value_at_cell(difference_beams[k], radar, engine::processing_setup(f.scene.radar), cells[i].cell));
      rms_s[k] += std::norm(S[i][k]) / cells.size();
      rms_d[k] += std::norm(D[i][k]) / cells.size();
    }
  for (std::size_t i = 0; i < cells.size(); ++i) {
    double ref = 0, ref_last = 0, scale = 0, scale_last = 0;
    for (int k = 0; k < cpis; ++k) {
      const double term = (D[i][k] * std::conj(S[i][k])).real();
      const double bound = (std::abs(S[i][k]) + std::sqrt(rms_s[k])) * (std::abs(D[i][k]) + std::sqrt(rms_d[k]));
      ref += term;
      scale += bound;
      if (k == cpis - 1) {
        ref_last = term;
        scale_last = bound;
      }
    }
    EXPECT_NEAR(cells[i].cross, full_cross[cells[i].cell], 1e-5 * scale) << "cell " << cells[i].cell;
    EXPECT_NEAR(cells[i].cross, ref, 1e-5 * scale) << "cell " << cells[i].cell;
    EXPECT_NEAR(last[i].cross, ref_last, 1e-5 * scale_last) << "cell " << cells[i].cell;
  }
}

// The direct form is the FFT form: in fp64 the reference's direct transform
// equals reference::range_doppler's cross cube (FFT correlation, FFT Doppler)
// to 1e-9 of |S||D| at every tested cell, edges of the range window included.
TEST(KernelSparseMonopulse, DirectTransformEqualsTheFftChainInFp64) {
  Frame f;
  const auto& radar = f.radar;
  const std::size_t n_p = radar.n_p, n_s = radar.samples_per_pri, n_fft = radar.n_fft;
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<cd> cube(n_p * 2 * n_fft, 0.0), s(n_p * n_s), d(n_p * n_s);
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t n = 0; n < n_s; ++n) {
      s[p * n_s + n] = cube[p * 2 * n_fft + n] = cd(g(rng), g(rng));
      d[p * n_s + n] = cube[p * 2 * n_fft + n_fft + n] = cd(g(rng), g(rng));
    }
  const auto full = dsp::reference::range_doppler(cube, radar, engine::processing_setup(f.scene.radar));
  std::vector<std::uint32_t> ids = f.test_cells(full.power);
  for (auto id : ids) {
    const cd S = dsp::reference::beam_value_at_cell(s, radar, engine::processing_setup(f.scene.radar), id);
    const cd D = dsp::reference::beam_value_at_cell(d, radar, engine::processing_setup(f.scene.radar), id);
    EXPECT_NEAR((D * std::conj(S)).real(), full.cross[id], 1e-9 * std::abs(S) * std::abs(D)) << "cell " << id;
    EXPECT_NEAR(std::norm(S), full.power[id], 1e-9 * std::norm(S)) << "cell " << id;
  }
}

}  // namespace
