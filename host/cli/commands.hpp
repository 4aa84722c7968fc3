#pragma once
// The subcommands of `semta` and their options.
#include <CLI/CLI.hpp>
#include <functional>
#include <string>
#include <vector>

namespace semta::cli {

struct SceneOptions {
  std::string scene;  // empty: the built-in default
  std::vector<std::string> overrides;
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
  std::string token_file_;
  std::string listen_ = "127.0.0.1:8470";
  std::string data_dir_ = "semta-data";
  double max_body_mb_ = 64;
  std::string post_run_dir_;
  std::int64_t seed_ = -1;
  bool schema_defaults_ = false;
  std::string plot_run_dir_;
  std::vector<std::string> plot_only_;
  std::vector<std::string> plot_formats_;
};

int run_devices();
int run_plan(const SceneOptions& opts);
int run_scene(const SceneOptions& opts, bool schema_defaults);
int run_run(const SceneOptions& opts, const std::string& out_dir, const std::string& device, const std::string& fft,
            const std::string& post_url, const std::string& token_file, std::int64_t seed);
int run_serve(const std::string& listen, const std::string& data_dir, const std::string& token_file,
              double max_body_mb);
int run_post(const std::string& run_dir, const std::string& url, const std::string& token_file);
int run_plot(const std::string& run_dir, const std::vector<std::string>& only, const std::vector<std::string>& formats);

}  // namespace semta::cli
