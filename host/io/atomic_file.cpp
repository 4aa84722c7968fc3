#include "io/atomic_file.hpp"

#include <unistd.h>

#include <fstream>

#include "core/errors.hpp"

namespace semta::io {
namespace {
// The flag of the innermost InterruptionScope (null: none). Only the scope
// writes it; writers read it.
std::atomic<const std::atomic<bool>*> g_interruption_flag{nullptr};
}  // namespace

InterruptionScope::InterruptionScope(const std::atomic<bool>& flag) : previous_(g_interruption_flag.exchange(&flag)) {}
InterruptionScope::~InterruptionScope() { g_interruption_flag.store(previous_); }

bool interruption_requested() {
  const auto* flag = g_interruption_flag.load();
  return flag && flag->load();
}

void throw_if_interrupted(const std::string& during) {
  if (interruption_requested()) throw Interrupted("interrupted " + during);
}

std::filesystem::path temporary_name(const std::filesystem::path& path) {
  auto tmp = path;
  tmp += ".tmp-" + std::to_string(::getpid());
  return tmp;
}

void commit_atomic(const std::filesystem::path& temporary, const std::filesystem::path& path) {
  std::error_code ec;
  if (interruption_requested()) {
    std::filesystem::remove(temporary, ec);
    throw Interrupted("interrupted while writing " + path.filename().string());
  }
  std::filesystem::rename(temporary, path, ec);
  if (ec) {
    std::filesystem::remove(temporary, ec);
    throw IoError(path.string() + ": cannot move the finished file into place: " + ec.message());
  }
}

void write_file_atomic(const std::filesystem::path& path, const std::function<void(std::ostream&)>& write) {
  throw_if_interrupted("before writing " + path.filename().string());
  const auto tmp = temporary_name(path);
  try {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw IoError(path.string() + ": cannot create the file");
    write(out);
    out.flush();
    if (!out) throw IoError(path.string() + ": write failed (disk full?)");
  } catch (...) {
    std::error_code ec;
    std::filesystem::remove(tmp, ec);
    throw;
  }
  commit_atomic(tmp, path);
}

void write_file_atomic(const std::filesystem::path& path, std::string_view content) {
  write_file_atomic(path, [&](std::ostream& out) { out.write(content.data(), static_cast<std::streamsize>(content.size())); });
}

}  // namespace semta::io
