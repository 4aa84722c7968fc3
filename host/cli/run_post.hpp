#pragma once
// semta run --post URL (or [simulation] server_IP): each unit's results go
// to the post-processing server as soon as the unit finishes, through the
// run directory's spool (server/post_client.hpp). Before the run, what
// earlier runs under the same --out left in their spools is sent first.
#include <filesystem>
#include <optional>
#include <ostream>
#include <string>

#include "engine/run_types.hpp"
#include "server/background_sender.hpp"

namespace semta::cli {

class RunPoster {
 public:
  // Throws InputError for a bad URL or an unreadable token file.
  RunPoster(const std::string& url, const std::string& token_file);

  // Sends the pending spools of the run directories under `parent`.
  void send_earlier(const std::filesystem::path& parent, std::ostream& log) const;
  // Makes `options` spool and send each finished unit of the run in `run_dir`.
  void attach(engine::RunOptions& options, const scenario::Scene& scene, const std::filesystem::path& run_dir,
              std::ostream& log);
  // Waits for the sends; one line when some results stayed in the spool.
  void finish(const std::filesystem::path& run_dir, std::ostream& log);

 private:
  server::PostClient client_;
  std::optional<server::BackgroundSender> sender_;
};

}  // namespace semta::cli
