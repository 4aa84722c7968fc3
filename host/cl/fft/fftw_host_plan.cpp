#include "cl/fft/fftw_host_plan.hpp"

#include <fftw3.h>

#include <chrono>
#include <cstdlib>
#include <limits>
#include <memory>
#include <mutex>
#include <string>

#include "cl/fft/cache_file.hpp"
#include "cl/fft/fft_error.hpp"

namespace semta::cl::fft {
namespace {

// FFTW's double (fftw_) and single (fftwf_) libraries behind one name.
template <bool Double>
struct Fftw;

template <>
struct Fftw<true> {
  using plan = fftw_plan;
  using complex = fftw_complex;
  static constexpr const char* precision = "double";
  static plan make(int n, int howmany, complex* a, int stride, int dist, int sign, unsigned flags) {
    return fftw_plan_many_dft(1, &n, howmany, a, nullptr, stride, dist, a, nullptr, stride, dist, sign, flags);
  }
  static void execute(plan p, void* data) {
    auto* a = static_cast<complex*>(data);
    fftw_execute_dft(p, a, a);
  }
  static void destroy(plan p) { fftw_destroy_plan(p); }
  static complex* alloc(std::size_t n) { return fftw_alloc_complex(n); }
  static void release(complex* a) { fftw_free(a); }
  static int alignment_of(const void* p) { return fftw_alignment_of(static_cast<double*>(const_cast<void*>(p))); }
  static int init_threads() { return fftw_init_threads(); }
  static void plan_with_nthreads(int n) { fftw_plan_with_nthreads(n); }
  static bool import_wisdom(const std::string& s) { return fftw_import_wisdom_from_string(s.c_str()) != 0; }
  static std::string export_wisdom() {
    std::unique_ptr<char, decltype(&std::free)> s(fftw_export_wisdom_to_string(), &std::free);
    return s ? std::string(s.get()) : std::string();
  }
  static std::string version() { return fftw_version; }
};

template <>
struct Fftw<false> {
  using plan = fftwf_plan;
  using complex = fftwf_complex;
  static constexpr const char* precision = "float";
  static plan make(int n, int howmany, complex* a, int stride, int dist, int sign, unsigned flags) {
    return fftwf_plan_many_dft(1, &n, howmany, a, nullptr, stride, dist, a, nullptr, stride, dist, sign, flags);
  }
  static void execute(plan p, void* data) {
    auto* a = static_cast<complex*>(data);
    fftwf_execute_dft(p, a, a);
  }
  static void destroy(plan p) { fftwf_destroy_plan(p); }
  static complex* alloc(std::size_t n) { return fftwf_alloc_complex(n); }
  static void release(complex* a) { fftwf_free(a); }
  static int alignment_of(const void* p) { return fftwf_alignment_of(static_cast<float*>(const_cast<void*>(p))); }
  static int init_threads() { return fftwf_init_threads(); }
  static void plan_with_nthreads(int n) { fftwf_plan_with_nthreads(n); }
  static bool import_wisdom(const std::string& s) { return fftwf_import_wisdom_from_string(s.c_str()) != 0; }
  static std::string export_wisdom() {
    std::unique_ptr<char, decltype(&std::free)> s(fftwf_export_wisdom_to_string(), &std::free);
    return s ? std::string(s.get()) : std::string();
  }
  static std::string version() { return fftwf_version; }
};

// FFTW's planner is process-global and not thread-safe: every planner call
// below holds this lock. threads_ready records fftw(f)_init_threads, which
// must run once per library before any threaded plan.
struct PlannerState {
  std::mutex mutex;
  bool threads_ready[2] = {false, false};  // [double?]
};

PlannerState& planner() {
  static PlannerState state;
  return state;
}

template <bool Double>
class Plans {
 public:
  using F = Fftw<Double>;

  Plans(const FftLayout& layout, int threads, const std::filesystem::path& wisdom_dir)
      : layout_(layout), threads_(threads) {
    if (wisdom_dir.empty()) {
      wisdom_key_.clear();
    } else {
      wisdom_key_ = "fftw-wisdom-v1\n" + F::version() + "\n" + F::precision;
      wisdom_path_ = cache_path(wisdom_dir, "fftw-wisdom", wisdom_key_, ".txt");
    }
    std::lock_guard lock(planner().mutex);
    forward_ = make_locked(FFTW_FORWARD, 0, &aligned_to_);
    try {
      inverse_ = make_locked(FFTW_BACKWARD, 0, nullptr);
    } catch (...) {
      F::destroy(forward_);
      throw;
    }
  }

  ~Plans() {
    std::lock_guard lock(planner().mutex);  // fftw_destroy_plan is a planner call
    for (auto p : {forward_, inverse_, unaligned_forward_, unaligned_inverse_})
      if (p) F::destroy(p);
  }

