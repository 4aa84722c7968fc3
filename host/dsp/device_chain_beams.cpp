// DeviceChain at the stage boundary a recording crosses (io/sigmf_*): the
// beams of slot 0's CPI read back for a recorder, or uploaded from a
// recording in place of the echo synthesis and beamforming (semta process).
#include <cstring>

#include "cl/cl_error.hpp"
#include "core/errors.hpp"
#include "dsp/device_chain.hpp"

namespace semta::dsp {

std::size_t DeviceChain::beam_bytes() const {
  const auto& r = config_.radar;
  return static_cast<std::size_t>(r.n_p) * static_cast<std::size_t>(r.channels) *
         static_cast<std::size_t>(r.samples_per_pri) * complex_bytes(config_.precision);
}

// The beams of the current CPI, [pulse][channel][n_s]. The sum beam (and the
// difference beam of the full path) sit in s.cube with rows padded to
// n_fft; the sparse path keeps the difference beam in the sparse monopulse's
// per-CPI place, rows padded to samples_padded (dsp/sparse_monopulse.hpp).
std::vector<unsigned char> DeviceChain::read_beams() const {
  const ChainSlot& s = slot_at(0);
  const auto& r = config_.radar;
  const std::size_t cb = complex_bytes(config_.precision), n_s = static_cast<std::size_t>(r.samples_per_pri) * cb,
                    n_fft = static_cast<std::size_t>(r.n_fft) * cb, n_p = static_cast<std::size_t>(r.n_p),
                    channels = static_cast<std::size_t>(r.channels);
  const std::size_t cube_channels = static_cast<std::size_t>(cube_radar(config_).channels);
  std::vector<unsigned char> padded(n_p * cube_channels * n_fft), out(n_p * channels * n_s);
  s.cube.read_bytes(ctx_.queue(), padded.data(), padded.size(), 0);
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t ch = 0; ch < cube_channels; ++ch)
      std::memcpy(out.data() + (p * channels + ch) * n_s, padded.data() + (p * cube_channels + ch) * n_fft, n_s);
  if (s.sparse) {
    const std::size_t pad = static_cast<std::size_t>(r.samples_padded) * cb;
    std::vector<unsigned char> diff(n_p * pad);
    s.sparse->difference_beam().read_bytes(ctx_.queue(), diff.data(), diff.size(),
                                          static_cast<std::size_t>(s.sparse->difference_offset(s.cpis_done)) * cb);
    for (std::size_t p = 0; p < n_p; ++p) std::memcpy(out.data() + (p * channels + 1) * n_s, diff.data() + p * pad, n_s);
  }
  return out;
}

void DeviceChain::upload_beams(std::span<const unsigned char> beams) {
  const auto& r = config_.radar;
  if (beams.size() != beam_bytes())
    throw Error("upload_beams: " + std::to_string(beams.size()) + " bytes for a CPI of " + std::to_string(beam_bytes()));
  ChainSlot& s = slot_at(0);
  check_sparse_slot(s);
  const std::size_t cb = complex_bytes(config_.precision), n_s = static_cast<std::size_t>(r.samples_per_pri) * cb,
                    n_fft = static_cast<std::size_t>(r.n_fft) * cb, n_p = static_cast<std::size_t>(r.n_p),
                    channels = static_cast<std::size_t>(r.channels);
  const std::size_t cube_channels = static_cast<std::size_t>(cube_radar(config_).channels);
  auto& copy = staging_[static_cast<std::size_t>(staging_next_)];
  staging_next_ ^= 1;
  // The writes from this copy two CPIs ago must be done before it is refilled.
  for (const auto* done : {&copy.written, &copy.difference_written})
    if (*done) {
      const cl_event e = done->get();
      cl::check(clWaitForEvents(1, &e), "clWaitForEvents");
    }
  if (copy.host.empty()) copy.host.assign(n_p * cube_channels * n_fft, 0);  // the padding stays +0.0, as beamform.cl leaves it
  for (std::size_t p = 0; p < n_p; ++p)
    for (std::size_t ch = 0; ch < cube_channels; ++ch)
      std::memcpy(copy.host.data() + (p * cube_channels + ch) * n_fft, beams.data() + (p * channels + ch) * n_s, n_s);
  cl_event written = nullptr;
  cl::check(clEnqueueWriteBuffer(ctx_.queue(), s.cube.get(), CL_FALSE, 0, copy.host.size(), copy.host.data(), 0,
                                 nullptr, &written),
            "clEnqueueWriteBuffer");
  copy.written = cl::EventHandle(written);
  if (s.sparse) {  // the sparse path's difference beam: its per-CPI place, rows padded to samples_padded
    const std::size_t pad = static_cast<std::size_t>(r.samples_padded) * cb;
    if (copy.difference.empty()) copy.difference.assign(n_p * pad, 0);
    for (std::size_t p = 0; p < n_p; ++p)
      std::memcpy(copy.difference.data() + p * pad, beams.data() + (p * channels + 1) * n_s, n_s);
    cl_event diff_written = nullptr;
    cl::check(clEnqueueWriteBuffer(ctx_.queue(), s.sparse->difference_beam().get(), CL_FALSE,
                                   static_cast<std::size_t>(s.sparse->difference_offset(s.cpis_done)) * cb,
                                   copy.difference.size(), copy.difference.data(), 0, nullptr, &diff_written),
              "clEnqueueWriteBuffer");
    copy.difference_written = cl::EventHandle(diff_written);
  }
  cl::check(clFlush(ctx_.queue()), "clFlush");
}

}  // namespace semta::dsp
