// engine::Plan decides what is allocated: the device chain allocates exactly
// the buffers the plan lists (label by label, byte for byte), for scenes that
// leave different stages out.
#include <gtest/gtest.h>

#include "cl/fft/fft_plan.hpp"
#include "dsp/device_chain.hpp"
#include "engine/plan.hpp"
#include "engine/run.hpp"
#include "engine/run_setup.hpp"
#include "scenario/loader.hpp"
#include "support/device.hpp"

namespace {
using namespace semta;

std::map<std::string, std::size_t> planned(const engine::Plan& p) {
  std::map<std::string, std::size_t> m;
  for (const auto& b : p.buffers) m[b.name] += b.bytes;
  return m;
}

TEST(SystemPlanMemory, ChainAllocatesExactlyThePlannedBuffers) {
  const std::vector<std::vector<std::string>> scenes = {
      {},
      {"radar.int_type=binary"},
      {"radar.int_type=incoherent", "radar.detect_type=threshold"},
      {"target.rcs.rcs_model=constant", "multi.num_receivers=1"},
      {"target.rcs.dim=2000.0"},  // per-element synthesis
      {"simulation.save_mat=true"},
      {"radar.n_ant=1", "radar.beamwidth=120.0"},
      {"simulation.precision=double"},
      {"simulation.fixed_point=true"},
      {"simulation.fixed_point=true", "radar.detect_type=threshold", "radar.n_ant=1", "radar.beamwidth=120.0"},
  };
  for (const auto& overrides : scenes) {
    const engine::RunSetup setup(scenario::load_default_scene(overrides));
    cl::ClContext ctx(test::device_context().device());
    const auto c = engine::chain_config(setup, cl::fft::FftBackend::fftw);
    {
      dsp::DeviceChain chain(ctx, c);
      EXPECT_EQ(ctx.allocated_by_label(), planned(setup.plan)) << "scene overrides: " << ::testing::PrintToString(overrides);
      EXPECT_EQ(ctx.allocated_bytes(), setup.plan.device_bytes());
    }
    EXPECT_EQ(ctx.allocated_bytes(), 0u);  // everything released with the chain
  }
}

}  // namespace
