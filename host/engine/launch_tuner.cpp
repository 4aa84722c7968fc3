#include "engine/launch_tuner.hpp"

#include <algorithm>
#include <map>
#include <sstream>

#include "core/errors.hpp"
#include "core/timing.hpp"
#include "engine/run.hpp"
#include "engine/unit_runner.hpp"

namespace semta::engine {
namespace {

cl::LaunchTuning uniform(std::size_t group, bool cpu) {
  cl::LaunchTuning t(cpu);
  for (const auto& k : cl::tuned_kernels()) t.set_group_size(k.kernel, group);
  return t;
}

bool same_cells(const std::vector<dsp::DetectedCell>& a, const std::vector<dsp::DetectedCell>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].cell != b[i].cell || a[i].power != b[i].power || a[i].cross != b[i].cross || a[i].noise != b[i].noise)
      return false;
  return true;
}

}  // namespace

TuningFrame::TuningFrame(const RunSetup& setup, dsp::DeviceChain& chain) {
  if (setup.units.empty()) throw Error("semta tune: the scene has no radar unit");
  RunOptions options;
  bool detected = false;
  for (std::size_t u = 0; u < setup.units.size() && !detected; ++u) {
    UnitRunner runner(setup, nullptr, setup.units[u]);
    runner.start(options);
    for (int frames = 0; !runner.done() && frames < kSearchFrames && !detected; ++frames) {
      if (!runner.begin_frame()) {
        runner.end_frame({});
        continue;
      }
      echoes_.assign(static_cast<std::size_t>(runner.cpis()), {});
      tables_.assign(echoes_.size(), {});
      noise_.clear();
      beams_ = runner.beams();
      chain.begin_frame(runner.integration());
      for (int c = 0; c < runner.cpis(); ++c) {
        const auto i = static_cast<std::size_t>(c);
        runner.cpi_echo(c, echoes_[i], tables_[i]);
        noise_.push_back(runner.noise(c));
        chain.process_cpi(echoes_[i], tables_[i], beams_, {}, noise_[i], c);
      }
      const auto cells = chain.end_frame();
      runner.end_frame(cells);
      detected = !cells.empty();
    }
  }
  if (!echoes_.empty()) {
    noise_basis_ = sim::EchoModel(setup.radar, setup.trajectory, setup.rcs, setup.plan.per_element_synthesis)
                       .array()
                       .noise_basis(beams_.sum, beams_.difference);
    return;
  }
  throw Error("semta tune: no frame of any unit is simulated (fast_simulation skips every one below min_SNR_db), "
              "so there is nothing to time");
}

std::vector<std::vector<dsp::DetectedCell>> TuningFrame::process(dsp::DeviceChain& chain,
                                                                 const dsp::ChainConfig& config,
                                                                 std::vector<dsp::FrameTap>* taps) const {
  std::vector<dsp::FrameIntegration> integrations;
  if (config.binary) integrations.push_back(dsp::FrameIntegration::binary);
  if (config.incoherent) integrations.push_back(dsp::FrameIntegration::incoherent);
  if (integrations.empty()) integrations.push_back(dsp::FrameIntegration::binary);
  std::vector<std::vector<dsp::DetectedCell>> cells;
  if (taps) taps->assign(integrations.size(), dsp::FrameTap{});
  for (std::size_t i = 0; i < integrations.size(); ++i) {
    dsp::FrameTap* tap = taps ? &(*taps)[i] : nullptr;
    if (tap) tap->cpi_cubes = true;
    chain.begin_frame(integrations[i]);
    for (std::size_t c = 0; c < echoes_.size(); ++c)
      chain.process_cpi(echoes_[c], tables_[c], beams_, tap ? noise_basis_ : std::vector<std::complex<double>>{},
                        noise_[c], static_cast<int>(c), tap);
    cells.push_back(chain.end_frame(tap));
  }
  return cells;
}

std::string launch_shape(const dsp::ChainConfig& c) {
  const auto& r = c.radar;
  const auto& w = c.processing.cfar_window;
  std::ostringstream out;
  out << "n_s=" << r.samples_per_pri << " n_s_pad=" << r.samples_padded << " n_fft=" << r.n_fft << " n_p=" << r.n_p
      << " channels=" << r.channels << " n_ant=" << r.n_ant << " pulse=" << r.pulse_samples
      << " cpis=" << r.cpi_per_frame << " gates=" << r.range_gate_first << ".." << r.range_gate_last
      << " guard=" << w.guard_range << "," << w.guard_doppler << " train=" << w.train_range << "," << w.train_doppler
      << " cfar=" << c.cfar << " binary=" << c.binary
      << " incoherent=" << c.incoherent << " fp64=" << (c.precision == dsp::Precision::fp64)
      << " fixed_point=" << c.fixed_point.has_value() << " sparse_difference=" << c.sparse_difference;
  if (c.recorded) out << " recorded";  // no synthesis or beamforming
  else
    out << " tables=" << c.tables << " scatterers=" << c.scatterers << " per_element=" << c.per_element
        << " element_cube=" << c.element_cube;
  return out.str();
}

