// The one translation unit that includes vkFFT.h (it defines non-inline
// functions; a second includer would break the link).
#define VKFFT_BACKEND 3
#include "cl/fft/vkfft_plan.hpp"

#include <vkFFT.h>

#include <chrono>
#include <cstring>
#include <optional>
#include <vector>

#include "cl/cl_error.hpp"
#include "cl/context.hpp"
#include "cl/handles.hpp"
#include "cl/fft/cache_file.hpp"
#include "cl/fft/fft_error.hpp"
#include "cl/fft/fft_factors.hpp"
#include "cl/fft/sanitizer.hpp"

namespace semta::cl::fft {
namespace {

// Whether cached binaries are loaded (they are always stored). Not under
// AddressSanitizer: VkFFT 1.2.26's loader over-reads its own allocation by
// one byte (see to_vkfft_load_string), which ASan rightly reports.
constexpr bool kLoadsBinaries = !kAddressSanitizer;

}  // namespace

std::string_view vkfft_result_name(long code) {
  switch (code) {
#define SEMTA_VKFFT_NAME(x) \
  case x:                   \
    return #x;
    SEMTA_VKFFT_NAME(VKFFT_SUCCESS)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_MALLOC_FAILED)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INSUFFICIENT_CODE_BUFFER)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INSUFFICIENT_TEMP_BUFFER)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_PLAN_NOT_INITIALIZED)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_NULL_TEMP_PASSED)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_PHYSICAL_DEVICE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_DEVICE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_QUEUE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_COMMAND_POOL)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_FENCE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_ONLY_FORWARD_FFT_INITIALIZED)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_ONLY_INVERSE_FFT_INITIALIZED)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_CONTEXT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_INVALID_PLATFORM)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_ENABLED_saveApplicationToString)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_FILE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_FFTdim)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_size)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_bufferSize)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_buffer)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_tempBufferSize)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_tempBuffer)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_inputBufferSize)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_inputBuffer)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_outputBufferSize)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_outputBuffer)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_kernelSize)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_kernel)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPTY_applicationString)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_EMPRY_useCustomBluesteinPaddingPattern_arrays)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_UNSUPPORTED_RADIX)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_UNSUPPORTED_FFT_LENGTH)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_UNSUPPORTED_FFT_LENGTH_R2C)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_UNSUPPORTED_FFT_LENGTH_DCT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_UNSUPPORTED_FFT_OMIT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_ALLOCATE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_MAP_MEMORY)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_ALLOCATE_COMMAND_BUFFERS)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_BEGIN_COMMAND_BUFFER)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_END_COMMAND_BUFFER)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SUBMIT_QUEUE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_WAIT_FOR_FENCES)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_RESET_FENCES)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_DESCRIPTOR_POOL)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_DESCRIPTOR_SET_LAYOUT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_ALLOCATE_DESCRIPTOR_SETS)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_PIPELINE_LAYOUT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_SHADER_PREPROCESS)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_SHADER_PARSE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_SHADER_LINK)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_SPIRV_GENERATE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_SHADER_MODULE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_INSTANCE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SETUP_DEBUG_MESSENGER)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_FIND_PHYSICAL_DEVICE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_DEVICE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_FENCE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_COMMAND_POOL)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_BUFFER)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_ALLOCATE_MEMORY)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_BIND_BUFFER_MEMORY)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_FIND_MEMORY)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SYNCHRONIZE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_COPY)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_PROGRAM)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_COMPILE_PROGRAM)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_GET_CODE_SIZE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_GET_CODE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_DESTROY_PROGRAM)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_LOAD_MODULE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_GET_FUNCTION)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SET_DYNAMIC_SHARED_MEMORY)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_MODULE_GET_GLOBAL)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_LAUNCH_KERNEL)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_EVENT_RECORD)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_ADD_NAME_EXPRESSION)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_INITIALIZE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SET_DEVICE_ID)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_GET_DEVICE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_CONTEXT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_PIPELINE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SET_KERNEL_ARG)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_COMMAND_QUEUE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_RELEASE_COMMAND_QUEUE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_ENUMERATE_DEVICES)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_GET_ATTRIBUTE)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_EVENT)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_CREATE_COMMAND_LIST)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_DESTROY_COMMAND_LIST)
    SEMTA_VKFFT_NAME(VKFFT_ERROR_FAILED_TO_SUBMIT_BARRIER)
