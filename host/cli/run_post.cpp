#include "cli/run_post.hpp"

namespace semta::cli {
namespace fs = std::filesystem;

RunPoster::RunPoster(const std::string& url, const std::string& token_file)
    : client_(server::post_url(url), server::post_token(token_file)) {}

void RunPoster::send_earlier(const fs::path& parent, std::ostream& log) const {
  std::error_code ec;
  for (const auto& d : fs::directory_iterator(parent, ec))
    if (d.is_directory() && !server::Spool(d.path()).pending().empty()) server::flush_spool(d.path(), client_, log);
}

void RunPoster::attach(engine::RunOptions& options, const scenario::Scene& scene, const fs::path& run_dir,
                       std::ostream& log) {
  sender_.emplace(client_, log);
  options.unit_finished = [this, scene, run_dir](const engine::UnitResult& u) {
    const auto files = server::make_upload_files(scene, u);
    const auto run = server::run_name_for(run_dir, files.at("scenario.toml"));
    sender_->push(server::Spool(run_dir).add(run, u.unit.index, files));
  };
}

void RunPoster::finish(const fs::path& run_dir, std::ostream& log) {
  if (!sender_) return;
  const auto report = sender_->finish();
  if (report.kept > 0)
    log << "semta run: " << report.kept << " unit(s) not delivered to " << client_.url() << "; they are in "
        << (run_dir / "spool").string() << " (send them with `semta post " << run_dir.string() << " "
        << client_.url() << "`)\n";
}

}  // namespace semta::cli
