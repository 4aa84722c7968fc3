#include "cli/commands.hpp"

#include <CLI/CLI.hpp>

#include "campaign/campaign_file.hpp"
#include "cli/numeric_flags.hpp"

namespace semta::cli {
namespace {

// Workers and PoCL threads beyond these are a typing error, not a machine.
constexpr long long kMaxJobs = 1024;
constexpr long long kMaxPoclThreads = 4096;

}  // namespace

void Commands::add_scene_options(CLI::App* cmd, SceneOptions& opts) {
  cmd->add_option("scene", opts.scene, "scene file (TOML); default: the built-in default scene");
  cmd->add_option("--set", opts.overrides, "override a key: section.key=value (repeatable)")->allow_extra_args(false);
}

void Commands::register_all(CLI::App& app) {
  auto* devices = app.add_subcommand("devices", "list OpenCL platforms and devices");
  devices->callback([this] { selected_ = [] { return run_devices(); }; });

  auto* plan = app.add_subcommand("plan", "print the stages a scene runs, with reasons, and the device memory");
  add_scene_options(plan, scene_);
  plan->callback([this] { selected_ = [this] { return run_plan(scene_); }; });

  auto* scene = app.add_subcommand("scene", "print the fully resolved scene as documented TOML");
  add_scene_options(scene, scene_);
  scene->add_flag("--schema-defaults", schema_defaults_,
                  "print the schema's built-in defaults (regenerates scenarios/default.toml)");
  scene->callback([this] { selected_ = [this] { return run_scene(scene_, schema_defaults_); }; });

  auto* run = app.add_subcommand("run", "simulate and process a scene; writes a run directory");
  add_scene_options(run, scene_);
  run->add_option("--out", out_dir_, "parent directory of the run directory (default: results)");
  // As text: the range check and the message are ours (cmd_run.cpp), on what was typed.
  seed_option_ = run->add_option("--seed", seed_, "seed of every random number (overrides simulation.seed)");
  run->add_option("--device", device_, "OpenCL device: an index from `semta devices`, cpu or gpu");
  run->add_option("--fft", fft_,
                  "FFT backend: vkfft, clfft, fftw, or auto (measure once per device and FFT shape, cached). "
                  "Default: a cached measurement (semta tune), else FFTW on a CPU device and the measured one on others")
      ->check(CLI::IsMember({"vkfft", "clfft", "fftw", "auto"}));
  run->add_option("--post", post_url_, "URL of a running post-processing server (semta serve)");
  run->add_option("--token-file", token_file_, "bearer token for --post (default: $SEMTA_POST_TOKEN)");
  run->callback([this] {
    selected_ = [this] {
      const auto seed = seed_option_->count() ? std::optional<std::string>(seed_) : std::nullopt;
      return run_run(scene_, out_dir_, device_, fft_, post_url_, token_file_, seed);
    };
  });

  auto* process = app.add_subcommand(
      "process", "process SigMF recordings (semta run with save_sigmf, or any with the semta: keys) through the chain");
  process->add_option("recordings", recordings_, "RECORDING.sigmf-meta, one per unit")->required();
  process->add_option("--set", scene_.overrides, "override a key of the recorded scene: section.key=value (repeatable)")
      ->allow_extra_args(false);
  process->add_option("--out", out_dir_, "parent directory of the run directory (default: results)");
  process->add_option("--device", device_, "OpenCL device: an index from `semta devices`, cpu or gpu");
  process->add_option("--fft", fft_, "FFT backend: vkfft, clfft, fftw or auto (default: the recording's)")
      ->check(CLI::IsMember({"vkfft", "clfft", "fftw", "auto"}));
  process->add_flag("--plan", process_plan_, "print the plan of processing the recordings, and stop");
  process->callback([this] {
    selected_ = [this] { return run_process(recordings_, scene_.overrides, out_dir_, device_, fft_, process_plan_); };
  });

  auto* tune = app.add_subcommand(
      "tune", "measure the FFT backends and the kernels' work-group sizes for a scene's shapes on a device and "
              "cache the fastest for later runs");
  add_scene_options(tune, scene_);
  tune->add_option("--device", device_, "OpenCL device: an index from `semta devices`, cpu or gpu");
  tune->callback([this] { selected_ = [this] { return run_tune(scene_, device_); }; });

  auto* bench = app.add_subcommand(
      "bench", "kernel benchmark report of a scene's chain on a device: time, bytes and operations per kernel "
               "against the device's measured copy bandwidth and FMA peak (DIR/bench.json, a roofline figure)");
  add_scene_options(bench, scene_);
  bench->add_option("--device", device_, "OpenCL device: an index from `semta devices`, cpu or gpu");
  bench->add_option("--out", out_dir_, "report directory (default: results/bench)");
  bench->add_option("--fft", fft_, "FFT backend: vkfft, clfft, fftw or auto (default: as semta run chooses)");
  bench->add_option("--compare", bench_compare_, "other reports (bench.json or its directory) to draw beside this one");
  bench->add_option("--frames", bench_frames_, "timed frames (median)")
      ->capture_default_str()
      ->check(integer_flag("--frames", 1, 1000));
  bench->callback([this] {
    selected_ = [this] { return run_bench(scene_, device_, out_dir_, fft_, bench_compare_, bench_frames_); };
  });

  auto* serve = app.add_subcommand("serve", "post-processing server and dashboard for units' results");
  serve->add_option("--listen", listen_, "ADDR:PORT to listen on (default 127.0.0.1:8470)");
  serve->add_option("--data", data_dir_, "directory of the database and stored files (default semta-data)");
  serve->add_option("--token-file", token_file_, "file whose first line is the bearer token uploads need");
  serve->add_option("--max-body-mb", max_body_mb_, "largest request body in MiB (default 64)")
      ->check(real_flag("--max-body-mb", 0.001, 4096.0));
  serve->callback([this] {
    selected_ = [this] { return run_serve(listen_, data_dir_, token_file_, max_body_mb_); };
  });

  auto* post = app.add_subcommand("post", "send what a run left in its spool to a post-processing server");
  post->add_option("run_dir", post_run_dir_, "run directory")->required();
  post->add_option("url", post_url_, "server URL, e.g. http://127.0.0.1:8470")->required();
  post->add_option("--token-file", token_file_, "bearer token (default: $SEMTA_POST_TOKEN)");
  post->callback([this] { selected_ = [this] { return run_post(post_run_dir_, post_url_, token_file_); }; });

  auto* plot = app.add_subcommand("plot", "make the figures of a run or campaign directory (semta.plot)");
  plot->add_option("run_dir", plot_run_dir_, "run directory")->required();
  plot->add_option("--only", plot_only_, "figure names (viewRDCube, viewTrackingSingle, ...)");
  plot->add_option("--format", plot_formats_, "png, svg or pdf (default: the run's save_format)");
  plot->callback([this] { selected_ = [this] { return run_plot(plot_run_dir_, plot_only_, plot_formats_); }; });

  auto* campaign = app.add_subcommand("campaign", "Monte Carlo trials over sweep x fidelity points (campaign directory)");
  campaign->add_option("campaign", campaign_.campaign_file, "campaign file (TOML; scenarios/campaigns/README.md)");
  campaign->add_option("--out", campaign_.out, "campaign directory (default: results/<campaign name>)");
  campaign->add_option("--jobs", campaign_.jobs, "trials at once, each worker its own device session")
      ->capture_default_str()
      ->check(integer_flag("--jobs", 1, kMaxJobs));
  campaign->add_option("--pocl-threads", campaign_.pocl_threads,
                       "POCL_MAX_PTHREAD_COUNT of each worker (0: PoCL's own choice)")
      ->check(integer_flag("--pocl-threads", 0, kMaxPoclThreads));
  campaign->add_option("--batch", campaign_.batch,
                       "trials of a point advanced together, their CPIs one device batch (default: campaign.batch, 1)")
      ->check(integer_flag("--batch", 1, campaign::kMaxCampaignBatch));
  campaign->add_option("--shard", campaign_.shard, "run the K-th of N deterministic slices: K/N");
  campaign->add_option("--resume", campaign_.resume, "continue the campaign in DIR: run only the missing trials");
  campaign->callback([this, campaign] {
    if (campaign->got_subcommand("merge")) return;
    selected_ = [this] { return run_campaign(campaign_); };
  });
  auto* calibrate = app.add_subcommand(
      "calibrate", "measure the no_simulation curves and the measured variances of a scene's radar (waveform-level campaign)");
  add_scene_options(calibrate, calibrate_.scene);
  calibrate->add_option("--out", calibrate_.out, "directory of the curve files (simulation.curves reads it)")->required();
  calibrate->add_option("--trials", calibrate_.trials, "trials per point")
      ->capture_default_str()
      ->check(integer_flag("--trials", 1, campaign::kMaxCampaignTasks));
  calibrate->add_option("--seed", calibrate_.seed, "campaign seed")
      ->capture_default_str()
      ->check(integer_flag("--seed", 0, 4294967295LL));
  calibrate->add_option("--seconds", calibrate_.seconds, "simulation_time of each trial")
      ->capture_default_str()
      ->check(real_flag("--seconds", 1e-3, 1e6));
  calibrate->add_option("--ranges", calibrate_.ranges_m, "unit distances from the track, m (default 2000 ... 13000)")
      ->check(real_flag("--ranges", 1e-3, 1e9));
  calibrate->add_option("--batch", calibrate_.batch, "trials advanced together as one device batch (1: one at a time)")
      ->capture_default_str()
      ->check(integer_flag("--batch", 1, 64));
  calibrate->callback([this] { selected_ = [this] { return run_calibrate(calibrate_, command_line_); }; });

  auto* merge = campaign->add_subcommand("merge", "join shard directories into one campaign directory");
  merge->add_option("out", merge_out_, "the merged campaign directory (new)")->required();
  merge->add_option("dirs", merge_dirs_, "shard directories")->required();
  merge->callback([this] { selected_ = [this] { return run_campaign_merge(merge_out_, merge_dirs_); }; });
}

}  // namespace semta::cli
