#pragma once
// Host side of kernels/compact.cl: turns a frame's hit mask into the sorted
// sparse list of declared cells, the only per-cell data read back from the
// device, and clears the mask for the next frame.
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/detected_cell.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/precision.hpp"

namespace semta::dsp {

struct CompactionInput {
  const cl::DeviceBuffer* power = nullptr;
  const cl::DeviceBuffer* cross = nullptr;         // null without monopulse
  const cl::DeviceBuffer* noise = nullptr;         // per-cell noise estimate (CFAR) ...
  const cl::DeviceBuffer* scalar_noise = nullptr;  // ... or the threshold detector's floor
  int min_hits = 1;                                // M of M-of-N; 1 for incoherent frames
  double scale = 1.0;                              // 1/K for an incoherent sum of K CPIs
};

class DetectionCompactor {
 public:
  DetectionCompactor(cl::ClContext& ctx, int n_s, int n_p, int gate_first, int gate_last, Precision precision);

  // The device buffers the constructor allocates (engine::Plan lists them).
  static BufferList buffers(int n_s, int n_p, Precision precision);

  std::vector<DetectedCell> compact(cl::DeviceBuffer& mask, const CompactionInput& in, cl::DeviceTimer* timer = nullptr);

 private:
  cl::ClContext& ctx_;
  int n_s_, n_p_, cells_, groups_, gate_first_, gate_last_;
  Precision precision_;
  cl::KernelHandle count_, scan_, emit_;
  cl::DeviceBuffer counts_, records_;
  std::vector<unsigned char> staging_;
};

}  // namespace semta::dsp
