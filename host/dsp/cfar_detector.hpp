#pragma once
// Host side of kernels/cfar.cl: 2D CFAR on a power cube [doppler][range],
// marking detections in the hit mask and writing the noise estimate of every
// tested cell. type: cell averaging (cfar_detect_slots), greatest-of
// (cfar_go_slots) or ordered statistic (cfar_os_slots); the variants have a
// one-CPI threshold only (dsp/cfar_variant_threshold.hpp), so a GO or OS
// detector refuses `integrated` when integrated_cpis > 1.
#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "core/signal_choices.hpp"
#include "dsp/cfar_threshold.hpp"
#include "dsp/mark_params.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/precision.hpp"
#include "dsp/slot_regions.hpp"
#include "dsp/slot_table.hpp"

namespace semta::dsp {

struct CfarConfig {
  CfarWindow window;
  double pfa = 1e-6;
  int n_s = 0, n_p = 0;
  int gate_first = 0, gate_last = 0;  // range bins tested (rng_limits)
  int integrated_cpis = 1;            // K of the incoherent frames' alpha table
  CfarType type = CfarType::ca;
  double os_rank = 0.75;  // OS: k = round(os_rank N) of the N training cells
};

// A batch's CFAR inputs and outputs, one region per slot (dsp/device_chain.hpp).
struct CfarSlots {
  SlotStrided power, prefix, noise, mask, status;
};

class CfarDetector {
 public:
  // slot: a batch slot's cfar_prefix and cfar_noise regions, used in place of its own (dsp/slot_regions.hpp).
  CfarDetector(cl::ClContext& ctx, const CfarConfig& config, Precision precision, SlotRegions* slot = nullptr);

  // `integrated` selects the alpha table of an incoherent sum of K CPIs.
  // One cube: detect_slots over one slot at stride 0, with this detector's
  // own row sums and noise estimate.
  void detect(const cl::DeviceBuffer& power, cl::DeviceBuffer& mask, cl::DeviceBuffer& status, const MarkParams& mark,
              bool integrated, cl::DeviceTimer* timer = nullptr);
  // One cube on the buffers given (a batch slot's regions, strides unused).
  void detect(const CfarSlots& one, const MarkParams& mark, bool integrated, cl::DeviceTimer* timer = nullptr);

  // detect for every slot in `slots` (chain_abi.h slot_entry) at once, on
  // the slots' regions of `buffers`: the same per-cell operations as detect
  // on one slot's buffers, so each slot's noise estimate and hit mask are
  // those it gets alone.
  void detect_slots(const CfarSlots& buffers, const cl::DeviceBuffer& slots, std::size_t entries,
                    const MarkParams& mark, bool integrated, cl::DeviceTimer* timer = nullptr);

  // The device buffers the constructor allocates (engine::Plan lists them).
  static BufferList buffers(const CfarConfig& config, Precision precision);

  const cl::DeviceBuffer& noise_estimate() const { return noise_; }
  const cl::DeviceBuffer& row_sums() const { return prefix_; }
  const std::vector<double>& alpha(bool integrated) const { return integrated ? alpha_k_ : alpha_1_; }

 private:
  cl::ClContext& ctx_;
  CfarConfig config_;
  Precision precision_;
  void detect_variant_slots(const CfarSlots& buffers, const cl::DeviceBuffer& slots, std::size_t entries,
                            const MarkParams& mark, cl::DeviceTimer* timer);

  cl::KernelHandle prefix_slots_, detect_slots_;
  cl::DeviceBuffer prefix_, noise_, alpha_1_buf_, alpha_k_buf_, one_slot_, os_rank_buf_;
  std::vector<double> alpha_1_, alpha_k_;
};

}  // namespace semta::dsp
