// The batched launches of a DeviceChain of B slots (dsp/device_chain.hpp)
// against a single run's launch: for B = 1..4 slots, listed in the slot table
// out of order and with a slot left out, each slot's region must hold
// exactly the bytes the one-cube launch (the same kernel over one slot at
// stride 0, the stage's one-cube entry point) writes into buffers of its own from
// the same inputs (bit equality, not a tolerance: a batched trial must
// reproduce its unbatched result), the regions of the slots left out and the
// padding between regions must be untouched (canaries: every byte of the
// batch buffers starts random), and the values must match the fp64 C++
// formula of the stage within the stated float rounding bounds.
#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <random>
#include <tuple>
#include <vector>

#include "chain_abi.h"
#include "cl/tuning/launch_tuning.hpp"
#include "dsp/beamformer.hpp"
#include "dsp/cfar_detector.hpp"
#include "dsp/echo_synthesizer.hpp"
#include "dsp/range_doppler_processor.hpp"
#include "dsp/reference/cfar_reference.hpp"
#include "dsp/reference/echo_reference.hpp"
#include "dsp/threshold_detector.hpp"
#include "dsp/slot_table.hpp"
#include "scenario/loader.hpp"
#include "sim/echo_table.hpp"
#include "sim/geometry.hpp"
#include "sim/radar_parameters.hpp"
#include "support/device.hpp"
#include "engine/plan.hpp"

namespace {
using namespace semta;
using Bytes = std::vector<unsigned char>;

// Finite reals in [-1, 1] as device bytes: the canaries and inputs.
Bytes random_reals(std::size_t count, dsp::Precision p, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::vector<double> v(count);
  for (auto& x : v) x = u(rng);
  return dsp::to_device_reals(v, p);
}

double real_at(const Bytes& b, std::size_t offset_bytes, std::size_t i, dsp::Precision p) {
  if (p == dsp::Precision::fp64) {
    double d;
    std::memcpy(&d, b.data() + offset_bytes + 8 * i, 8);
    return d;
  }
  float f;
  std::memcpy(&f, b.data() + offset_bytes + 4 * i, 4);
  return f;
}

Bytes read_all(cl::ClContext& ctx, const cl::DeviceBuffer& b) {
  Bytes out(b.bytes());
  b.read_bytes(ctx.queue(), out.data(), out.size(), 0);
  return out;
}

cl::DeviceBuffer upload(cl::ClContext& ctx, const Bytes& bytes, const std::string& label) {
  cl::DeviceBuffer b(ctx, bytes.size(), label);
  b.write_bytes(ctx.queue(), bytes.data(), bytes.size(), 0, true);
  return b;
}

Bytes slice(const Bytes& b, std::size_t offset, std::size_t n) {
  return Bytes(b.begin() + static_cast<std::ptrdiff_t>(offset), b.begin() + static_cast<std::ptrdiff_t>(offset + n));
}

std::size_t round_up(std::size_t n, std::size_t a) { return (n + a - 1) / a * a; }

// The slot table of a batch of B: slots in descending order, slot 1 left
// out when there are three or more, each slot's integration and
// accumulation varied with its index.
std::vector<slot_entry> entries_for(int slots, std::size_t cells, int cpis) {
  std::vector<slot_entry> e;
  for (int s = slots - 1; s >= 0; --s) {
    if (slots >= 3 && s == 1) continue;
    slot_entry x;
    x.slot = static_cast<cl_uint>(s);
    const bool incoherent = s % 2 == 1 || s == 2;
    x.flags = (incoherent ? SEMTA_SLOT_INCOHERENT : 0u) | (incoherent && s != 2 ? SEMTA_SLOT_ACCUMULATE : 0u);
    x.offset = static_cast<cl_uint>(static_cast<std::size_t>(s % cpis) * cells);
    e.push_back(x);
  }
  return e;
}

// Every batched launch reads its one-trial counterpart's tuned work-group
// size (cl/tuning/launch_tuning.hpp), so each test runs at the default sizes
// (.../Default) and again with every tuned kernel at 4 (.../TunedAt4): the
// grids are not multiples of 4, so the batched kernels' guards of the excess
// work-items are exercised too. (KernelLaunchTuning shows the one-trial
// launches give the same bits at every size.) TunedSizes restores the
// context's sizes when it goes.
class TunedSizes {
 public:
  TunedSizes(cl::ClContext& ctx, bool tuned) : ctx_(ctx), before_(ctx.launch_tuning()) {
    if (!tuned) return;
    cl::LaunchTuning all_four(ctx.device().is_cpu());
    for (const auto& k : cl::tuned_kernels()) all_four.set_group_size(k.kernel, 4);
    ctx.set_launch_tuning(all_four);
  }
  ~TunedSizes() { ctx_.set_launch_tuning(before_); }
  TunedSizes(const TunedSizes&) = delete;
  TunedSizes& operator=(const TunedSizes&) = delete;

