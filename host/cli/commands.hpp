#pragma once
// The subcommands of `semta` and their options.
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

// CLI11 is a heavy header (seconds per file): only the files that build the
// command line (commands.cpp, main.cpp, numeric_flags.cpp) include it.
namespace CLI {
class App;
class Option;
}  // namespace CLI

namespace semta::cli {

struct SceneOptions {
  std::string scene;  // empty: the built-in default
  std::vector<std::string> overrides;
};

struct CampaignCliOptions {
  std::string campaign_file;
  std::string out;
  int jobs = 2;  // measured best on the 2-core machine (bench/README.md, BM_CampaignJobs)
  int pocl_threads = 0;
  int batch = 0;  // 0: campaign.batch (default 1)
  std::string shard;
  std::string resume;
};

struct CalibrateCliOptions {
  SceneOptions scene;
  std::string out;
  int trials = 1;
  std::uint32_t seed = 11;
  double seconds = 6.0;
  std::vector<double> ranges_m;  // empty: CalibrationRequest's
  int batch = 8;                 // trials per device batch (CalibrationRequest::batch)
};

class Commands {
 public:
  void register_all(CLI::App& app);
  int run() const { return selected_ ? selected_() : 2; }

 private:
  void add_scene_options(CLI::App* cmd, SceneOptions& opts);

  std::function<int()> selected_;
  SceneOptions scene_;
  std::string out_dir_;
  std::string device_;
  std::string fft_;
  std::string post_url_;
  std::string seed_;
  CLI::Option* seed_option_ = nullptr;
  std::string token_file_;
  std::string listen_ = "127.0.0.1:8470";
  std::string data_dir_ = "semta-data";
  double max_body_mb_ = 64;
  std::string post_run_dir_;
  bool schema_defaults_ = false;
  std::string plot_run_dir_;
  std::vector<std::string> plot_only_;
  std::vector<std::string> plot_formats_;
  std::vector<std::string> bench_compare_;
  int bench_frames_ = 7;
  CampaignCliOptions campaign_;
  std::string merge_out_;
  std::vector<std::string> merge_dirs_;
  std::vector<std::string> recordings_;
  bool process_plan_ = false;
  CalibrateCliOptions calibrate_;
  std::string command_line_;

 public:
  void set_command_line(std::string s) { command_line_ = std::move(s); }
};

int run_devices();
int run_plan(const SceneOptions& opts);
int run_scene(const SceneOptions& opts, bool schema_defaults);
int run_run(const SceneOptions& opts, const std::string& out_dir, const std::string& device, const std::string& fft,
            const std::string& post_url, const std::string& token_file,
            const std::optional<std::string>& seed);
int run_process(const std::vector<std::string>& recordings, const std::vector<std::string>& overrides,
                const std::string& out_dir, const std::string& device, const std::string& fft, bool plan_only);
int run_tune(const SceneOptions& opts, const std::string& device);
int run_bench(const SceneOptions& opts, const std::string& device, const std::string& out_dir, const std::string& fft,
              const std::vector<std::string>& compare, int frames);
int run_campaign(const CampaignCliOptions& options);
int run_calibrate(const CalibrateCliOptions& options, const std::string& command_line);
int run_campaign_merge(const std::string& out, const std::vector<std::string>& dirs);
int run_serve(const std::string& listen, const std::string& data_dir, const std::string& token_file,
              double max_body_mb);
int run_post(const std::string& run_dir, const std::string& url, const std::string& token_file);
int run_plot(const std::string& run_dir, const std::vector<std::string>& only, const std::vector<std::string>& formats);

}  // namespace semta::cli
