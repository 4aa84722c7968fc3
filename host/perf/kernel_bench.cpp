#include "perf/kernel_bench.hpp"

#include <algorithm>
#include <map>

#include "cl/fft/backend_choice.hpp"
#include "cl/tuning/launch_tuning.hpp"
#include "core/errors.hpp"
#include "dsp/device_chain.hpp"
#include "dsp/precision.hpp"
#include "engine/launch_tuner.hpp"
#include "engine/plan.hpp"
#include "engine/run.hpp"
#include "engine/run_setup.hpp"

namespace semta::perf {
namespace {

double median(std::vector<double> v) {
  if (v.empty()) return 0;
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// Kernels in the order of the tuning table's families (the chain's order),
// the untuned ones (scan_counts) beside their family's.
int family_rank(std::string_view family) {
  const auto families = cl::tuned_families();
  const auto it = std::find(families.begin(), families.end(), family);
  return static_cast<int>(it - families.begin());
}

}  // namespace

KernelBenchReport run_kernel_bench(cl::ClContext& ctx, const scenario::Scene& scene, const KernelBenchOptions& options) {
  if (options.rounds < 1 || options.warmup < 0) throw InputError("semta bench: rounds must be >= 1 and warmup >= 0");
  const engine::RunSetup setup(scene);
  if (setup.plan.chain != engine::ChainVariant::float_chain)
    throw InputError(scene.source + ": semta bench measures the float chain; this scene runs the " +
                     std::string(engine::to_string(setup.plan.chain)) + " chain (simulation.fixed_point / no_simulation)");
  dsp::require_precision(setup.plan.precision, ctx.device());
  KernelBenchReport r;
  r.scene = scene.source;
  r.device = ctx.device().name;
  r.platform = ctx.device().platform_name;
  r.driver = ctx.device().driver_version;
  r.device_type = ctx.device().type_name();
  r.warmup = options.warmup;
  r.rounds = options.rounds;
  r.frame_radar_s = setup.radar.frame_s;

  const auto layouts = engine::chain_fft_layouts(setup.plan, setup.radar);
  const auto choice = cl::fft::choose_backend(ctx, layouts, options.fft);
  const auto config = engine::chain_config(setup, choice.backend);
  r.fft_backend = std::string(cl::fft::backend_name(choice.backend));
  const auto tuning = engine::cached_launch_tuning(ctx, config);
  r.launch_tuning = tuning.description;
  r.tuned = tuning.tuning != cl::LaunchTuning(ctx.device().is_cpu());
  ctx.set_launch_tuning(tuning.tuning);
  if (config.binary) r.integrations.emplace_back("binary");
  if (config.incoherent) r.integrations.emplace_back("incoherent");
  r.shape = kernel_shape(config);

  // The ceilings first, on an idle queue.
  r.ceilings = measure_device_ceilings(ctx);

  dsp::DeviceChain chain(ctx, config);
  const engine::TuningFrame frame(setup, chain);
  for (int i = 0; i < options.warmup; ++i) (void)frame.process(chain, config);
  const auto seconds_before = chain.timer().seconds();
  const auto launches_before = chain.timer().launches();
  std::map<std::string, std::vector<double>> per_round;
  double declared = 0;
  for (int i = 0; i < options.rounds; ++i) {
    const auto before = chain.timer().seconds();
    for (const auto& cells : frame.process(chain, config)) declared += static_cast<double>(cells.size());
    for (const auto& [name, sec] : chain.timer().seconds()) {
      const auto it = before.find(name);
      per_round[name].push_back(sec - (it == before.end() ? 0.0 : it->second));
    }
  }
  ctx.set_launch_tuning(cl::LaunchTuning(ctx.device().is_cpu()));
  const double rounds = options.rounds;
  r.declared_cells_per_frame = declared / rounds;
  for (auto& [name, seconds] : per_round) {
    seconds.resize(static_cast<std::size_t>(options.rounds), 0.0);  // a kernel first seen after round 1
    KernelTiming k;
    k.kernel = name;
    k.family = std::string(kernel_family(name));
    k.seconds_per_frame = median(seconds);
    const auto sb = seconds_before.find(name);
    k.seconds_per_frame_mean = (chain.timer().seconds().at(name) - (sb == seconds_before.end() ? 0.0 : sb->second)) / rounds;
    const auto la = chain.timer().launches().find(name);
    const auto lb = launches_before.find(name);
    const double launches = static_cast<double>((la == chain.timer().launches().end() ? 0 : la->second) -
                                                (lb == launches_before.end() ? 0 : lb->second));
    k.launches_per_frame = launches / rounds;
    KernelShape shape = r.shape;
    if (k.launches_per_frame > 0) shape.declared_cells_per_launch = r.declared_cells_per_frame / k.launches_per_frame;
    k.declared_cells_per_launch = shape.declared_cells_per_launch;
    k.cost = kernel_cost(name, shape);
    if (k.launches_per_frame > 0) r.kernels.push_back(std::move(k));
  }
  std::stable_sort(r.kernels.begin(), r.kernels.end(), [](const KernelTiming& a, const KernelTiming& b) {
    return family_rank(a.family) < family_rank(b.family);
  });
  return r;
}

namespace {

nlohmann::json rate_fields(double bytes, double ops, double seconds, const DeviceCeilings& c) {
  nlohmann::json j;
  j["bytes_per_frame"] = bytes;
  j["ops_per_frame"] = ops;
  const double bw = seconds > 0 ? bytes / seconds : 0.0, rate = seconds > 0 ? ops / seconds : 0.0;
  j["bytes_per_s"] = bw;
  j["ops_per_s"] = rate;
  j["ops_per_byte"] = bytes > 0 ? ops / bytes : 0.0;
  j["fraction_of_copy_bandwidth"] = c.copy_bytes_per_s > 0 ? bw / c.copy_bytes_per_s : 0.0;
  j["fraction_of_fma_peak"] = c.fma_flops > 0 ? rate / c.fma_flops : 0.0;
  return j;
}

}  // namespace

nlohmann::json report_json(const KernelBenchReport& r) {
  nlohmann::json j;
  j["report"] = "semta bench";
  j["scene"] = r.scene;
  j["device"] = {{"name", r.device}, {"platform", r.platform}, {"driver", r.driver}, {"type", r.device_type}};
  j["fft_backend"] = r.fft_backend;
  j["fft_timed"] = false;
  j["launch_tuning"] = r.launch_tuning;
  j["tuned"] = r.tuned;
  j["warmup_frames"] = r.warmup;
  j["frames"] = r.rounds;
  j["frame"] = {{"integrations", r.integrations},
                {"radar_s", r.frame_radar_s},
                {"cpis", r.shape.cpis_per_frame},
                {"declared_cells", r.declared_cells_per_frame}};
  const auto& s = r.shape;
  j["shape"] = {{"n_p", s.n_p},       {"n_s", s.n_s},         {"n_s_pad", s.n_s_pad},
                {"n_fft", s.n_fft},   {"L", s.pulse_samples}, {"C", s.channels},
                {"C_cube", s.cube_channels}, {"T", s.tables}, {"M", s.scatterers},
                {"K", s.cpis_per_frame},     {"b", s.real_bytes}, {"sparse", s.sparse_difference}};
  nlohmann::json copies = nlohmann::json::array();
  for (const auto& c : r.ceilings.copies)
    copies.push_back({{"bytes", c.bytes}, {"copies", c.copies}, {"seconds", c.seconds}, {"bytes_per_s", c.bytes_per_s}});
  j["ceilings"] = {{"copy_bytes_per_s", r.ceilings.copy_bytes_per_s},
                   {"copy", copies},
                   {"copy_method", "clEnqueueCopyBuffer back to back for >= 0.2 s after 10 untimed, mean by profiling events; bytes read + written"},
                   {"fma_flops", r.ceilings.fma_flops},
                   {"fma_method", "kernels/fma_peak.cl, best of 10 wall-clock launches"},
                   {"fma_items", r.ceilings.fma_items},
                   {"fma_iterations", r.ceilings.fma_iterations}};
  nlohmann::json kernels = nlohmann::json::array();
  std::map<std::string, nlohmann::json> families;
  std::vector<std::string> family_order;
  double total_s = 0;
  for (const auto& k : r.kernels) {
    nlohmann::json e;
    e["kernel"] = k.kernel;
    e["family"] = k.family;
    e["seconds_per_frame"] = k.seconds_per_frame;
    e["seconds_per_frame_mean"] = k.seconds_per_frame_mean;
    e["launches_per_frame"] = k.launches_per_frame;
    total_s += k.seconds_per_frame;
    auto& f = families[k.family];
    if (f.is_null()) {
      family_order.push_back(k.family);
      f = {{"family", k.family}, {"seconds_per_frame", 0.0}, {"kernels", nlohmann::json::array()},
           {"bytes_per_frame", 0.0}, {"ops_per_frame", 0.0}, {"modelled", true}};
    }
    f["seconds_per_frame"] = f["seconds_per_frame"].get<double>() + k.seconds_per_frame;
    f["kernels"].push_back(k.kernel);
    if (k.cost) {
      e["declared_cells_per_launch"] = k.declared_cells_per_launch;
      e["bytes_per_launch"] = k.cost->bytes;
      e["ops_per_launch"] = k.cost->ops;
      e["bytes_formula"] = k.cost->bytes_formula;
      e["ops_formula"] = k.cost->ops_formula;
      e.update(rate_fields(k.cost->bytes * k.launches_per_frame, k.cost->ops * k.launches_per_frame,
                           k.seconds_per_frame, r.ceilings));
      f["bytes_per_frame"] = f["bytes_per_frame"].get<double>() + k.cost->bytes * k.launches_per_frame;
      f["ops_per_frame"] = f["ops_per_frame"].get<double>() + k.cost->ops * k.launches_per_frame;
    } else {
      e["cost_model"] = nullptr;
      f["modelled"] = false;
    }
    kernels.push_back(std::move(e));
  }
  nlohmann::json fams = nlohmann::json::array();
  for (const auto& name : family_order) {
    auto f = families[name];
    if (f["modelled"].get<bool>())
      f.update(rate_fields(f["bytes_per_frame"].get<double>(), f["ops_per_frame"].get<double>(),
                           f["seconds_per_frame"].get<double>(), r.ceilings));
    fams.push_back(std::move(f));
  }
  j["kernels"] = std::move(kernels);
  j["families"] = std::move(fams);
  j["device_seconds_per_frame"] = total_s;
  return j;
}

}  // namespace semta::perf
