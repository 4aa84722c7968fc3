#include "cl/tuning/tuning_cache.hpp"

#include <algorithm>
#include <array>
#include <sstream>

#include "cl/context.hpp"
#include "cl/fft/cache_file.hpp"

namespace semta::cl {

std::string tuning_key(const DeviceInfo& d, std::string_view shape) {
  return "launch-tuning-v1\n" + d.platform_name + "\n" + d.name + "\n" + d.driver_version + "\nshape " +
         std::string(shape);
}

std::filesystem::path tuning_cache_file(const ClContext& ctx, std::string_view shape) {
  const auto& dir = ctx.programs().dir();
  if (dir.empty()) return {};
  return fft::cache_path(dir / "tuning", "launch", tuning_key(ctx.device(), shape), ".txt");
}

std::string encode_tuning(const TuningRecord& r) {
  std::ostringstream out;
  out.precision(17);
  for (const auto& k : tuned_kernels()) out << "group " << k.function << " " << r.tuning.group_size(k.kernel) << "\n";
  for (const auto& t : r.timings)
    out << "timing " << tuned_kernel_info(t.kernel).function << " " << t.default_group << " " << t.default_s << " "
        << t.best_group << " " << t.best_s << "\n";
  return out.str();
}

std::string decode_tuning(const std::string& payload, const DeviceInfo& device, TuningRecord& r) {
  std::istringstream in(payload);
  std::string line;
  std::array<bool, kTunedKernelCount> seen{};
  int n = 0;
  auto size_ok = [&](long long g) {
    return g >= 0 && (g == 0 || device.max_work_group_size == 0 || static_cast<std::size_t>(g) <= device.max_work_group_size);
  };
  while (std::getline(in, line)) {
    ++n;
    const std::string where = "record " + std::to_string(n) + " (\"" + line + "\")";
    std::istringstream ls(line);
    std::string tag, name;
    ls >> tag >> name;
    const auto kernel = tuned_kernel_named(name);
    if (tag != "group" && tag != "timing") return where + ": expected \"group\" or \"timing\"";
    if (!kernel) return where + ": no tuned kernel is named \"" + name + "\"";
    if (tag == "group") {
      long long g = -1;
      if (!(ls >> g) || !size_ok(g) || !(ls >> std::ws).eof())
        return where + ": expected one work-group size from 0 to " + std::to_string(device.max_work_group_size);
      auto& s = seen[static_cast<std::size_t>(*kernel)];
      if (s) return where + ": a second size for " + name;
      s = true;
      r.tuning.set_group_size(*kernel, static_cast<std::size_t>(g));
    } else {
      KernelTiming t;
      t.kernel = *kernel;
      long long dg = -1, bg = -1;
      if (!(ls >> dg >> t.default_s >> bg >> t.best_s) || !size_ok(dg) || !size_ok(bg) || t.default_s < 0 || t.best_s < 0)
        return where + ": expected <default size> <default s> <best size> <best s>";
      t.default_group = static_cast<std::size_t>(dg);
      t.best_group = static_cast<std::size_t>(bg);
      r.timings.push_back(t);
    }
  }
  for (const auto& k : tuned_kernels())
    if (!seen[static_cast<std::size_t>(k.kernel)]) return "no work-group size for " + std::string(k.function);
  return {};
}

bool write_tuning(const std::filesystem::path& file, const std::string& key, const TuningRecord& record) {
  return fft::write_cache_file(file, key, encode_tuning(record));
}

TuningLoad load_tuning(const ClContext& ctx, std::string_view shape) {
  TuningLoad load;
  load.file = tuning_cache_file(ctx, shape);
  auto read = fft::inspect_cache_file(load.file, tuning_key(ctx.device(), shape));
  if (!read.payload) {
    load.problem = std::move(read.problem);
    return load;
  }
  TuningRecord record{LaunchTuning(ctx.device().is_cpu()), {}};
  load.problem = decode_tuning(*read.payload, ctx.device(), record);
  if (load.problem.empty()) load.record = std::move(record);
  return load;
}

}  // namespace semta::cl
