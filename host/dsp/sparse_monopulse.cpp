#include "dsp/sparse_monopulse.hpp"

#include <algorithm>
#include <cstring>

#include "dsp/buffer_names.hpp"
#include "dsp/waveform.hpp"
#include "dsp/windows.hpp"

namespace semta::dsp {
namespace {

// Complex partial sums one launch may hold: 2^20 (8 MB in fp32) whatever
// the frame length, so a frame with many declared cells takes several launches.
constexpr std::size_t kPartialCapacity = std::size_t{1} << 20;

}  // namespace

std::vector<std::complex<double>> SparseMonopulse::matched_taps(const sim::RadarParameters& radar,
                                                                const ProcessingSetup& setup) {
  const auto h = transmit_pulse(radar);
  const auto w = make_window(setup.range_window, h.size());
  std::vector<std::complex<double>> g(h.size());
  for (std::size_t n = 0; n < h.size(); ++n) g[n] = std::conj(w[n] * h[n]);
  return g;
}

int SparseMonopulse::cells_per_launch(const sim::RadarParameters& radar) {
  const std::size_t per_cell = static_cast<std::size_t>(radar.cpi_per_frame) * static_cast<std::size_t>(radar.n_p);
  return static_cast<int>(std::max<std::size_t>(1, kPartialCapacity / per_cell));
}

BufferList SparseMonopulse::buffers(const sim::RadarParameters& radar, Precision precision) {
  using namespace buffer_names;
  const auto cpis = static_cast<std::size_t>(radar.cpi_per_frame), n_p = static_cast<std::size_t>(radar.n_p),
             n_s = static_cast<std::size_t>(radar.samples_per_pri),
             pad = static_cast<std::size_t>(radar.samples_padded), taps = static_cast<std::size_t>(radar.pulse_samples);
  const auto cells = static_cast<std::size_t>(cells_per_launch(radar));
  const std::size_t cb = complex_bytes(precision), rb = real_bytes(precision);
  return {{kDifferenceBeam, "monopulse", shape_of({cpis, n_p, pad}, "complex"), cpis * n_p * pad * cb},
          {kSumSpectra, "monopulse", shape_of({cpis, n_p, n_s}, "complex"), cpis * n_p * n_s * cb},
          {kMatchedTaps, "monopulse", shape_of({taps}, "complex"), taps * cb, CL_MEM_READ_ONLY},
          {kDopplerWindow, "monopulse", shape_of({n_p}, "real"), n_p * rb, CL_MEM_READ_ONLY},
          {kSparseCells, "monopulse", shape_of({cells}, "uint"), cells * sizeof(std::uint32_t), CL_MEM_READ_ONLY},
          {kSparsePartials, "monopulse", shape_of({cells, cpis, n_p}, "complex"), cells * cpis * n_p * cb},
          {kSparseCross, "monopulse", shape_of({cells}, "real"), cells * rb}};
}

SparseMonopulse::SparseMonopulse(cl::ClContext& ctx, const sim::RadarParameters& radar,
                                 const ProcessingSetup& setup, Precision precision, SlotRegions* slot)
    : ctx_(ctx), n_s_(radar.samples_per_pri), n_s_pad_(radar.samples_padded), n_p_(radar.n_p),
      taps_len_(radar.pulse_samples), max_cells_(cells_per_launch(radar)), precision_(precision) {
  using namespace buffer_names;
  const auto specs = buffers(radar, precision);
  SlotRegions none;
  SlotRegions& given = slot ? *slot : none;
  difference_ = region_or_allocate(given.difference_beam, ctx, specs, kDifferenceBeam);
  sum_spectra_ = region_or_allocate(given.sum_spectra, ctx, specs, kSumSpectra);
  taps_ = allocate(ctx, specs, kMatchedTaps);
  window_ = allocate(ctx, specs, kDopplerWindow);
  cells_ = allocate(ctx, specs, kSparseCells);
  partial_ = allocate(ctx, specs, kSparsePartials);
  cross_ = allocate(ctx, specs, kSparseCross);
  const auto taps = to_device_complex(matched_taps(radar, setup), precision);
  const auto window = to_device_reals(doppler_window(radar, setup), precision);
  if (taps.size() != taps_.bytes() || window.size() != window_.bytes())
    throw Error("sparse monopulse: taps or window size differs from its buffer list");
  taps_.write_bytes(ctx.queue(), taps.data(), taps.size(), 0, true);
  window_.write_bytes(ctx.queue(), window.data(), window.size(), 0, true);
  const std::string opt = precision_option(precision);
  taps_kernel_ = ctx.create_kernel("sparse_monopulse.cl", "difference_range_taps", opt);
  cross_kernel_ = ctx.create_kernel("sparse_monopulse.cl", "doppler_cross", opt);
}

cl_uint SparseMonopulse::difference_offset(int cpi) const {
  return static_cast<cl_uint>(static_cast<std::size_t>(cpi) * n_p_ * n_s_pad_);
}

void SparseMonopulse::cross_at(std::vector<DetectedCell>& cells, int first_cpi, int cpis, double scale,
                               cl::DeviceTimer* timer) {
  auto q = ctx_.queue();
  for (std::size_t begin = 0; begin < cells.size(); begin += static_cast<std::size_t>(max_cells_)) {
    const int count = static_cast<int>(std::min<std::size_t>(static_cast<std::size_t>(max_cells_), cells.size() - begin));
    indices_.resize(static_cast<std::size_t>(count));
    for (int i = 0; i < count; ++i) indices_[static_cast<std::size_t>(i)] = cells[begin + static_cast<std::size_t>(i)].cell;
    cells_.write_bytes(q, indices_.data(), indices_.size() * sizeof(std::uint32_t), 0, false);
    cl::set_args(taps_kernel_.get(), difference_, taps_, window_, cells_, partial_, n_s_, n_s_pad_, n_p_, taps_len_,
                 count, first_cpi, cpis);
    const auto taps_local = ctx_.launch_tuning().local(cl::TunedKernel::difference_range_taps);
    cl::launch(q, taps_kernel_.get(), {static_cast<std::size_t>(n_p_), static_cast<std::size_t>(count) * cpis, 1}, 2,
               &taps_local, timer);
    cl::set_args(cross_kernel_.get(), partial_, sum_spectra_, cells_, cross_, n_s_, n_p_, count, first_cpi, cpis);
    cl::launch_1d(q, cross_kernel_.get(), static_cast<std::size_t>(count),
                  ctx_.launch_tuning().local(cl::TunedKernel::doppler_cross), timer);
    const std::size_t rb = real_bytes(precision_);
    std::vector<unsigned char> bytes(static_cast<std::size_t>(count) * rb);
    cross_.read_bytes(q, bytes.data(), bytes.size(), 0);
    for (int i = 0; i < count; ++i) {
      double v;
      if (precision_ == Precision::fp64) std::memcpy(&v, bytes.data() + i * rb, 8);
      else {
        float f;
        std::memcpy(&f, bytes.data() + i * rb, 4);
        v = f;
      }
      cells[begin + static_cast<std::size_t>(i)].cross = v * scale;
    }
  }
}

}  // namespace semta::dsp
