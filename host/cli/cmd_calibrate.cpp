// semta calibrate [SCENE] --out DIR: the no-simulation curves and the
// tracker's measured variances of a scene's radar (campaign/calibration.hpp).
#include <filesystem>
#include <iomanip>
#include <iostream>

#include "campaign/calibration.hpp"
#include "cli/commands.hpp"
#include "cli/signals.hpp"
#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace semta::cli {

int run_calibrate(const CalibrateCliOptions& o, const std::string& command_line) {
  SignalGuard signals;
  if (o.out.empty()) throw InputError("semta calibrate: --out DIR is required (where the curve files go)");
  if (o.trials < 1) throw InputError("semta calibrate: --trials " + std::to_string(o.trials) + ": expected >= 1");
  if (!(o.seconds > 0)) throw InputError("semta calibrate: --seconds: expected > 0");
  campaign::CalibrationRequest r;
  r.scene = o.scene.scene.empty() ? std::string("default") : std::filesystem::absolute(o.scene.scene).string();
  r.overrides = o.scene.overrides;
  if (!o.ranges_m.empty()) r.ranges_m = o.ranges_m;
  for (double d : r.ranges_m)
    if (!(d > 0)) throw InputError("semta calibrate: --ranges: expected distances > 0 m");
  r.trials = o.trials;
  r.seed = o.seed;
  r.seconds = o.seconds;
  r.batch = o.batch;
  r.command = command_line;
  const auto files = campaign::calibrate(r, &signals.flag(), [](const campaign::RunProgress& p) {
    // ETA: the mean time per trial so far times the trials left (the points differ in range, not in work).
    const double eta = p.done > 0 ? p.elapsed_s / static_cast<double>(p.done) * static_cast<double>(p.total - p.done) : 0;
    std::cerr << "\rsemta calibrate: " << p.done << "/" << p.total << " trials, " << std::fixed << std::setprecision(0)
              << p.elapsed_s << " s, ETA " << eta << " s   " << std::flush;
  });
  std::cerr << "\n";
  std::filesystem::create_directories(o.out);
  for (const auto& [name, text] : files) io::write_file_atomic(std::filesystem::path(o.out) / name, text);
  std::cout << "semta calibrate: wrote";
  for (const auto& [name, text] : files) std::cout << " " << name;
  std::cout << " to " << o.out << "\n";
  return 0;
}

}  // namespace semta::cli
