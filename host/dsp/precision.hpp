#pragma once
// Host side of the kernels' precision: the -D option that selects it and
// conversions of host (double) data to the device's real type.
#include <complex>
#include <cstring>
#include <span>
#include <string>
#include <vector>

#include "cl/buffer.hpp"
#include "cl/device.hpp"
#include "core/errors.hpp"
#include "core/signal_choices.hpp"

namespace semta::dsp {

// The kernels' real type (core/signal_choices.hpp; the scene's [simulation] precision).
using Precision = ::semta::Precision;

inline std::size_t real_bytes(Precision p) { return p == Precision::fp64 ? 8 : 4; }
inline std::size_t complex_bytes(Precision p) { return 2 * real_bytes(p); }
inline std::string precision_option(Precision p) { return p == Precision::fp64 ? "-DSEMTA_DOUBLE=1" : ""; }

// Throws when fp64 is asked of a device without it.
inline void require_precision(Precision p, const cl::DeviceInfo& d) {
  if (p == Precision::fp64 && !d.fp64)
    throw InputError("[simulation] precision = \"double\": device " + d.name + " has no fp64 (cl_khr_fp64)");
}

// Host values as the bytes of the device's real type.
inline std::vector<unsigned char> to_device_reals(std::span<const double> v, Precision p) {
  std::vector<unsigned char> out(v.size() * real_bytes(p));
  if (p == Precision::fp64) {
    if (!v.empty()) std::memcpy(out.data(), v.data(), v.size_bytes());
  } else {
    for (std::size_t i = 0; i < v.size(); ++i) {
      const float f = static_cast<float>(v[i]);
      std::memcpy(out.data() + 4 * i, &f, 4);
    }
  }
  return out;
}

inline std::vector<unsigned char> to_device_complex(std::span<const std::complex<double>> v, Precision p) {
  std::vector<double> flat(2 * v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    flat[2 * i] = v[i].real();
    flat[2 * i + 1] = v[i].imag();
  }
  return to_device_reals(flat, p);
}

// Reads a device buffer of reals (either precision) as double.
inline std::vector<double> read_reals(cl_command_queue q, const cl::DeviceBuffer& b, Precision p) {
  std::vector<double> out(b.bytes() / real_bytes(p));
  if (p == Precision::fp64) {
    b.read_bytes(q, out.data(), out.size() * 8, 0);
  } else {
    std::vector<float> f(out.size());
    b.read_bytes(q, f.data(), f.size() * 4, 0);
    for (std::size_t i = 0; i < f.size(); ++i) out[i] = f[i];
  }
  return out;
}

inline std::vector<std::complex<double>> read_complex(cl_command_queue q, const cl::DeviceBuffer& b, Precision p) {
  const auto flat = read_reals(q, b, p);
  std::vector<std::complex<double>> out(flat.size() / 2);
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = {flat[2 * i], flat[2 * i + 1]};
  return out;
}

}  // namespace semta::dsp
