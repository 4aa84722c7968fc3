#include "dsp/echo_synthesizer.hpp"

#include <cmath>
#include <cstring>

#include "core/constants.hpp"
#include "core/errors.hpp"
#include "dsp/buffer_names.hpp"

namespace semta::dsp {
namespace {

std::size_t align64(std::size_t n) { return (n + 63) / 64 * 64; }

template <typename T>
void put(unsigned char* out, std::size_t offset, std::size_t i, T v) {
  std::memcpy(out + offset + i * sizeof(T), &v, sizeof(T));
}

}  // namespace

EchoSynthesizer::Layout EchoSynthesizer::layout(int tables, int n_p, int scatterers, Precision precision) {
  const std::size_t m = static_cast<std::size_t>(tables) * n_p * scatterers;
  const std::size_t rb = real_bytes(precision);
  Layout l{};
  std::size_t at = 0;
  auto seg = [&](std::size_t bytes) {
    const std::size_t o = at;
    at = align64(at + bytes);
    return o;
  };
  l.first = seg(m * 4);
  l.end = seg(m * 4);
  l.window = seg(static_cast<std::size_t>(tables) * n_p * 8);
  l.amp = seg(m * rb);
  l.psi0 = seg(m * rb);
  l.hi = seg(m * rb);
  l.lo = seg(m * rb);
  l.wre = seg(m * rb);
  l.wim = seg(m * rb);
  l.total = at;
  return l;
}

std::size_t EchoSynthesizer::table_bytes(int tables, int n_p, int scatterers, Precision precision) {
  return layout(tables, n_p, scatterers, precision).total;
}

BufferList EchoSynthesizer::buffers(const sim::RadarParameters& radar, int tables, int scatterers, Precision precision) {
  using namespace buffer_names;
  const auto t = static_cast<std::size_t>(tables), n_p = static_cast<std::size_t>(radar.n_p),
             pad = static_cast<std::size_t>(radar.samples_padded), k = static_cast<std::size_t>(scatterers);
  const std::size_t table = table_bytes(tables, radar.n_p, scatterers, precision), cb = complex_bytes(precision);
  BufferList b;
  for (int slot = 0; slot < 2; ++slot)
    b.push_back({kScattererTable, "echo synthesis",
                 shape_of({t, n_p, k}, "entries (upload slot " + std::to_string(slot + 1) + " of 2)"), table,
                 CL_MEM_READ_ONLY});
  b.push_back({kChirpTable, "echo synthesis", shape_of({pad}, "complex"), pad * cb, CL_MEM_READ_ONLY});
  b.push_back({kSignal, "echo synthesis", shape_of({t, n_p, pad}, "complex"), t * n_p * pad * cb});
  b.push_back(one_slot_table_spec("echo synthesis"));
  return b;
}

EchoSynthesizer::EchoSynthesizer(cl::ClContext& ctx, const sim::RadarParameters& radar, int tables, int scatterers,
                                 Precision precision, SlotRegions* slot)
    : ctx_(ctx), n_s_(radar.samples_per_pri), n_s_pad_(radar.samples_padded), n_p_(radar.n_p), tables_(tables),
      scatterers_(scatterers), precision_(precision), layout_(layout(tables, radar.n_p, scatterers, precision)) {
  require_precision(precision, ctx.device());
  using namespace buffer_names;
  const auto specs = buffers(radar, tables, scatterers, precision);
  for (std::size_t i = 0; i < slots_.size(); ++i) {
    slots_[i].buffer = allocate(ctx, specs, kScattererTable, static_cast<int>(i));
    slots_[i].staging.assign(layout_.total, 0);
  }
  chirp_ = allocate(ctx, specs, kChirpTable);
  SlotRegions none;
  signal_ = region_or_allocate((slot ? *slot : none).signal, ctx, specs, kSignal);
  auto chirp_values = sim::chirp_table(radar);
  chirp_values.resize(static_cast<std::size_t>(n_s_pad_), 0.0);  // the padding samples are never in a window
  const auto chirp = to_device_complex(chirp_values, precision);
  chirp_.write_bytes(ctx.queue(), chirp.data(), chirp.size(), 0, true);
  one_slot_ = make_one_slot_table(ctx, specs);
  slots_kernel_ = ctx.create_kernel("echo_synthesis.cl", "synthesize_echo_slots",
                                    precision_option(precision) + " -DBLOCKS=" + std::to_string(kBlocksPerItem));
}

void EchoSynthesizer::pack(const sim::EchoTable& t, unsigned char* out) const {
  const std::size_t m = t.first.size();
  if (m > 0) {  // memcpy from an empty vector's null data() is undefined even for 0 bytes
    std::memcpy(out + layout_.first, t.first.data(), m * 4);
    std::memcpy(out + layout_.end, t.end.data(), m * 4);
  }
  if (!t.window.empty()) std::memcpy(out + layout_.window, t.window.data(), t.window.size() * 4);
  for (std::size_t i = 0; i < m; ++i) {
    // dpsi = hi + lo with hi holding 12 significant bits so hi * k is exact
    // in fp32 (the kernel's Cody-Waite split); fp64 needs no split.
    const double step = t.dpsi_cycles[i];
    double hi = step, lo = 0;
    if (precision_ == Precision::single) {
      int exponent = 0;
      const double mantissa = std::frexp(step, &exponent);
      hi = std::ldexp(std::trunc(std::ldexp(mantissa, 12)), exponent - 12);
      lo = step - hi;
    }
    // Block-to-block rotation of the kernel's recurrence, in double.
    const double block_turn = kTwoPi * static_cast<double>(SEMTA_LANES) * step;
    const double values[6] = {t.amplitude[i], t.psi0_cycles[i], hi, lo, std::cos(block_turn), std::sin(block_turn)};
    const std::size_t offsets[6] = {layout_.amp, layout_.psi0, layout_.hi, layout_.lo, layout_.wre, layout_.wim};
    for (int k = 0; k < 6; ++k) {
      if (precision_ == Precision::fp64) put<double>(out, offsets[k], i, values[k]);
      else put<float>(out, offsets[k], i, static_cast<float>(values[k]));
    }
  }
}

void EchoSynthesizer::check_shape(const sim::EchoTable& t) const {
  if (t.tables != tables_ || t.pulses != n_p_ || t.scatterers != scatterers_)
    throw Error("echo table of " + std::to_string(t.tables) + " x " + std::to_string(t.pulses) + " x " +
                std::to_string(t.scatterers) + " does not match the synthesiser (" + std::to_string(tables_) + " x " +
                std::to_string(n_p_) + " x " + std::to_string(scatterers_) + ")");
}

void EchoSynthesizer::pack_into(const sim::EchoTable& t, unsigned char* out) const {
  check_shape(t);
  pack(t, out);
}

void EchoSynthesizer::synthesize_slots(const SlotStrided& tables, const SlotStrided& signal,
                                       const cl::DeviceBuffer& slots, std::size_t entries, cl::DeviceTimer* timer) {
  const auto off = [](std::size_t v) { return static_cast<cl_uint>(v); };
  cl::set_args(slots_kernel_.get(), *tables.buffer, static_cast<cl_ulong>(tables.stride), off(layout_.first),
               off(layout_.end), off(layout_.window), off(layout_.amp), off(layout_.psi0), off(layout_.hi),
               off(layout_.lo), off(layout_.wre), off(layout_.wim), chirp_, *signal.buffer,
               stride_elements(signal.stride, real_bytes(precision_)), n_s_pad_, n_p_, scatterers_, tables_, slots);
  const std::size_t per_item = SEMTA_LANES * kBlocksPerItem;
  const auto local = ctx_.launch_tuning().local(cl::TunedKernel::synthesize_echo);
  cl::launch(ctx_.queue(), slots_kernel_.get(),
             {(static_cast<std::size_t>(n_s_pad_) + per_item - 1) / per_item, static_cast<std::size_t>(n_p_),
              static_cast<std::size_t>(tables_) * entries},
             3, &local, timer);
}

void EchoSynthesizer::synthesize(const sim::EchoTable& t, cl::DeviceTimer* timer) {
  check_shape(t);
  Slot& slot = slots_[static_cast<std::size_t>(next_slot_)];
  next_slot_ ^= 1;
  if (slot.written) {  // the upload from two CPIs ago must be done before its staging is refilled
    cl_event ev = slot.written.get();
    cl::check(clWaitForEvents(1, &ev), "clWaitForEvents", "synthesize_echo table upload");
  }
  pack(t, slot.staging.data());
  auto q = ctx_.queue();
  cl_event written = nullptr;
  cl::check(clEnqueueWriteBuffer(q, slot.buffer.get(), CL_FALSE, 0, layout_.total, slot.staging.data(), 0, nullptr,
                                 &written),
            "clEnqueueWriteBuffer", "synthesize_echo table upload");
  slot.written = cl::EventHandle(written);
  synthesize_slots({&slot.buffer, 0}, {&signal_, 0}, one_slot_, 1, timer);
}

}  // namespace semta::dsp
