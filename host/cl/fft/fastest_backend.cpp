#include "cl/fft/fastest_backend.hpp"

#include <fftw3.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <memory>
#include <sstream>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/fft/cache_file.hpp"
#include "cl/fft/clfft_library.hpp"
#include "cl/fft/fft_error.hpp"
#include "cl/fft/sanitizer.hpp"
#include "cl/fft/vkfft_plan.hpp"
#include "core/errors.hpp"
#include "core/timing.hpp"

namespace semta::cl::fft {
namespace {

std::string selection_key(const ClContext& ctx, std::span<const FftLayout> layouts,
                          const std::vector<FftBackend>& candidates) {
  const auto& d = ctx.device();
  std::string key = "fft-backend-choice-v1\n" + d.platform_name + "\n" + d.name + "\n" + d.driver_version +
                    "\nvkfft " + std::to_string(vkfft_version()) + "\nclfft " + ClfftLibrary::version() +
                    "\nfftw " + fftw_version + "\nlayouts";
  for (const auto& l : layouts) key += " " + l.key();
  key += "\ncandidates";
  for (auto b : candidates) key += " " + std::string(backend_name(b));
  return key;
}

// Small, bounded values: a transform pair multiplies by N, so each timed
// pair starts again from this data rather than from the previous result.
template <typename Real>
std::vector<Real> test_signal(const FftLayout& layout) {
  std::vector<Real> v(2 * layout.rows * layout.cols);
  for (std::size_t i = 0; i < v.size(); ++i) v[i] = static_cast<Real>(static_cast<double>(i % 17) / 16.0 - 0.5);
  return v;
}

// Timing runs of all candidates are interleaved (round r of every backend,
// then round r + 1), so a burst of load from another process falls on all
// of them alike instead of on whichever was being measured.
std::vector<BackendTiming> measure(ClContext& ctx, std::span<const FftLayout> layouts,
                                   const BackendSelectionOptions& opt) {
  struct Candidate {
    BackendTiming timing;
    std::vector<std::unique_ptr<FftPlan>> plans;      // per layout
    std::vector<std::vector<double>> runs;             // per layout
  };
  std::vector<Candidate> cands;
  for (FftBackend b : opt.candidates) {
    Candidate c;
    c.timing.backend = b;
    try {
      for (const auto& layout : layouts) c.plans.push_back(make_fft_plan(ctx, b, layout));
      c.timing.available = true;
      c.runs.resize(layouts.size());
    } catch (const Error& e) {  // FftUnsupported, FftError, ClError
      c.plans.clear();
      c.timing.reason = e.what();
    }
    cands.push_back(std::move(c));
  }
  // One data buffer per layout, shared by the candidates and rewritten before
  // each timed pair (a forward + inverse pair multiplies the data by N).
  std::vector<DeviceBuffer> data;
  std::vector<std::vector<float>> f32;
  std::vector<std::vector<double>> f64;
  for (const auto& layout : layouts) {
    data.emplace_back(ctx, layout.bytes(), "fft backend timing " + layout.key());
    f32.push_back(layout.double_precision ? std::vector<float>() : test_signal<float>(layout));
    f64.push_back(layout.double_precision ? test_signal<double>(layout) : std::vector<double>());
  }
  for (int round = 0; round < opt.warmup + opt.repeats; ++round) {
    for (auto& c : cands) {
      if (!c.timing.available) continue;
      try {
        for (std::size_t i = 0; i < layouts.size(); ++i) {
          if (layouts[i].double_precision)
            data[i].write(ctx.queue(), std::span<const double>(f64[i]));
          else
            data[i].write(ctx.queue(), std::span<const float>(f32[i]));
          ctx.finish();
          const auto t0 = std::chrono::steady_clock::now();
          c.plans[i]->forward(data[i].get());
          c.plans[i]->inverse(data[i].get());
          ctx.finish();
          if (round >= opt.warmup)
            c.runs[i].push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        }
      } catch (const Error& e) {
        c.timing.available = false;
        c.timing.reason = e.what();
        c.plans.clear();
      }
    }
  }
  std::vector<BackendTiming> out;
  for (auto& c : cands) {
    if (c.timing.available)
      for (auto& r : c.runs) c.timing.seconds += median(r);
    out.push_back(c.timing);
  }
  return out;
}

// Cache payload, one record per line: "choice <name>", then
// "timing <name> <0|1> <seconds> <reason>" per candidate.
std::string encode(const BackendSelection& s) {
  std::ostringstream out;
  out.precision(17);
  out << "choice " << backend_name(s.backend) << "\n";
  for (const auto& t : s.timings) {
    std::string reason = t.reason;
    std::replace(reason.begin(), reason.end(), '\n', ' ');
    out << "timing " << backend_name(t.backend) << " " << (t.available ? 1 : 0) << " " << t.seconds << " " << reason
        << "\n";
  }
  return out.str();
}

bool decode(const std::string& payload, BackendSelection& s) {
  std::istringstream in(payload);
  std::string line;
  bool have_choice = false;
  try {
    while (std::getline(in, line)) {
      std::istringstream ls(line);
      std::string tag, name;
      ls >> tag >> name;
      if (tag == "choice") {
        s.backend = parse_backend(name);
        have_choice = true;
      } else if (tag == "timing") {
        BackendTiming t;
        t.backend = parse_backend(name);
        int available = 0;
        ls >> available >> t.seconds;
        t.available = available != 0;
        std::getline(ls >> std::ws, t.reason);
        s.timings.push_back(t);
      } else {
        return false;
      }
    }
  } catch (const InputError&) {
    return false;
  }
  return have_choice;
}

std::filesystem::path cache_dir(ClContext& ctx, const BackendSelectionOptions& options) {
  if (!options.cache_dir.empty()) return options.cache_dir;
  return ctx.programs().dir().empty() ? std::filesystem::path() : ctx.programs().dir() / "fft";
}

std::optional<BackendSelection> read_selection(const std::filesystem::path& file, const std::string& key) {
  auto payload = read_cache_file(file, key);
  if (!payload) return std::nullopt;
  BackendSelection cached;
  cached.cache_file = file;
  if (!decode(*payload, cached)) return std::nullopt;
  return cached;
}

}  // namespace

std::optional<BackendSelection> cached_backend_selection(ClContext& ctx, std::span<const FftLayout> layouts,
                                                         const BackendSelectionOptions& options) {
  if (layouts.empty() || options.candidates.empty()) return std::nullopt;
  const std::string key = selection_key(ctx, layouts, options.candidates);
  return read_selection(cache_path(cache_dir(ctx, options), "backend", key, ".txt"), key);
}

std::vector<FftBackend> default_candidates() {
  if (clfft_usable_under_sanitizer()) return {FftBackend::vkfft, FftBackend::clfft, FftBackend::fftw};
  return {FftBackend::vkfft, FftBackend::fftw};
}

BackendSelection select_fastest_backend(ClContext& ctx, std::span<const FftLayout> layouts,
                                        const BackendSelectionOptions& options) {
  if (layouts.empty()) throw InputError("select_fastest_backend: no FFT layouts given");
  if (options.candidates.empty()) throw InputError("select_fastest_backend: no candidate backends given");
  if (options.repeats < 1 || options.warmup < 0)
    throw InputError("select_fastest_backend: repeats must be >= 1 and warmup >= 0");
  const std::string key = selection_key(ctx, layouts, options.candidates);
  BackendSelection sel;
  sel.cache_file = cache_path(cache_dir(ctx, options), "backend", key, ".txt");
  if (!options.remeasure)
    if (auto cached = read_selection(sel.cache_file, key)) return *cached;  // measured = false

  sel.measured = true;
  if (options.before_measuring) options.before_measuring();
  const BackendTiming* best = nullptr;
  sel.timings = measure(ctx, layouts, options);
  for (const auto& t : sel.timings)
    if (t.available && (!best || t.seconds < best->seconds)) best = &t;
  if (!best) {
    std::string why;
    for (const auto& t : sel.timings) why += "\n  " + std::string(backend_title(t.backend)) + ": " + t.reason;
    throw FftError("no FFT backend can transform every layout of this run:" + why, "all");
  }
  sel.backend = best->backend;
  write_cache_file(sel.cache_file, key, encode(sel));
  return sel;
}

}  // namespace semta::cl::fft
