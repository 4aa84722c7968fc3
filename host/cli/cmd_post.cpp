// semta post RUN_DIR URL: send what a run left in its spool (a server that
// was down or refused during `semta run --post`).
#include <filesystem>
#include <iostream>

#include "cli/commands.hpp"
#include "core/errors.hpp"
#include "server/post_client.hpp"

namespace semta::cli {

int run_post(const std::string& run_dir, const std::string& url, const std::string& token_file) {
  const std::filesystem::path dir(run_dir);
  if (!std::filesystem::is_directory(dir)) throw InputError(run_dir + ": not a directory (expected a run directory)");
  const server::PostClient client(server::post_url(url), server::post_token(token_file));
  const server::Spool spool(dir);
  if (spool.pending().empty()) {
    std::cout << "semta post: nothing to send in " << (dir / "spool").string() << "\n";
    return 0;
  }
  const auto report = server::flush_spool(dir, client, std::cerr);
  std::cout << "semta post: " << report.delivered << " delivered, " << report.kept << " kept in "
            << (dir / "spool").string()
            << (report.rejected ? ", " + std::to_string(report.rejected) + " set aside (not spool entries)" : "") << "\n";
  if (report.kept > 0) throw IoError(std::to_string(report.kept) + " upload(s) not delivered to " + url);
  return 0;
}

}  // namespace semta::cli
