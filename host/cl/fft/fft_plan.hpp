#pragma once
// One interface over the FFT backends: in-place complex-to-complex
// transforms of a row-major [rows][cols] array of interleaved complex
// (float, or double with double_precision) held in a cl_mem.
//
//   FftAxis::contiguous  `rows` transforms of length `cols` (unit stride,
//                        distance cols): the range FFT of the channel cube,
//                        rows = n_p * channels
//   FftAxis::strided     `cols` transforms of length `rows` (stride cols,
//                        distance 1): the Doppler FFT along the pulse axis,
//                        cols = channels * n_fft
//
//   forward  X[k] = sum_n x[n] exp(-j 2 pi k n / N)
//   inverse  x[n] = sum_k X[k] exp(+j 2 pi k n / N)   UNNORMALISED: inverse(forward(x)) = N x;
//                                                    the caller folds 1/N into its own scaling.
//
// Plans are made once per layout and reused; nothing is compiled or planned
// per call. forward/inverse are enqueued on the context's in-order queue
// (VkFFT, clFFT) or run on the host before returning (FFTW: it maps the
// buffer, which waits for earlier work, and unmaps it after); either way any
// later command on that queue sees the result.
//
// A plan is used by one thread at a time (VkFFT and clFFT keep per-plan
// launch state); different plans may run on different threads.
//
// Backends (one class each): VkfftPlan (vkfft_plan.hpp), ClfftPlan
// (clfft_plan.hpp), FftwMappedPlan (fftw_mapped_plan.hpp).
#include <CL/cl.h>

#include <cstddef>
#include <memory>
#include <string>
#include <string_view>

namespace semta::cl {
class ClContext;
}

namespace semta::cl::fft {

enum class FftBackend { vkfft, clfft, fftw };
enum class FftAxis { contiguous, strided };
enum class FftDirection { forward, inverse };

struct FftLayout {
  std::size_t rows = 0;
  std::size_t cols = 0;
  FftAxis axis = FftAxis::contiguous;
  bool double_precision = false;

  std::size_t length() const { return axis == FftAxis::contiguous ? cols : rows; }  // N of each transform
  std::size_t batch() const { return axis == FftAxis::contiguous ? rows : cols; }
  std::size_t element_bytes() const { return double_precision ? 16 : 8; }
  std::size_t bytes() const { return rows * cols * element_bytes(); }
  // 5 N log2 N per transform: the conventional FFT operation count
  // (benchFFT's "mflops"), whatever the algorithm really does.
  double flops() const;
  // "128 x 2205 contiguous float (128 transforms of length 2205)".
  std::string describe() const;
  // A stable token for cache keys: "128x2205:c:f32".
  std::string key() const;
  bool operator==(const FftLayout&) const = default;
};

std::string_view backend_name(FftBackend b);  // "vkfft", "clfft", "fftw" (the --fft spelling)
std::string_view backend_title(FftBackend b);  // "VkFFT", "clFFT", "FFTW"
// Parses the --fft spelling; throws InputError naming the accepted values.
FftBackend parse_backend(std::string_view name);
inline constexpr FftBackend kAllBackends[] = {FftBackend::vkfft, FftBackend::clfft, FftBackend::fftw};

class FftPlan {
 public:
  FftPlan(const FftPlan&) = delete;
  FftPlan& operator=(const FftPlan&) = delete;
  virtual ~FftPlan();

  // Throw FftError when `data` holds fewer than layout().bytes() bytes, or
  // when the backend's library reports a failure.
  void forward(cl_mem data) { run(data, FftDirection::forward); }
  void inverse(cl_mem data) { run(data, FftDirection::inverse); }
  void run(cl_mem data, FftDirection direction);
  // `slabs` copies of the layout back to back in `data`, `slab_bytes` apart
  // (>= layout().bytes(), a multiple of the device's base address alignment):
  // every slab transformed as run() transforms it alone, bit for bit (a
  // batched campaign's trials, engine/batch_run.hpp). FFTW maps all once, its one plan on each slab (a plan
  // over more transforms may choose other algorithms and roundings); VkFFT launches once for all unpadded
  // slabs (numberBatches = slabs; checked bit for bit on PoCL by campaign runs), else once per slab on
  // sub-buffers, as clFFT always does.
  void run_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction);

  FftBackend backend() const { return backend_; }
  const FftLayout& layout() const { return layout_; }

 protected:
  // Checks what every backend needs: rows, cols >= 1 and fp64 on the device
  // for a double layout (FftUnsupported otherwise).
  FftPlan(const ClContext& ctx, FftBackend backend, const FftLayout& layout);

 private:
  virtual void execute(cl_mem data, FftDirection direction) = 0;
  virtual void execute_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction);
  FftBackend backend_;
  FftLayout layout_;
};

// Plans `layout` with `backend`. Throws FftUnsupported when the backend
// cannot do the layout (clFFT lengths with a prime factor above 13, fp64 on
// a device without it) and FftError when planning fails.
std::unique_ptr<FftPlan> make_fft_plan(ClContext& ctx, FftBackend backend, const FftLayout& layout);

}  // namespace semta::cl::fft
