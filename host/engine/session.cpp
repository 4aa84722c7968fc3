#include "engine/session.hpp"

#include <algorithm>
#include <iostream>

#include "cl/device.hpp"
#include "cl/fft/backend_choice.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/run_setup.hpp"
#include "scenario/writer.hpp"

namespace semta::engine {
// Everything DeviceChain's constructor reads: the [radar] section (all the
// derived radar parameters come from it alone) and the plan's stage flags.
std::string Session::shape_key(const RunSetup& setup) {
  scenario::Scene radar_only;
  radar_only.radar = setup.scene.radar;
  radar_only.fixed_point = setup.scene.fixed_point;
  const auto c = chain_config(setup, cl::fft::FftBackend::vkfft);
  // The chain variant: the integer chain is another shape.
  return scenario::write_scene_toml(radar_only, "") + "chain=" + std::string(to_string(setup.plan.chain)) + " tables=" + std::to_string(c.tables) +
         " scatterers=" + std::to_string(c.scatterers) + " per_element=" + std::to_string(c.per_element) +
         " element_cube=" + std::to_string(c.element_cube) + " cfar=" + std::to_string(c.cfar) +
         " binary=" + std::to_string(c.binary) + " incoherent=" + std::to_string(c.incoherent) +
         " fp64=" + std::to_string(c.precision == dsp::Precision::fp64) +
         " migration=" + std::to_string(c.migration_compensation) + " sparse_difference=" + std::to_string(c.sparse_difference);
}

Session::Session(const std::string& device, const std::optional<std::string>& fft) : device_(device) {
  if (fft) {
    if (!cl::fft::is_backend_request(*fft)) (void)cl::fft::parse_backend(*fft);  // InputError naming it
    fft_request_ = *fft;
  }
}

cl::ClContext& Session::context() {
  if (!ctx_) {
    Stopwatch started;
    ctx_.emplace(cl::select_device(device_));
    pending_setup_s_ += started.seconds();  // charged to the run that needed it; programs are compiled per shape
  }
  return *ctx_;
}

Session::~Session() = default;

std::vector<dsp::DeviceChain*> Session::lane_chains(ShapeChain& shape, const RunSetup& setup, int lanes) {
  std::vector<dsp::DeviceChain*> out{shape.chain.get()};
  while (static_cast<int>(shape.lanes.size()) + 1 < lanes) {
    ShapeChain::Lane lane;
    lane.ctx = std::make_unique<cl::ClContext>(ctx_->device(), ctx_->programs().dir());  // programs from the disk cache
    lane.chain = std::make_unique<dsp::DeviceChain>(*lane.ctx, chain_config(setup, shape.backend));
    shape.lanes.push_back(std::move(lane));
  }
  for (auto& lane : shape.lanes) lane.ctx->set_launch_tuning(shape.tuning);
  for (int k = 1; k < lanes; ++k) out.push_back(shape.lanes[static_cast<std::size_t>(k - 1)].chain.get());
  return out;
}

Session::ShapeChain& Session::chain_for(const RunSetup& setup, const RunOptions& options) {
  auto& ctx = context();
  const auto precision = setup.plan.precision;
  dsp::require_precision(precision, ctx.device());
  const std::string key = shape_key(setup);
  auto it = std::find_if(chains_.begin(), chains_.end(), [&](const ShapeChain& c) { return c.shape == key; });
  if (it != chains_.end()) {
    std::rotate(it, it + 1, chains_.end());
    ctx.set_launch_tuning(chains_.back().tuning);  // the context is shared by the shapes
    return chains_.back();
  }
  if (chains_.size() >= kMaxChains) chains_.erase(chains_.begin());
  ShapeChain made;
  made.shape = key;
  if (options.progress)
    ctx.programs().set_build_notice(
        [&](std::string_view) { options.progress->setup_step("compiling kernels for this device, once"); });
  Stopwatch fft_watch;
  cl::fft::BackendSelectionOptions fft_options;
  if (options.progress)
    fft_options.before_measuring = [&] {
      options.progress->setup_step("measuring the FFT backends for this FFT shape, once (--fft fftw skips it)");
    };
  const auto layouts = chain_fft_layouts(setup.plan, setup.radar);
  const auto choice = cl::fft::choose_backend(ctx, layouts, fft_request_, fft_options);
  made.backend = choice.backend;
  made.fft_measured = choice.reason == cl::fft::BackendChoiceReason::measured;
  made.fft_choice = std::string(cl::fft::describe(choice.reason));
  made.fft_choice_s = fft_watch.seconds();
  const auto config = chain_config(setup, made.backend);
  auto tuning = cached_launch_tuning(ctx, config);
  if (!tuning.warning.empty()) std::cerr << tuning.warning << "\n";
  made.tuning = tuning.tuning;
  made.tuning_choice = std::move(tuning.description);
  ctx.set_launch_tuning(made.tuning);
  made.chain = std::make_unique<dsp::DeviceChain>(ctx, config);
  ctx.programs().set_build_notice({});  // the notice captured this run's options
  ++chains_built_;
  chains_.push_back(std::move(made));
  return chains_.back();
}

}  // namespace semta::engine
