#pragma once
// Host side of kernels/beamform.cl: forms the sum and difference beams with
// receiver noise into the zero-padded channel cube, and, when a run saves it,
// materialises the per-element receive cube with the same noise.
#include <complex>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/context.hpp"
#include "cl/kernel.hpp"
#include "core/philox.hpp"
#include "dsp/buffer_spec.hpp"
#include "dsp/precision.hpp"
#include "dsp/slot_table.hpp"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

// Where the difference beam goes: null, channel 1 of the channel cube (full
// path); else, unpadded, into `beam` from element `offset` (sparse monopulse).
struct DifferenceDestination {
  cl::DeviceBuffer* beam = nullptr;
  cl_uint offset = 0;
};

// Which random numbers a CPI's noise uses (host/core/philox.hpp).
struct NoiseCounter {
  PhiloxKey key;
  std::uint32_t unit = 0;
  std::uint32_t epoch = 0;  // CPI index within the unit: frame * cpi_per_frame + cpi
};

struct BeamSet {
  std::vector<std::complex<double>> sum;         // w, n_ant
  std::vector<std::complex<double>> difference;  // d, n_ant
};

// A batch's beamforming buffers, one region per slot (dsp/device_chain.hpp):
// each slot's echo signal, channel cube and (sparse path) difference beams;
// difference_offset: the CPI's place in a slot's difference beams (elements).
struct BeamformSlots {
  SlotStrided signal, cube, difference_beam;  // difference_beam: buffer null on the full path
  cl_uint difference_offset = 0;
};

class Beamformer {
 public:
  Beamformer(cl::ClContext& ctx, const sim::RadarParameters& radar, bool per_element, bool element_cube,
             Precision precision);

  // Factorised path: y_c[p] = gains[p][c] s[p] + noise (form_factorised_slots
  // over one slot at stride 0).
  void form_factorised(const cl::DeviceBuffer& signal, std::span<const std::complex<double>> channel_gains,
                       const BeamSet& beams, const NoiseCounter& noise, cl::DeviceBuffer& channel_cube,
                       cl::DeviceTimer* timer = nullptr, DifferenceDestination difference = {});
  // form_factorised for every slot of a batch in one launch. `params`: per
  // entry of the beam_slot table `slots` (kernels/chain_abi.h), in order,
  // what pack_factorised appends for that slot's CPI. The same per-sample
  // operations as form_factorised on the slot's buffers alone.
  void form_factorised_slots(const BeamformSlots& buffers, const cl::DeviceBuffer& params,
                             const cl::DeviceBuffer& slots, std::size_t entries, cl::DeviceTimer* timer = nullptr);
  // One slot's gains and beam norms as the batched kernel reads them (the
  // values form_factorised passes: the gains in the device type, the norms
  // rounded to it), appended to `out`; factorised_params_bytes per slot.
  void pack_factorised(std::span<const std::complex<double>> channel_gains, const BeamSet& beams,
                       std::vector<unsigned char>& out) const;
  std::size_t factorised_params_bytes() const;
  // Per-element path: y_c = w_c^H x + noise.
  void form_elements(const cl::DeviceBuffer& signal, const BeamSet& beams, const NoiseCounter& noise,
                     cl::DeviceBuffer& channel_cube, cl::DeviceTimer* timer = nullptr,
                     DifferenceDestination difference = {});
  // Element cube [element][pulse][n_s] = x + B g, the same g as the beams.
  // element_gains: factorised [pulse][element]; empty on the per-element path.
  void materialise_elements(const cl::DeviceBuffer& signal, std::span<const std::complex<double>> element_gains,
                            const BeamSet& beams, const std::vector<std::complex<double>>& noise_basis,
                            const NoiseCounter& noise, cl::DeviceTimer* timer = nullptr);

  // The device buffers the constructor allocates (engine::Plan lists them).
  static BufferList buffers(const sim::RadarParameters& radar, bool per_element, bool element_cube, Precision precision);

  const cl::DeviceBuffer& element_cube() const { return element_cube_; }
  double noise_scale() const { return noise_scale_; }  // sigma / sqrt(2)

 private:
  static double norm(const std::vector<std::complex<double>>& w);
  // The kernels' last three arguments, from index `first`.
  void set_difference_args(cl_kernel k, cl_uint first, const cl::DeviceBuffer& cube, DifferenceDestination d) const;

  cl::ClContext& ctx_;
  int n_s_, n_s_pad_, n_p_, n_fft_, n_ant_, channels_;
  Precision precision_;
  double noise_scale_;
  cl::KernelHandle factorised_slots_, elements_, materialise_;
  cl::DeviceBuffer gains_, beam_slot_, weights_, element_gains_, basis_, element_cube_;
  std::vector<unsigned char> params_host_;  // form_factorised's gains and norms
  beam_slot slot_host_{};                   // and its one slot table entry
};

}  // namespace semta::dsp