#undef SEMTA_VKFFT_NAME
    default:
      return "VKFFT_UNKNOWN_ERROR";
  }
}

int vkfft_version() { return VkFFTGetVersion(); }

bool VkfftPlan::loads_cached_binaries() { return kLoadsBinaries; }

std::string VkfftTuning::key() const {
  return "coal" + std::to_string(coalesced_memory) + ",aim" + std::to_string(aim_threads) + ",rb" +
         std::to_string(register_boost) + (register_boost_non_pow2 ? "np2" : "") + ",reorder" +
         (disable_reorder_four_step ? "0" : "1") + ",bwb" + std::to_string(bandwidth_boost);
}

// VkFFT keeps pointers to these for the plan's lifetime (configuration.device,
// .context, .commandQueue, .bufferSize, .buffer), so they live here, at a
// fixed address, next to the application.
struct VkfftPlan::App {
  VkFFTApplication app{};
  cl_platform_id platform = nullptr;
  cl_device_id device = nullptr;
  cl_context context = nullptr;
  cl_command_queue queue = nullptr;
  std::uint64_t buffer_size = 0;
  // The launch buffer slot: VkFFT stores &buffer and dereferences it at each
  // clSetKernelArg, so execute() writes the cl_mem of the call here.
  cl_mem buffer = nullptr;
  ~App() { deleteVkFFT(&app); }  // idempotent: VkFFT nulls what it frees
};

namespace {

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

// The binaries of a saved application, in VkFFT's own save order (inverse
// plan, then forward; per axis its uploads, then the extra inverse-Bluestein
// uploads, then the R2C stage), which is also the order initializeVkFFT
// consumes them when loading.
std::vector<std::string_view> saved_binaries(const VkFFTApplication& app) {
  std::vector<std::string_view> out;
  const VkFFTPlan* plans[2] = {app.configuration.makeForwardPlanOnly ? nullptr : app.localFFTPlan_inverse,
                               app.configuration.makeInversePlanOnly ? nullptr : app.localFFTPlan};
  for (const VkFFTPlan* plan : plans) {
    if (plan == nullptr) continue;
    for (std::uint64_t i = 0; i < app.configuration.FFTdim; ++i) {
      for (std::uint64_t j = 0; j < plan->numAxisUploads[i]; ++j)
        out.emplace_back(static_cast<const char*>(plan->axes[i][j].binary), plan->axes[i][j].binarySize);
      if (app.useBluesteinFFT[i] && plan->numAxisUploads[i] > 1)
        for (std::uint64_t j = 1; j < plan->numAxisUploads[i]; ++j)
          out.emplace_back(static_cast<const char*>(plan->inverseBluesteinAxes[i][j].binary),
                           plan->inverseBluesteinAxes[i][j].binarySize);
      if (plan->multiUploadR2C && i == 0)
        out.emplace_back(static_cast<const char*>(plan->R2Cdecomposition.binary), plan->R2Cdecomposition.binarySize);
    }
  }
  return out;
}

// Our cache payload: u64 count, then (u64 length, bytes) per binary.
std::string pack(const std::vector<std::string_view>& binaries) {
  std::string s;
  auto put = [&s](std::uint64_t v) { s.append(reinterpret_cast<const char*>(&v), sizeof v); };
  put(binaries.size());
  for (auto b : binaries) {
    put(b.size());
    s.append(b);
  }
  return s;
}

// VkFFT 1.2.26's OpenCL load format: per binary "<size>\n<bytes>". Its
// loader (vkFFT.h, VkFFTPlanAxis) reads size with strtol, allocates
// malloc(size - 1), copies the size - 2 bytes after the newline, writes a NUL
// and hands `size` bytes to clCreateProgramWithBinary, then advances by
// size + floor(log10(size)) (= the record length when size - 2 bytes follow).
// Its saver writes the binary with sprintf("%s"), which is why we keep our
// own packing; declaring size = length + 2 gives the loader the exact binary
// plus trailing bytes, which the runtime ignores (PoCL's binary header
// carries its own sizes).
//
// The loader reads one byte past its own malloc(size - 1). That byte is
// inside the allocation's slack except when an mmap-served block ends exactly
// on a page (glibc: 16-byte header + size - 1 a multiple of the page), so
// such sizes get one extra zero byte of padding. AddressSanitizer still sees
// the over-read, hence kLoadsBinaries.
std::optional<std::string> to_vkfft_load_string(const std::string& payload) {
  std::size_t pos = 0;
  auto get = [&](std::uint64_t& v) {
    if (payload.size() - pos < sizeof v) return false;
    std::memcpy(&v, payload.data() + pos, sizeof v);
    pos += sizeof v;
    return true;
  };
  std::uint64_t count = 0;
  if (!get(count) || count == 0 || count > 64) return std::nullopt;
  std::string out;
  for (std::uint64_t i = 0; i < count; ++i) {
    std::uint64_t len = 0;
    if (!get(len) || len == 0 || payload.size() - pos < len) return std::nullopt;
    std::uint64_t declared = len + 2;
    const std::uint64_t pad = (declared - 1 + 16) % 4096 == 0 ? 1 : 0;
    declared += pad;
    out += std::to_string(declared) + "\n";
    out.append(payload, pos, len);
    out.append(pad, '\0');
    pos += len;
  }
  if (pos != payload.size()) return std::nullopt;
  out.append(8, '\0');  // strtol of a next record, should VkFFT look, stops at NUL
  return out;
}

}  // namespace