LaunchTuningChoice cached_launch_tuning(const cl::ClContext& ctx, const dsp::ChainConfig& config) {
  LaunchTuningChoice choice{cl::LaunchTuning(ctx.device().is_cpu()), "default work-group sizes", {}};
  const auto load = cl::load_tuning(ctx, launch_shape(config));
  if (load.record) {
    choice.tuning = load.record->tuning;
    choice.description = "tuned work-group sizes (" + load.file.string() + ")";
  } else if (!load.problem.empty()) {
    choice.warning = "semta: warning: launch tuning cache " + load.file.string() + " " + load.problem +
                     "; ignored, the kernels run with their default work-group sizes (run `semta tune` again)";
  }
  return choice;
}

LaunchTuneResult tune_launches(cl::ClContext& ctx, const RunSetup& setup, cl::fft::FftBackend fft,
                               const LaunchTuneOptions& options) {
  if (options.repeats < 1 || options.warmup < 0) throw InputError("semta tune: repeats must be >= 1 and warmup >= 0");
  const bool cpu = ctx.device().is_cpu();
  const cl::LaunchTuning defaults(cpu);
  const auto config = chain_config(setup, fft);
  ctx.set_launch_tuning(defaults);
  dsp::DeviceChain chain(ctx, config);
  const TuningFrame frame(setup, chain);
  // One pass: every integration of the frame; seconds per tuned kernel, and the detections.
  auto pass = [&](std::vector<std::vector<dsp::DetectedCell>>& cells) {
    const auto before = chain.timer().seconds();
    cells = frame.process(chain, config);
    std::map<std::string, double> spent;
    for (const auto& [name, s] : chain.timer().seconds()) {
      const auto it = before.find(name);
      spent[name] = s - (it == before.end() ? 0.0 : it->second);
    }
    return spent;
  };
  std::vector<std::vector<dsp::DetectedCell>> reference, cells;
  pass(reference);  // the default sizes' results, and the programs' first launches

  const auto candidates = cl::group_size_candidates(ctx.device().max_work_group_size);
  // times[kernel][candidate]: seconds per pass over the timed rounds
  std::vector<std::vector<std::vector<double>>> times(
      cl::kTunedKernelCount, std::vector<std::vector<double>>(candidates.size()));
  std::vector<bool> ran(cl::kTunedKernelCount, false);
  for (int round = 0; round < options.warmup + options.repeats; ++round) {
    if (options.progress)
      options.progress((round < options.warmup ? "warm-up round " + std::to_string(round + 1)
                                               : "round " + std::to_string(round - options.warmup + 1) + " of " +
                                                     std::to_string(options.repeats)) +
                       ": " + std::to_string(candidates.size()) + " work-group sizes");
    for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
      ctx.set_launch_tuning(uniform(candidates[ci], cpu));
      const auto spent = pass(cells);
      for (std::size_t f = 0; f < cells.size(); ++f)
        if (!same_cells(cells[f], reference[f])) {
          ctx.set_launch_tuning(defaults);
          throw Error("semta tune: work-group size " + std::to_string(candidates[ci]) +
                      " changed the detections of the frame; the kernels must not depend on it");
        }
      if (round < options.warmup) continue;
      for (const auto& [name, s] : spent)
        if (const auto k = cl::tuned_kernel_named(name)) {
          times[static_cast<std::size_t>(*k)][ci].push_back(s);
          ran[static_cast<std::size_t>(*k)] = true;
        }
    }
  }
  ctx.set_launch_tuning(defaults);

  LaunchTuneResult result;
  result.record.tuning = defaults;
  for (const auto& k : cl::tuned_kernels()) {
    const auto i = static_cast<std::size_t>(k.kernel);
    if (!ran[i]) continue;
    const std::size_t def = defaults.group_size(k.kernel);
    const auto def_at = std::find(candidates.begin(), candidates.end(), def);
    if (def_at == candidates.end()) continue;  // a default the device does not take is left alone
    cl::KernelTiming t;
    t.kernel = k.kernel;
    t.default_group = t.best_group = def;
    t.default_s = t.best_s = median(times[i][static_cast<std::size_t>(def_at - candidates.begin())]);
    for (std::size_t ci = 0; ci < candidates.size(); ++ci) {
      if (times[i][ci].empty()) continue;
      const double m = median(times[i][ci]);
      if (m < t.best_s && m < (1.0 - kMinGain) * t.default_s) {
        t.best_s = m;
        t.best_group = candidates[ci];
      }
    }
    result.record.tuning.set_group_size(k.kernel, t.best_group);
    result.record.timings.push_back(t);
  }
  const auto shape = launch_shape(config);
  result.cache_file = cl::tuning_cache_file(ctx, shape);
  if (!result.cache_file.empty()) {
    result.written = cl::write_tuning(result.cache_file, cl::tuning_key(ctx.device(), shape), result.record);
    // The same sizes for `semta process` of a recording of this scene: its
    // chain runs the same kernels after the beams, with the same grids.
    auto recorded = config;
    recorded.recorded = true;
    const auto recorded_shape = launch_shape(recorded);
    result.written = cl::write_tuning(cl::tuning_cache_file(ctx, recorded_shape),
                                      cl::tuning_key(ctx.device(), recorded_shape), result.record) && result.written;
  }
  return result;
}

}  // namespace semta::engine
