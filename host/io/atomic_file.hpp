#pragma once
// Files appear under their final name only when complete: written to
// "<name>.tmp-<pid>" in the same directory, flushed, then renamed (rename(2)
// is atomic within a file system). A failure removes the temporary file.
#include <atomic>
#include <filesystem>
#include <functional>
#include <ostream>
#include <string_view>

namespace semta::io {

void write_file_atomic(const std::filesystem::path& path, std::string_view content);

// Streams into the temporary file through `write`, then renames.
void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write);

// The temporary name write_file_atomic uses for `path`; other writers (HDF5)
// create this name themselves and call commit_atomic().
std::filesystem::path temporary_name(const std::filesystem::path& path);
void commit_atomic(const std::filesystem::path& temporary, const std::filesystem::path& path);

// Interruption as every writer sees it. While a scope is alive (the CLI
// opens one with the flag its SIGINT/SIGTERM handler sets), a file whose
// writer finishes after the flag is set is not moved into place: the
// temporary is removed and Interrupted is thrown, so nothing appears under a
// final name once the user has asked to stop, however deep the writer is.
class InterruptionScope {
 public:
  explicit InterruptionScope(const std::atomic<bool>& flag);
  ~InterruptionScope();
  InterruptionScope(const InterruptionScope&) = delete;
  InterruptionScope& operator=(const InterruptionScope&) = delete;

 private:
  const std::atomic<bool>* previous_;
};

bool interruption_requested();
// Throws Interrupted naming what was going on.
void throw_if_interrupted(const std::string& during);

}  // namespace semta::io