VkfftPlan::VkfftPlan(ClContext& ctx, const FftLayout& layout, const VkfftTuning& tuning,
                     const std::filesystem::path& cache_dir)
    : FftPlan(ctx, FftBackend::vkfft, layout), app_(std::make_unique<App>()), ctx_(&ctx), cache_dir_(cache_dir),
      tuning_(tuning) {
  outcome_ = plan(*app_, ctx, layout, 1, tuning, cache_dir, &plan_seconds_);
}

VkfftCacheOutcome VkfftPlan::plan(App& a, ClContext& ctx, const FftLayout& layout, std::size_t slabs,
                                  const VkfftTuning& tuning, const std::filesystem::path& cache_dir,
                                  double* plan_seconds) {
  a.platform = ctx.device().platform;
  a.device = ctx.device().id;
  a.context = ctx.context();
  a.queue = ctx.queue();
  a.buffer_size = layout.bytes() * slabs;

  VkFFTConfiguration cfg{};
  if (layout.axis == FftAxis::contiguous) {
    cfg.FFTdim = 1;
    cfg.size[0] = layout.cols;
    cfg.numberBatches = layout.rows * slabs;
  } else {
    cfg.FFTdim = 2;
    cfg.size[0] = layout.cols;
    cfg.size[1] = layout.rows;
    cfg.omitDimension[0] = 1;
    if (slabs > 1) cfg.numberBatches = slabs;  // batch stride: the whole rows x cols array
  }
  cfg.doublePrecision = layout.double_precision ? 1 : 0;
  cfg.normalize = 0;
  cfg.platform = &a.platform;
  cfg.device = &a.device;
  cfg.context = &a.context;
  cfg.commandQueue = &a.queue;
  cfg.bufferSize = &a.buffer_size;
  cfg.coalescedMemory = tuning.coalesced_memory;
  cfg.aimThreads = tuning.aim_threads;
  cfg.registerBoost = tuning.register_boost;
  cfg.registerBoostNonPow2 = tuning.register_boost_non_pow2 ? 1 : 0;
  cfg.disableReorderFourStep = tuning.disable_reorder_four_step ? 1 : 0;
  cfg.performBandwidthBoost = tuning.bandwidth_boost;

  const auto& dev = ctx.device();
  const std::filesystem::path dir =
      !cache_dir.empty() ? cache_dir : (ctx.programs().dir().empty() ? std::filesystem::path() : ctx.programs().dir() / "fft");
  const std::string key = "vkfft-binaries-v1\n" + dev.platform_name + "\n" + dev.name + "\n" + dev.driver_version +
                          "\nvkfft " + std::to_string(VkFFTGetVersion()) + "\n" + layout.key() + "\n" + tuning.key() +
                          (slabs > 1 ? "\nslabs " + std::to_string(slabs) : "");
  const auto path = cache_path(dir, "vkfft", key, ".bin");
  const bool bluestein = largest_prime_factor(layout.cols) > 13 || largest_prime_factor(layout.rows) > 13;
  const bool cacheable = !path.empty() && !bluestein;

  const auto t0 = std::chrono::steady_clock::now();
  if (cacheable) {
    if (auto payload = kLoadsBinaries ? read_cache_file(path, key) : std::nullopt) {
      if (auto load = to_vkfft_load_string(*payload)) {
        VkFFTConfiguration load_cfg = cfg;
        load_cfg.loadApplicationFromString = 1;
        load_cfg.loadApplicationString = load->data();
        if (initializeVkFFT(&a.app, load_cfg) == VKFFT_SUCCESS) {
          *plan_seconds = seconds_since(t0);
          return VkfftCacheOutcome::loaded;
        }
        // A binary the runtime refuses (driver updated in place): rebuild.
        deleteVkFFT(&a.app);
        a.app = VkFFTApplication{};
      }
    }
  }
  cfg.saveApplicationToString = cacheable ? 1 : 0;
  const VkFFTResult res = initializeVkFFT(&a.app, cfg);
  *plan_seconds = seconds_since(t0);
  if (res != VKFFT_SUCCESS)
    throw FftError("VkFFT", "initializeVkFFT", res, std::string(vkfft_result_name(res)),
                   layout.describe() + (slabs > 1 ? " x " + std::to_string(slabs) + " slabs" : ""));
  if (cacheable && a.app.useBluesteinFFT[0] == 0 && a.app.useBluesteinFFT[1] == 0 &&
      write_cache_file(path, key, pack(saved_binaries(a.app))))
    return VkfftCacheOutcome::compiled_and_stored;
  return VkfftCacheOutcome::compiled_uncached;
}

