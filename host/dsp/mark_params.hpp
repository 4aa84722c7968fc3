#pragma once
// How a detection of CPI `cpi` of an N-CPI frame is written into the hit
// mask: `mark_params` of kernels/chain_abi.h, the one struct the host fills
// and the kernels read (kernels/detection_mark.h).
#include "chain_abi.h"
#include "sim/radar_parameters.hpp"

namespace semta::dsp {

using MarkParams = mark_params;

inline MarkParams mark_params_for(const sim::RadarParameters& r, int cpi, int cpis, bool compensate) {
  MarkParams m;
  m.cpi = cpi;
  m.cpis = cpis;
  m.compensate = compensate ? 1 : 0;
  m.bins_per_mps_cpi = static_cast<cl_float>(r.cpi_s / r.range_bin_m);
  m.velocity_bin = static_cast<cl_float>(r.velocity_bin_mps);
  return m;
}

}  // namespace semta::dsp