 private:
  cl::ClContext& ctx_;
  cl::LaunchTuning before_;
};

class KernelBatchStages : public ::testing::TestWithParam<bool> {
 protected:
  cl::ClContext& ctx = test::device_context();
  const TunedSizes sizes{ctx, GetParam()};
  const scenario::Scene scene = scenario::load_default_scene({});
  const std::size_t align = std::max<std::size_t>(cl::DeviceBuffer::region_alignment(ctx), 64);
};

// power_cross_slots against power_cross per slot, both precisions, with a
// full difference channel (cross planes) and with the sparse path's one
// channel and kept sum beams.
TEST_P(KernelBatchStages, PowerCrossOfEverySlotIsItsOwnLaunchBitForBit) {
  const auto full = sim::derive_radar(scene);
  for (const dsp::Precision p : {dsp::Precision::single, dsp::Precision::fp64}) {
    if (p == dsp::Precision::fp64 && !ctx.device().fp64) continue;
    for (const bool sparse : {false, true}) {
      auto radar = full;
      if (sparse) radar.channels = 1;
      const std::size_t rb = dsp::real_bytes(p), cb = dsp::complex_bytes(p), cells = radar.cells();
      const std::size_t cube = static_cast<std::size_t>(radar.n_p) * radar.channels * radar.n_fft * cb;
      const std::size_t plane_bytes = cells * rb, plane = round_up(plane_bytes, align);
      const int cpis = radar.cpi_per_frame;
      const std::size_t sum_bytes = static_cast<std::size_t>(cpis) * cells * cb;
      dsp::RangeDopplerProcessor alone(ctx, radar, engine::processing_setup(scene.radar), cl::fft::FftBackend::fftw, p, 1);
      for (int slots = 1; slots <= 4; ++slots) {
        SCOPED_TRACE(std::string(p == dsp::Precision::fp64 ? "fp64" : "fp32") + (sparse ? ", sparse" : ", full") +
                     ", B = " + std::to_string(slots));
        const auto B = static_cast<std::size_t>(slots);
        const std::size_t cube_stride = round_up(cube, align), out_stride = 2 * plane, status_stride = align,
                          sum_stride = round_up(sum_bytes, align);
        const Bytes cube_in = random_reals(B * cube_stride / rb, p, 1),
                    power_in = random_reals(B * out_stride / rb, p, 2), cross_in = random_reals(B * out_stride / rb, p, 3),
                    sum_in = random_reals(B * sum_stride / rb, p, 4);
        Bytes status_in(B * status_stride, 0);
        auto cube_all = upload(ctx, cube_in, "cube batch"), power_all = upload(ctx, power_in, "power batch"),
             cross_all = upload(ctx, cross_in, "cross batch"), status_all = upload(ctx, status_in, "status batch"),
             sum_all = upload(ctx, sum_in, "sum batch");
        dsp::RangeDopplerProcessor batch(ctx, radar, engine::processing_setup(scene.radar), cl::fft::FftBackend::fftw, p, slots, cube_stride);
        dsp::SlotTable table(ctx, static_cast<std::size_t>(slots) * sizeof(slot_entry), "slot table");
        const auto entries = entries_for(slots, cells, cpis);
        dsp::PowerCrossSlots b;
        b.cube = {&cube_all, cube_stride};
        b.power = {&power_all, out_stride};
        if (!sparse) b.cross = {&cross_all, out_stride};
        b.status = {&status_all, status_stride};
        if (sparse) b.sum_spectra = {&sum_all, sum_stride};
        b.binary_plane = 0;
        b.incoherent_plane = plane;
        batch.power_cross_slots(b, table.upload(entries), entries.size());
        Bytes power_out = read_all(ctx, power_all), cross_out = read_all(ctx, cross_all),
              status_out = read_all(ctx, status_all), sum_out = read_all(ctx, sum_all);
        // What each listed slot gets from its own launch on copies of its inputs; the
        // expected batch buffers start as the inputs and take those bytes.
        Bytes power_want = power_in, cross_want = cross_in, status_want = status_in, sum_want = sum_in;
        for (const auto& e : entries) {
          const std::size_t s = e.slot;
          const bool incoherent = (e.flags & SEMTA_SLOT_INCOHERENT) != 0;
          const std::size_t at = s * out_stride + (incoherent ? plane : 0);
          auto c1 = upload(ctx, slice(cube_in, s * cube_stride, cube), "cube");
          auto p1 = upload(ctx, slice(power_in, at, plane_bytes), "power");
          auto x1 = upload(ctx, slice(cross_in, at, plane_bytes), "cross");
          auto st1 = upload(ctx, slice(status_in, s * status_stride, 4), "status");
          auto k1 = upload(ctx, slice(sum_in, s * sum_stride, sum_bytes), "sum");
          alone.power_cross(c1, p1, sparse ? nullptr : &x1, st1, (e.flags & SEMTA_SLOT_ACCUMULATE) != 0, nullptr,
                            sparse ? &k1 : nullptr, e.offset);
          const Bytes p_alone = read_all(ctx, p1), x_alone = read_all(ctx, x1), k_alone = read_all(ctx, k1);
          std::memcpy(power_want.data() + at, p_alone.data(), plane_bytes);
          std::memcpy(cross_want.data() + at, x_alone.data(), plane_bytes);
          std::memcpy(sum_want.data() + s * sum_stride, k_alone.data(), sum_bytes);
          std::memcpy(status_want.data() + s * status_stride, read_all(ctx, st1).data(), 4);
          // The fp64 formula on the same inputs: |S|^2 and Re(D conj(S)) of
          // the fftshifted row, one rounding per product and sum in the
          // device type (bound: 4 ulp of |S|^2 + |D||S|, plus the prior sum's
          // ulp when accumulating).
          const double eps = p == dsp::Precision::fp64 ? 0x1p-52 : 0x1p-23;
          double worst = 0;
          for (std::size_t dd = 0; dd < static_cast<std::size_t>(radar.n_p); dd += 7)
            for (std::size_t r = 0; r < static_cast<std::size_t>(radar.samples_per_pri); r += 5) {
              const std::size_t d = (dd + radar.n_p - radar.n_p / 2) % radar.n_p;
              const std::size_t base = d * radar.channels * radar.n_fft + r;
              const double sx = real_at(cube_in, s * cube_stride, 2 * base, p),
                           sy = real_at(cube_in, s * cube_stride, 2 * base + 1, p);
              const std::size_t o = dd * radar.samples_per_pri + r;
              const double prior = (e.flags & SEMTA_SLOT_ACCUMULATE) ? real_at(power_in, at, o, p) : 0.0;
              const double want = prior + sx * sx + sy * sy;
              const double got = real_at(power_out, at, o, p);
              const double bound = 4 * eps * (sx * sx + sy * sy + std::abs(prior));
              worst = std::max(worst, std::abs(got - want) / bound);
              if (!sparse) {
                const double dx = real_at(cube_in, s * cube_stride, 2 * (base + radar.n_fft), p),
                             dy = real_at(cube_in, s * cube_stride, 2 * (base + radar.n_fft) + 1, p);
                const double xprior = (e.flags & SEMTA_SLOT_ACCUMULATE) ? real_at(cross_in, at, o, p) : 0.0;
                const double xwant = xprior + dx * sx + dy * sy;
                const double xbound = 4 * eps * (std::hypot(dx, dy) * std::hypot(sx, sy) + std::abs(xprior));
                worst = std::max(worst, std::abs(real_at(cross_out, at, o, p) - xwant) / xbound);
              }
            }
          EXPECT_LE(worst, 1.0) << "slot " << s << ": worst error over its bound";
        }
        EXPECT_TRUE(power_out == power_want) << "power planes differ from the per-slot launches (or a canary moved)";
        EXPECT_TRUE(cross_out == cross_want) << "cross planes differ from the per-slot launches (or a canary moved)";
        EXPECT_TRUE(sum_out == sum_want) << "kept sum beams differ from the per-slot launches (or a canary moved)";
        EXPECT_TRUE(status_out == status_want) << "status words differ";
      }
    }
  }
}

// Per-slot detection inputs: exponential noise of mean 1 (the square-law
// power of unit noise) with a few strong cells, different in every slot, and
// hit masks holding earlier CPIs' bits.
struct DetectionInputs {
  int n_p = 64, n_s = 2000, gate_first = 67, gate_last = 1867;
  std::size_t cells() const { return static_cast<std::size_t>(n_p) * n_s; }
  std::vector<float> power(int slot) const {
    std::mt19937_64 rng(100 + slot);
    std::exponential_distribution<double> noise(1.0);
    std::vector<float> cube(cells());
    for (auto& v : cube) v = static_cast<float>(noise(rng));
    for (auto [d, r, gain] : {std::tuple{10 + slot, 500, 1e3}, std::tuple{63, 501 + 40 * slot, 1e12},
                              std::tuple{0, 1866, 30.0}, std::tuple{32, 70 + slot, 1e6}})
      cube[static_cast<std::size_t>(d) * n_s + r] = static_cast<float>(gain);
    return cube;
  }
  // CPI 1 of 4 with range-migration extension, so that marks span several bins.
  dsp::MarkParams mark() const {
    dsp::MarkParams m;
    m.cpi = 1;
    m.cpis = 4;
    m.compensate = 1;
    m.bins_per_mps_cpi = 0.37f;
    m.velocity_bin = 1.5f;
    return m;
  }
};

// The batch's strided buffers of one kind, every byte starting random
// (canaries), and the per-slot copies the one-slot launch gets.
struct Strided {
  std::size_t bytes = 0, stride = 0;
  Bytes initial;
  cl::DeviceBuffer all;
  Strided(cl::ClContext& ctx, std::size_t bytes_per_slot, int slots, std::size_t align, unsigned seed)
      : bytes(bytes_per_slot), stride(round_up(bytes_per_slot, align)) {
    initial = random_reals(stride * static_cast<std::size_t>(slots) / 4, dsp::Precision::single, seed);
    all = upload(ctx, initial, "batch buffer");
  }
  void set(cl::ClContext& ctx, int slot, const void* data) {
    std::memcpy(initial.data() + static_cast<std::size_t>(slot) * stride, data, bytes);
    all.write_bytes(ctx.queue(), data, bytes, static_cast<std::size_t>(slot) * stride, true);
  }
  dsp::SlotStrided strided() const { return {&all, stride}; }
  Bytes of(int slot) const { return slice(initial, static_cast<std::size_t>(slot) * stride, bytes); }
};

std::vector<std::uint32_t> earlier_bits(std::size_t cells, int slot) {
  std::mt19937 rng(200 + slot);
  std::vector<std::uint32_t> m(cells);
  for (auto& v : m) v = (rng() % 50 == 0) ? 1u : 0u;  // CPI 0's bit on a few cells
  return m;
}

TEST_P(KernelBatchStages, CfarOfEverySlotIsItsOwnLaunchBitForBit) {
  if (!ctx.device().fp64) GTEST_SKIP() << "CFAR needs fp64";
  const DetectionInputs in;
  const dsp::CfarWindow window{2, 8, 2, 4};
  const dsp::CfarConfig config{window, 1e-4, in.n_s, in.n_p, in.gate_first, in.gate_last, 4};
  const std::size_t cells = in.cells(), prefix_bytes = static_cast<std::size_t>(in.n_p) * (in.n_s + 1) * 8;
  for (int slots = 1; slots <= 4; ++slots) {
    SCOPED_TRACE("B = " + std::to_string(slots));
    Strided power(ctx, cells * 4, slots, align, 11), prefix(ctx, prefix_bytes, slots, align, 12),
        noise(ctx, cells * 4, slots, align, 13), mask(ctx, cells * 4, slots, align, 14), status(ctx, 4, slots, align, 15);
    for (int s = 0; s < slots; ++s) {
      power.set(ctx, s, in.power(s).data());
      mask.set(ctx, s, earlier_bits(cells, s).data());
      const std::uint32_t zero = 0;
      status.set(ctx, s, &zero);
    }
    // The batch's launcher keeps its own buffers in regions it never binds.
    cl::DeviceBuffer spare_prefix(ctx, prefix_bytes, "spare"), spare_noise(ctx, cells * 4, "spare");
    dsp::SlotRegions spare;
    spare.cfar_prefix = std::move(spare_prefix);
    spare.cfar_noise = std::move(spare_noise);
    dsp::CfarDetector batch(ctx, config, dsp::Precision::single, &spare);
    dsp::SlotTable table(ctx, static_cast<std::size_t>(slots) * sizeof(slot_entry), "slot table");
    const auto entries = entries_for(slots, cells, 1);
    batch.detect_slots({power.strided(), prefix.strided(), noise.strided(), mask.strided(), status.strided()},
                       table.upload(entries), entries.size(), in.mark(), false);
    Bytes prefix_want = prefix.initial, noise_want = noise.initial, mask_want = mask.initial,
          status_want = status.initial;
    for (const auto& e : entries) {
      const int s = static_cast<int>(e.slot);
      // Alone: the slot's inputs in buffers of its own (its row sums in a buffer we can read back).
      cl::DeviceBuffer p1 = upload(ctx, power.of(s), "power"), m1 = upload(ctx, mask.of(s), "mask"),
                       st1 = upload(ctx, status.of(s), "status"), pre = upload(ctx, prefix.of(s), "prefix");
      dsp::SlotRegions own;
      own.cfar_prefix = cl::DeviceBuffer::region(pre, 0, prefix_bytes, "prefix region");
      own.cfar_noise = upload(ctx, noise.of(s), "noise");
      dsp::CfarDetector alone(ctx, config, dsp::Precision::single, &own);
      alone.detect(p1, m1, st1, in.mark(), false);
      const std::size_t at = static_cast<std::size_t>(s);
      std::memcpy(prefix_want.data() + at * prefix.stride, read_all(ctx, pre).data(), prefix_bytes);
      const Bytes noise_alone = read_all(ctx, alone.noise_estimate()), mask_alone = read_all(ctx, m1);
      std::memcpy(noise_want.data() + at * noise.stride, noise_alone.data(), cells * 4);
      std::memcpy(mask_want.data() + at * mask.stride, mask_alone.data(), cells * 4);
      std::memcpy(status_want.data() + at * status.stride, read_all(ctx, st1).data(), 4);
      // fp64 reference: every cell it detects carries this CPI's bit, and the
      // noise estimate of every tested cell agrees to 1e-5 (fp32 storage of
      // an fp64 mean: 6e-8; the bound of KernelCfar.MatchesTheFp64Reference).
      const auto cube = in.power(s);
      const auto want = dsp::reference::cfar(std::vector<double>(cube.begin(), cube.end()), in.n_p, in.n_s, window,
                                             1e-4, 1, in.gate_first, in.gate_last);
      EXPECT_GE(want.cells.size(), 4u) << "the strong cells are detected";
      for (const auto c : want.cells) {
        std::uint32_t bits;
        std::memcpy(&bits, mask_alone.data() + 4 * c, 4);
        EXPECT_TRUE(bits & 2u) << "slot " << s << " cell " << c;
      }
      double worst = 0;
      for (std::size_t d = 0; d < static_cast<std::size_t>(in.n_p); ++d)
        for (int r = in.gate_first; r <= in.gate_last; ++r) {
          const std::size_t c = d * in.n_s + static_cast<std::size_t>(r);
          float got;
          std::memcpy(&got, noise_alone.data() + 4 * c, 4);
          worst = std::max(worst, std::abs(got / want.noise[c] - 1.0));
        }
      EXPECT_LE(worst, 1e-5) << "slot " << s;
    }
    EXPECT_TRUE(read_all(ctx, prefix.all) == prefix_want) << "row sums differ (or a canary moved)";
    EXPECT_TRUE(read_all(ctx, noise.all) == noise_want) << "noise estimates differ (or a canary moved)";
    EXPECT_TRUE(read_all(ctx, mask.all) == mask_want) << "hit masks differ (or a canary moved)";
    EXPECT_TRUE(read_all(ctx, status.all) == status_want) << "status words differ";
  }
}

TEST_P(KernelBatchStages, ThresholdOfEverySlotIsItsOwnLaunchBitForBit) {
  const DetectionInputs in;
  const dsp::ThresholdConfig config{15.0, in.n_s, in.n_p, in.gate_first, in.gate_last};
  const std::size_t cells = in.cells(), hist_bytes = dsp::ThresholdDetector::buffers().front().bytes;
  for (int slots = 1; slots <= 4; ++slots) {
    SCOPED_TRACE("B = " + std::to_string(slots));
    Strided power(ctx, cells * 4, slots, align, 21), hist(ctx, hist_bytes, slots, align, 22),
        mask(ctx, cells * 4, slots, align, 23), status(ctx, 4, slots, align, 24);
    const std::vector<std::uint32_t> zero_hist(hist_bytes / 4, 0);  // as the detector leaves its bins
    for (int s = 0; s < slots; ++s) {
      power.set(ctx, s, in.power(s).data());
      hist.set(ctx, s, zero_hist.data());
      mask.set(ctx, s, earlier_bits(cells, s).data());
      const std::uint32_t zero = 0;
      status.set(ctx, s, &zero);
    }
    dsp::ThresholdDetector batch(ctx, config, dsp::Precision::single);
    dsp::SlotTable table(ctx, static_cast<std::size_t>(slots) * sizeof(slot_entry), "slot table");
    const auto entries = entries_for(slots, cells, 1);
    batch.detect_slots({power.strided(), hist.strided(), mask.strided(), status.strided()}, table.upload(entries),
                       entries.size(), in.mark(), 1);
    Bytes hist_want = hist.initial, mask_want = mask.initial, status_want = status.initial;
    for (const auto& e : entries) {
      const int s = static_cast<int>(e.slot);
      cl::DeviceBuffer p1 = upload(ctx, power.of(s), "power"), m1 = upload(ctx, mask.of(s), "mask"),
                       st1 = upload(ctx, status.of(s), "status");
      dsp::ThresholdDetector alone(ctx, config, dsp::Precision::single);
      alone.detect(p1, m1, st1, in.mark(), 1);
      const std::size_t at = static_cast<std::size_t>(s);
      const Bytes mask_alone = read_all(ctx, m1);
      std::memcpy(hist_want.data() + at * hist.stride, read_all(ctx, alone.histogram()).data(), hist_bytes);
      std::memcpy(mask_want.data() + at * mask.stride, mask_alone.data(), cells * 4);
      std::memcpy(status_want.data() + at * status.stride, read_all(ctx, st1).data(), 4);
      // The floor is the noise mean (1) to 2%: a median of 1.2e5 samples has
      // ~0.3% standard error and the bins ~0.19 dB interpolated linearly; then
      // every gated cell over 10^1.5 floor carries this CPI's bit (fp64 compare).
      const double floor = alone.read_floor();
      EXPECT_NEAR(floor, 1.0, 0.02) << "slot " << s;
      const auto cube = in.power(s);
      for (std::size_t d = 0; d < static_cast<std::size_t>(in.n_p); ++d)
        for (int r = in.gate_first; r <= in.gate_last; ++r) {
          const std::size_t c = d * in.n_s + static_cast<std::size_t>(r);
          if (static_cast<double>(cube[c]) <= std::pow(10.0, 1.5) * floor * (1 + 1e-6)) continue;
          std::uint32_t bits;
          std::memcpy(&bits, mask_alone.data() + 4 * c, 4);
          EXPECT_TRUE(bits & 2u) << "slot " << s << " cell " << c;
        }
    }
    EXPECT_TRUE(read_all(ctx, hist.all) == hist_want) << "histograms and floors differ (or a canary moved)";
    EXPECT_TRUE(read_all(ctx, mask.all) == mask_want) << "hit masks differ (or a canary moved)";
    EXPECT_TRUE(read_all(ctx, status.all) == status_want) << "status words differ";
  }
}

double relative_l2(const std::vector<std::complex<double>>& a, const std::vector<std::complex<double>>& b) {
  double num = 0, den = 0;
  for (std::size_t i = 0; i < a.size(); ++i) {
    num += std::norm(a[i] - b[i]);
    den += std::norm(b[i]);
  }
  return std::sqrt(num / den);
}

std::vector<std::complex<double>> random_complex(std::size_t n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g(0.0, 1.0);
  std::vector<std::complex<double>> v(n);
  for (auto& x : v) x = {g(rng), g(rng)};
  return v;
}

// beamform_factorised_slots against beamform_factorised per slot: each slot
// its own gains, beam weights and Philox counter, into its cube region and
// (sparse path) its difference beams at the CPI's place.
TEST_P(KernelBatchStages, FactorisedBeamformingOfEverySlotIsItsOwnLaunchBitForBit) {
  const auto radar = sim::derive_radar(scene);
  const auto n_p = static_cast<std::size_t>(radar.n_p), pad = static_cast<std::size_t>(radar.samples_padded),
             n_fft = static_cast<std::size_t>(radar.n_fft), channels = static_cast<std::size_t>(radar.channels);
  const int cpi = 2;  // the CPI's place among the frame's difference beams
  for (const dsp::Precision p : {dsp::Precision::single, dsp::Precision::fp64}) {
    if (p == dsp::Precision::fp64 && !ctx.device().fp64) continue;
    const std::size_t cb = dsp::complex_bytes(p), rb = dsp::real_bytes(p);
    for (const bool sparse : {false, true}) {
      const std::size_t cube_channels = sparse ? 1 : channels;
      const std::size_t signal_bytes = n_p * pad * cb, cube_bytes = n_p * cube_channels * n_fft * cb,
                        diff_bytes = static_cast<std::size_t>(radar.cpi_per_frame) * n_p * pad * cb;
      const cl_uint diff_offset = static_cast<cl_uint>(static_cast<std::size_t>(cpi) * n_p * pad);
      dsp::Beamformer bf(ctx, radar, false, false, p);
      for (int slots = 1; slots <= 4; ++slots) {
        SCOPED_TRACE(std::string(p == dsp::Precision::fp64 ? "fp64" : "fp32") + (sparse ? ", sparse" : ", full") +
                     ", B = " + std::to_string(slots));
        const auto B = static_cast<std::size_t>(slots);
        const std::size_t signal_stride = round_up(signal_bytes, align), cube_stride = round_up(cube_bytes, align),
                          diff_stride = round_up(diff_bytes, align);
        const Bytes signal_in = random_reals(B * signal_stride / rb, p, 31), cube_in = random_reals(B * cube_stride / rb, p, 32),
                    diff_in = random_reals(B * diff_stride / rb, p, 33);
        auto signal_all = upload(ctx, signal_in, "signal batch"), cube_all = upload(ctx, cube_in, "cube batch"),
             diff_all = upload(ctx, diff_in, "difference batch");
        const auto entries = entries_for(slots, 0, 1);
        std::vector<beam_slot> table_entries;
        std::vector<unsigned char> params;
        struct Slot {
          std::vector<std::complex<double>> gains;
          dsp::BeamSet beams;
          dsp::NoiseCounter noise;
        };
        std::vector<Slot> per(B);
        for (const auto& e : entries) {
          auto& x = per[e.slot];
          x.gains = random_complex(n_p * channels, 40 + e.slot);
          x.beams.sum = random_complex(static_cast<std::size_t>(radar.n_ant), 50 + e.slot);
          x.beams.difference = random_complex(static_cast<std::size_t>(radar.n_ant), 60 + e.slot);
          x.noise = {{7u + e.slot, 3u * e.slot}, e.slot, 11u + e.slot};
          beam_slot b;
          b.slot = e.slot;
          b.epoch = x.noise.epoch;
          b.unit = x.noise.unit;
          b.seed = x.noise.key.seed;
          b.trial = x.noise.key.trial;
          table_entries.push_back(b);
          bf.pack_factorised(x.gains, x.beams, params);
        }
        ASSERT_EQ(params.size(), entries.size() * bf.factorised_params_bytes());
        dsp::SlotTable table(ctx, B * sizeof(beam_slot), "beam table"), param_table(ctx, params.size(), "params");
        dsp::BeamformSlots b;
        b.signal = {&signal_all, signal_stride};
        b.cube = {&cube_all, cube_stride};
        if (sparse) b.difference_beam = {&diff_all, diff_stride};
        b.difference_offset = diff_offset;
        const auto& params_buffer = param_table.upload(params);
        bf.form_factorised_slots(b, params_buffer, table.upload(table_entries), table_entries.size());
        const Bytes cube_out = read_all(ctx, cube_all), diff_out = read_all(ctx, diff_all);
        Bytes cube_want = cube_in, diff_want = diff_in;
        for (const auto& e : entries) {
          const std::size_t s = e.slot;
          const auto& x = per[s];
          auto sig1 = upload(ctx, slice(signal_in, s * signal_stride, signal_bytes), "signal");
          auto cube1 = upload(ctx, slice(cube_in, s * cube_stride, cube_bytes), "cube");
          auto diff1 = upload(ctx, slice(diff_in, s * diff_stride, diff_bytes), "difference");
          bf.form_factorised(sig1, x.gains, x.beams, x.noise, cube1, nullptr,
                             sparse ? dsp::DifferenceDestination{&diff1, diff_offset} : dsp::DifferenceDestination{});
          const Bytes cube_alone = read_all(ctx, cube1);
          std::memcpy(cube_want.data() + s * cube_stride, cube_alone.data(), cube_bytes);
          std::memcpy(diff_want.data() + s * diff_stride, read_all(ctx, diff1).data(), diff_bytes);
          if (!sparse) {
            // The fp64 reference on the same signal values (its Box-Muller in
            // double from the same Philox draws): relative L2 1e-5 in fp32, the
            // bound of KernelEchoSynthesis' beamforming test; 1e-9 in fp64 (the
            // kernels' fast sincos/log).
            std::vector<std::complex<double>> signal(n_p * pad);
            for (std::size_t i = 0; i < signal.size(); ++i)
              signal[i] = {real_at(signal_in, s * signal_stride, 2 * i, p), real_at(signal_in, s * signal_stride, 2 * i + 1, p)};
            sim::CpiEcho echo;
            echo.channel_gains = x.gains;
            const auto ref = dsp::reference::beamform(signal, echo, x.beams, radar, x.noise, false);
            std::vector<std::complex<double>> got(ref.size());
            for (std::size_t i = 0; i < got.size(); ++i)
              got[i] = {real_at(cube_out, s * cube_stride, 2 * i, p), real_at(cube_out, s * cube_stride, 2 * i + 1, p)};
            EXPECT_LT(relative_l2(got, ref), p == dsp::Precision::fp64 ? 1e-9 : 1e-5) << "slot " << s;
          }
        }
        EXPECT_TRUE(cube_out == cube_want) << "cube regions differ from the per-slot launches (or a canary moved)";
        EXPECT_TRUE(diff_out == diff_want) << "difference beams differ from the per-slot launches (or a canary moved)";
      }
    }
  }
}

// synthesize_echo_slots against synthesize_echo per slot: each slot the
// default scene's echo at its own time (its own scatterer table), on the
// factorised path (one table) and the per-element path (n_ant tables).
TEST_P(KernelBatchStages, EchoSynthesisOfEverySlotIsItsOwnLaunchBitForBit) {
  const auto radar = sim::derive_radar(scene);
  const sim::Trajectory traj(scene.trajectory);
  const sim::TargetRcsModel rcs(scene.rcs, {1, 0});
  const auto unit = sim::make_units(scene.multi)[0];
  for (const bool per_element : {false, true}) {
    const sim::EchoModel model(radar, traj, rcs, per_element);
    for (int slots = 1; slots <= 4; ++slots) {
      SCOPED_TRACE(std::string(per_element ? "per element" : "factorised") + ", B = " + std::to_string(slots));
      const auto B = static_cast<std::size_t>(slots);
      std::vector<sim::CpiEcho> echoes;
      for (int s = 0; s < slots; ++s) {
        const double t0 = 1.0 + 0.37 * s;
        echoes.push_back(model.cpi(unit, t0, sim::line_of_sight(unit, traj.at(t0).position).angle_rad));
      }
      const int tables = echoes.front().tables, scatterers = echoes.front().scatterers;
      dsp::EchoSynthesizer batch(ctx, radar, tables, scatterers, dsp::Precision::single);
      const std::size_t table_stride = round_up(batch.packed_bytes(), align);
      const std::size_t signal_bytes = batch.signal().bytes(), signal_stride = round_up(signal_bytes, align);
      const Bytes signal_in = random_reals(B * signal_stride / 4, dsp::Precision::single, 71);
      auto signal_all = upload(ctx, signal_in, "signal batch");
      Bytes packed(B * table_stride, 0);
      const auto entries = entries_for(slots, 0, 1);
      for (const auto& e : entries)
        batch.pack_into(sim::build_echo_table(echoes[e.slot], radar), packed.data() + e.slot * table_stride);
      auto tables_all = upload(ctx, packed, "tables batch");
      dsp::SlotTable table(ctx, B * sizeof(slot_entry), "slot table");
      batch.synthesize_slots({&tables_all, table_stride}, {&signal_all, signal_stride}, table.upload(entries),
                             entries.size());
      const Bytes out = read_all(ctx, signal_all);
      Bytes want = signal_in;
      for (const auto& e : entries) {
        dsp::EchoSynthesizer alone(ctx, radar, tables, scatterers, dsp::Precision::single);
        alone.synthesize(sim::build_echo_table(echoes[e.slot], radar));
        const Bytes got = read_all(ctx, alone.signal());
        std::memcpy(want.data() + e.slot * signal_stride, got.data(), signal_bytes);
        // fp64 reference: relative L2 1e-5, the bound of KernelEchoSynthesis.DefaultSceneMatchesReference.
        std::vector<std::complex<double>> batched(signal_bytes / 8);
        for (std::size_t i = 0; i < batched.size(); ++i)
          batched[i] = {real_at(out, e.slot * signal_stride, 2 * i, dsp::Precision::single),
                        real_at(out, e.slot * signal_stride, 2 * i + 1, dsp::Precision::single)};
        EXPECT_LT(relative_l2(batched, dsp::reference::synthesize_signal(echoes[e.slot], radar)), 1e-5)
            << "slot " << e.slot;
      }
      EXPECT_TRUE(out == want) << "signals differ from the per-slot launches (or a canary moved)";
    }
  }
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(KernelGroupSizes, KernelBatchStages, ::testing::Bool(),
                         [](const ::testing::TestParamInfo<bool>& info) { return info.param ? "TunedAt4" : "Default"; });