VkfftPlan::~VkfftPlan() = default;

void VkfftPlan::append(App& a, cl_mem data, FftDirection direction, const FftLayout& layout) {
  a.buffer = data;
  VkFFTLaunchParams params{};
  params.commandQueue = &a.queue;
  params.buffer = &a.buffer;
  // VkFFT: -1 is exp(-j...), the forward transform; 1 the (unnormalised) inverse.
  const int inverse = direction == FftDirection::forward ? -1 : 1;
  const VkFFTResult res = VkFFTAppend(&a.app, inverse, &params);
  if (res != VKFFT_SUCCESS)
    throw FftError("VkFFT", direction == FftDirection::forward ? "VkFFTAppend(forward)" : "VkFFTAppend(inverse)",
                   res, std::string(vkfft_result_name(res)), layout.describe());
}

void VkfftPlan::execute(cl_mem data, FftDirection direction) { append(*app_, data, direction, layout()); }

void VkfftPlan::execute_slabs(cl_mem data, std::size_t slabs, std::size_t slab_bytes, FftDirection direction) {
  if (slab_bytes != layout().bytes()) {  // padded slabs: the plan on a sub-buffer per slab
    for (std::size_t s = 0; s < slabs; ++s) {
      cl_buffer_region region{s * slab_bytes, layout().bytes()};
      cl_int err = CL_SUCCESS;
      const MemHandle slab(clCreateSubBuffer(data, 0, CL_BUFFER_CREATE_TYPE_REGION, &region, &err));
      check(err, "clCreateSubBuffer");
      execute(slab.get(), direction);
    }
    return;
  }
  auto& app = batched_[slabs];
  if (!app) {
    auto made = std::make_unique<App>();
    double seconds = 0;
    (void)plan(*made, *ctx_, layout(), slabs, tuning_, cache_dir_, &seconds);
    app = std::move(made);
  }
  append(*app, data, direction, layout());
}

}  // namespace semta::cl::fft