  void execute(void* data, FftDirection direction) {
    const bool fwd = direction == FftDirection::forward;
    if (F::alignment_of(data) == aligned_to_) {
      F::execute(fwd ? forward_ : inverse_, data);
      return;
    }
    typename F::plan& slot = fwd ? unaligned_forward_ : unaligned_inverse_;
    {
      std::lock_guard lock(planner().mutex);
      if (!slot) slot = make_locked(fwd ? FFTW_FORWARD : FFTW_BACKWARD, FFTW_UNALIGNED, nullptr);
    }
    F::execute(slot, data);
  }

 private:
  // Caller holds planner().mutex.
  typename F::plan make_locked(int sign, unsigned extra_flags, int* alignment) {
    auto& st = planner();
    if (!st.threads_ready[Double]) {
      if (F::init_threads() == 0)
        throw FftError("FFTW", Double ? "fftw_init_threads" : "fftwf_init_threads", 0, "FFTW_FAILURE",
                       "cannot start FFTW's threads");
      st.threads_ready[Double] = true;
    }
    // One wisdom file holds every shape of every process on the machine.
    // Under its lock, from reading it to writing it back: the first process
    // to plan a shape decides that shape's plan for all later ones (so two
    // runs of one scene use the same plan and round the same), and what we
    // write back is the union with what others wrote since (imported just
    // now), never our older copy over theirs.
    CacheFileLock file_lock(wisdom_path_);
    if (!wisdom_key_.empty())
      if (auto w = read_cache_file(wisdom_path_, wisdom_key_)) F::import_wisdom(*w);
    const bool contiguous = layout_.axis == FftAxis::contiguous;
    const int n = static_cast<int>(layout_.length());
    const int howmany = static_cast<int>(layout_.batch());
    const int stride = contiguous ? 1 : static_cast<int>(layout_.cols);
    const int dist = contiguous ? static_cast<int>(layout_.cols) : 1;
    // MEASURE overwrites its arrays: plan on scratch, never on the caller's data.
    std::unique_ptr<typename F::complex, void (*)(typename F::complex*)> scratch(
        F::alloc(layout_.rows * layout_.cols), &F::release);
    if (!scratch) throw FftError("FFTW", "fftw_alloc_complex", 0, "FFTW_FAILURE", "out of memory for " + layout_.describe());
    if (alignment) *alignment = F::alignment_of(scratch.get());
    F::plan_with_nthreads(threads_);
    typename F::plan p = F::make(n, howmany, scratch.get(), stride, dist, sign, FFTW_MEASURE | extra_flags);
    if (!p)
      throw FftError("FFTW", Double ? "fftw_plan_many_dft" : "fftwf_plan_many_dft", 0, "FFTW_NULL_PLAN",
                     layout_.describe());
    if (!wisdom_key_.empty()) {
      const std::string w = F::export_wisdom();
      if (!w.empty() && w != last_wisdom_) {
        write_cache_file(wisdom_path_, wisdom_key_, w);
        last_wisdom_ = w;
      }
    }
    return p;
  }

  FftLayout layout_;
  int threads_;
  std::string wisdom_key_;
  std::filesystem::path wisdom_path_;
  std::string last_wisdom_;
  int aligned_to_ = 0;
  typename F::plan forward_ = nullptr;
  typename F::plan inverse_ = nullptr;
  typename F::plan unaligned_forward_ = nullptr;
  typename F::plan unaligned_inverse_ = nullptr;
};

}  // namespace

struct FftwHostPlan::Impl {
  std::unique_ptr<Plans<true>> f64;
  std::unique_ptr<Plans<false>> f32;
};

FftwHostPlan::FftwHostPlan(const FftLayout& layout, int threads, const std::filesystem::path& wisdom_dir)
    : layout_(layout), threads_(threads < 1 ? 1 : threads), impl_(std::make_unique<Impl>()) {
  if (layout.rows == 0 || layout.cols == 0) throw FftUnsupported("FFTW", "empty layout " + layout.describe());
  // fftw_plan_many_dft takes int sizes, strides and distances.
  if (layout.rows * layout.cols > static_cast<std::size_t>(std::numeric_limits<int>::max()))
    throw FftUnsupported("FFTW", "more than 2^31 - 1 elements in " + layout.describe());
  const auto t0 = std::chrono::steady_clock::now();
  if (layout.double_precision)
    impl_->f64 = std::make_unique<Plans<true>>(layout, threads_, wisdom_dir);
  else
    impl_->f32 = std::make_unique<Plans<false>>(layout, threads_, wisdom_dir);
  plan_seconds_ = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

FftwHostPlan::~FftwHostPlan() = default;

void FftwHostPlan::execute(void* data, FftDirection direction) {
  if (impl_->f64)
    impl_->f64->execute(data, direction);
  else
    impl_->f32->execute(data, direction);
}

}  // namespace semta::cl::fft
