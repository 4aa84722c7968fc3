#include "cl/program_cache.hpp"

#include <cstdlib>
#include <fstream>
#include <vector>

#include "cl/cl_error.hpp"
#include "cl/kernel_source.hpp"
#include "core/hash.hpp"

namespace semta::cl {
namespace {
constexpr std::string_view kMagic = "semta-program-cache-v1";

std::string build_log(cl_program program, cl_device_id device) {
  std::size_t n = 0;
  if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, 0, nullptr, &n) != CL_SUCCESS) return {};
  std::string log(n, '\0');
  if (clGetProgramBuildInfo(program, device, CL_PROGRAM_BUILD_LOG, n, log.data(), nullptr) != CL_SUCCESS) return {};
  while (!log.empty() && (log.back() == '\0' || log.back() == '\n')) log.pop_back();
  return log;
}
}  // namespace

std::filesystem::path ProgramCache::default_dir() {
  if (const char* d = std::getenv("SEMTA_CACHE_DIR"); d && *d) return d;
  if (const char* x = std::getenv("XDG_CACHE_HOME"); x && *x) return std::filesystem::path(x) / "semta";
  if (const char* h = std::getenv("HOME"); h && *h) return std::filesystem::path(h) / ".cache" / "semta";
  return {};
}

ProgramCache::ProgramCache(cl_context context, DeviceInfo device, std::filesystem::path dir)
    : context_(context), device_(std::move(device)), dir_(std::move(dir)) {
  if (!dir_.empty()) {
    std::error_code ec;
    std::filesystem::create_directories(dir_, ec);
    if (ec) dir_.clear();  // an unwritable cache only costs a rebuild
  }
}

cl_program ProgramCache::get(std::string_view file, const std::string& options) {
  const std::string source = assemble_kernel_source(file);
  const std::string key = std::string(kMagic) + "\n" + device_.platform_name + "\n" + device_.name + "\n" +
                          device_.driver_version + "\n" + options + "\n" + hex64(fnv1a64(source));
  if (auto it = programs_.find(key); it != programs_.end()) {
    ++stats_.memory_hits;
    return it->second.get();
  }
  const auto path = dir_.empty() ? std::filesystem::path() : dir_ / (hex64(fnv1a64(key)) + ".clbin");
  ProgramHandle program;
  if (!path.empty()) program = load_binary(path, key, options);
  if (program) {
    ++stats_.disk_hits;
  } else {
    if (notice_) notice_(file);
    program = build_from_source(source, options, file);
    ++stats_.builds;
    if (!path.empty()) store_binary(program.get(), path, key);
  }
  cl_program raw = program.get();
  programs_.emplace(key, std::move(program));
  return raw;
}

ProgramHandle ProgramCache::build_from_source(const std::string& source, const std::string& options,
                                              std::string_view file) {
  const char* text = source.c_str();
  std::size_t len = source.size();
  cl_int err = CL_SUCCESS;
  ProgramHandle program(clCreateProgramWithSource(context_, 1, &text, &len, &err));
  check(err, "clCreateProgramWithSource", file);
  cl_device_id dev = device_.id;
  err = clBuildProgram(program.get(), 1, &dev, options.c_str(), nullptr, nullptr);
  if (err != CL_SUCCESS)
    throw ClError("clBuildProgram", err, std::string(file),
                  "options [" + options + "], build log:\n" + build_log(program.get(), dev));
  return program;
}

ProgramHandle ProgramCache::load_binary(const std::filesystem::path& path, const std::string& key,
                                        const std::string& options) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return {};
  std::uint64_t key_len = 0, bin_len = 0;
  if (!in.read(reinterpret_cast<char*>(&key_len), sizeof key_len) || key_len != key.size()) return {};
  std::string stored(key_len, '\0');
  if (!in.read(stored.data(), static_cast<std::streamsize>(key_len)) || stored != key) return {};
  if (!in.read(reinterpret_cast<char*>(&bin_len), sizeof bin_len) || bin_len == 0 || bin_len > (1ull << 31)) return {};
  std::vector<unsigned char> binary(bin_len);
  if (!in.read(reinterpret_cast<char*>(binary.data()), static_cast<std::streamsize>(bin_len))) return {};

  const unsigned char* ptr = binary.data();
  std::size_t len = binary.size();
  cl_int status = CL_SUCCESS, err = CL_SUCCESS;
  cl_device_id dev = device_.id;
  ProgramHandle program(clCreateProgramWithBinary(context_, 1, &dev, &len, &ptr, &status, &err));
  if (err != CL_SUCCESS || status != CL_SUCCESS) return {};
  if (clBuildProgram(program.get(), 1, &dev, options.c_str(), nullptr, nullptr) != CL_SUCCESS) return {};
  return program;
}

void ProgramCache::store_binary(cl_program program, const std::filesystem::path& path, const std::string& key) {
  std::size_t bin_len = 0;
  if (clGetProgramInfo(program, CL_PROGRAM_BINARY_SIZES, sizeof bin_len, &bin_len, nullptr) != CL_SUCCESS ||
      bin_len == 0)
    return;
  std::vector<unsigned char> binary(bin_len);
  unsigned char* ptr = binary.data();
  if (clGetProgramInfo(program, CL_PROGRAM_BINARIES, sizeof ptr, &ptr, nullptr) != CL_SUCCESS) return;
  auto tmp = path;
  tmp += ".tmp" + std::to_string(reinterpret_cast<std::uintptr_t>(this));
  {
    std::ofstream out(tmp, std::ios::binary);
    if (!out) return;
    std::uint64_t key_len = key.size(), n = bin_len;
    out.write(reinterpret_cast<const char*>(&key_len), sizeof key_len);
    out.write(key.data(), static_cast<std::streamsize>(key.size()));
    out.write(reinterpret_cast<const char*>(&n), sizeof n);
    out.write(reinterpret_cast<const char*>(binary.data()), static_cast<std::streamsize>(bin_len));
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      return;
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);  // atomic: concurrent runs never see a partial binary
  if (ec) std::filesystem::remove(tmp, ec);
}

}  // namespace semta::cl
