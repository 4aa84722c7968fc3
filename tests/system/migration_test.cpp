// Binary M-of-N with range-migration compensation (the seed's Figure 6): a
// target moving several range bins per CPI is confirmed with the
// compensation and missed without it.
#include <gtest/gtest.h>

#include "core/constants.hpp"
#include "dsp/device_chain.hpp"
#include "engine/run_setup.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_table.hpp"
#include "support/device.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;

// S-band, 150 MHz: 1 m range bins; 480 m/s closing at prf 20 kHz (Doppler
// unambiguous to 500 m/s) moves the target 3.1 m = 3.1 range bins per 6.4 ms CPI.
std::vector<dsp::DetectedCell> one_frame(bool compensate, const sim::RadarParameters** radar_out = nullptr) {
  static const scenario::Scene scene = scenario::load_default_scene(
      {"radar.f_c=3e9", "radar.bw=150e6", "radar.f_s=150e6", "radar.t_p=2e-6", "radar.prf=20e3", "radar.n_p=128",
       "radar.rng_limits=[1000.0, 7000.0]", "radar.beamwidth=12.8", "radar.int_type=binary",
       "target.rcs.rcs_model=constant", "target.rcs.ave_rcs=20.0", "target.trajectory.model=linear",
       "target.trajectory.pos_st=[2000.0, 0.0, 0.0]", "target.trajectory.vel_st=[-480.0, 0.0, 0.0]",
       "multi.num_receivers=1", "multi.timing_jitter=0.0", "multi.simulation_time=0.1"});
  static const engine::RunSetup setup(scene);
  if (radar_out) *radar_out = &setup.radar;
  dsp::ChainConfig c;
  c.radar = setup.radar;
  c.processing = engine::processing_setup(scene.radar);
  c.scatterers = setup.plan.scatterers;
  c.cfar = true;
  c.binary = true;
  c.incoherent = false;
  c.migration_compensation = compensate;
  c.fft = cl::fft::FftBackend::fftw;
  auto& ctx = test::device_context();
  dsp::DeviceChain chain(ctx, c);
  const sim::EchoModel model(setup.radar, setup.trajectory, setup.rcs, false);
  const auto& unit = setup.units[0];
  dsp::BeamSet beams{model.array().sum_weights(0.0), {}};
  beams.difference = model.array().difference_weights(beams.sum);
  chain.begin_frame(dsp::FrameIntegration::binary);
  for (int cpi = 0; cpi < setup.radar.cpi_per_frame; ++cpi) {
    const auto echo = model.cpi(unit, setup.clock.cpi_start(0, 0, cpi), 0.0);
    chain.process_cpi(echo, sim::build_echo_table(echo, setup.radar), beams, {}, {setup.key, 0, static_cast<std::uint32_t>(cpi)},
                      cpi);
  }
  return chain.end_frame();
}

TEST(SystemMigration, FastTargetConfirmedOnlyWithCompensation) {
  const sim::RadarParameters* r = nullptr;
  const auto with = one_frame(true, &r);
  const auto without = one_frame(false);
  // The target's range at the last CPI's centre: where compensation carries it.
  const double bins_per_cpi = 480.0 * r->cpi_s / r->range_bin_m;
  ASSERT_GT(bins_per_cpi, 3.0) << "the scene must move the target several bins per CPI";
  const double last_range = 6000.0 - 480.0 * (r->cpi_per_frame - 0.5) * r->cpi_s;  // unit at x = -4 km
  auto near_target = [&](const std::vector<dsp::DetectedCell>& cells) {
    int n = 0;
    for (const auto& c : cells) {
      const double range = r->range_of_bin(static_cast<double>(c.cell % r->samples_per_pri));
      if (std::abs(range - last_range) < 10 * r->range_bin_m) ++n;
    }
    return n;
  };
  EXPECT_GT(near_target(with), 0) << "compensated M-of-N must confirm the target";
  EXPECT_EQ(near_target(without), 0) << "without compensation the target's detections never line up 3 of 4";
}

}  // namespace
