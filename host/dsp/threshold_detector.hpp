#pragma once
// Host side of kernels/threshold.cl: detect_type = "threshold", P over
// thresh dB above the noise floor estimated from the cube (median of a
// log-power histogram, kernels/threshold.cl).
#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "dsp/mark_params.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/precision.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/slot_table.hpp"

namespace semta::dsp {

struct ThresholdConfig {
  double thresh_db = 15;
  int n_s = 0, n_p = 0;
  int gate_first = 0, gate_last = 0;
};

// A batch's threshold-detection inputs and outputs, one region per slot (dsp/device_chain.hpp).
struct ThresholdSlots {
  SlotStrided power, histogram, mask, status;
};

class ThresholdDetector {
 public:
  // slot: a batch slot's histogram region, used in place of its own (dsp/slot_regions.hpp).
  ThresholdDetector(cl::ClContext& ctx, const ThresholdConfig& config, Precision precision,
                    SlotRegions* slot = nullptr);

  // The device buffers the constructor allocates (engine::Plan lists them).
  static BufferList buffers();

  // `integrated_cpis` K: the cube is an incoherent sum of K CPIs (1: one CPI).
  // One cube: detect_slots over one slot at stride 0, with this detector's own histogram.
  void detect(const cl::DeviceBuffer& power, cl::DeviceBuffer& mask, cl::DeviceBuffer& status, const MarkParams& mark,
              int integrated_cpis, cl::DeviceTimer* timer = nullptr);
  // One cube on the buffers given (a batch slot's regions, strides unused).
  void detect(const ThresholdSlots& one, const MarkParams& mark, int integrated_cpis, cl::DeviceTimer* timer = nullptr);

  // detect for every slot in `slots` (chain_abi.h slot_entry) at once, on
  // the slots' regions of `buffers`: the same per-cell operations as detect
  // on one slot's buffers (each slot's own histogram, floor and hit mask).
  void detect_slots(const ThresholdSlots& buffers, const cl::DeviceBuffer& slots, std::size_t entries,
                    const MarkParams& mark, int integrated_cpis, cl::DeviceTimer* timer = nullptr);

  // Floor of the last detect() (real bits after the 4096 bins), for compaction.
  const cl::DeviceBuffer& histogram() const { return hist_; }
  double read_floor() const;

 private:
  cl::ClContext& ctx_;
  ThresholdConfig config_;
  Precision precision_;
  cl::KernelHandle hist_slots_, floor_slots_, detect_slots_;
  cl::DeviceBuffer hist_, one_slot_;
};

}  // namespace semta::dsp
