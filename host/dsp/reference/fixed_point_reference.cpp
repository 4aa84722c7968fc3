#include "dsp/reference/fixed_point_reference.hpp"

#include <algorithm>
#include <cmath>

namespace semta::dsp::reference::fxp {
namespace {

constexpr int kTruncate = 1, kWrap = 2;

std::int64_t wrap_to(std::int64_t v, int word) {
  const int k = 64 - word;
  return static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << k) >> k;
}

struct Complex {
  std::int64_t re, im;
};

// (a + j b)(c + j d) exactly: each product is below 2^62 in magnitude, the
// sums below 2^63 (the one corner, both products 2^62, wraps like the kernel's).
Complex cmul(Complex x, Complex w) {
  const auto re = static_cast<std::uint64_t>(x.re * w.re) - static_cast<std::uint64_t>(x.im * w.im);
  const auto im = static_cast<std::uint64_t>(x.re * w.im) + static_cast<std::uint64_t>(x.im * w.re);
  return {static_cast<std::int64_t>(re), static_cast<std::int64_t>(im)};
}

class Row {  // one FFT row inside a cube: element i at data[2 (base + i stride)]
 public:
  Row(std::int32_t* data, std::size_t base, std::size_t stride) : d_(data), base_(base), stride_(stride) {}
  Complex get(int i) const {
    const std::size_t at = 2 * (base_ + static_cast<std::size_t>(i) * stride_);
    return {d_[at], d_[at + 1]};
  }
  void set(int i, Complex v) {
    const std::size_t at = 2 * (base_ + static_cast<std::size_t>(i) * stride_);
    d_[at] = static_cast<std::int32_t>(v.re);
    d_[at + 1] = static_cast<std::int32_t>(v.im);
  }

 private:
  std::int32_t* d_;
  std::size_t base_, stride_;
};

int stage_shift(const Row& row, int n, const FixedPointConfig& c) {
  if (c.scaling == FftScaling::per_stage) return 1;
  std::int64_t m = 0;
  for (int i = 0; i < n; ++i) {
    const auto v = row.get(i);
    m = std::max({m, v.re < 0 ? -v.re : v.re, v.im < 0 ? -v.im : v.im});
  }
  const std::int64_t quarter = c.data.word >= 3 ? (std::int64_t{1} << (c.data.word - 3)) : 1;
  return m >= quarter ? 1 : 0;
}

// Forward DIF, natural order in, bit-reversed out. Returns the exponent.
int fft_dif(Row row, int log2n, const std::vector<std::int32_t>& tw, const FixedPointConfig& c, std::uint64_t& sat) {
  const int n = 1 << log2n, W = c.data.word, Ft = c.twiddle.fraction, mode = c.mode_bits();
  int e = 0;
  for (int st = 0; st < log2n; ++st) {
    const int half = n >> (st + 1), step = 1 << st;
    const int s = stage_shift(row, n, c);
    e += s;
    for (int g = 0; g < n; g += 2 * half)
      for (int j = 0; j < half; ++j) {
        const Complex a = row.get(g + j), b = row.get(g + j + half);
        const Complex w{tw[2 * static_cast<std::size_t>(j * step)], tw[2 * static_cast<std::size_t>(j * step) + 1]};
        const Complex top{requant(a.re + b.re, s, W, mode, sat), requant(a.im + b.im, s, W, mode, sat)};
        const Complex d{requant(a.re - b.re, s, W, mode, sat), requant(a.im - b.im, s, W, mode, sat)};
        const Complex p = cmul(d, w);
        row.set(g + j, top);
        row.set(g + j + half, {requant(p.re, Ft, W, mode, sat), requant(p.im, Ft, W, mode, sat)});
      }
  }
  return e;
}

// Inverse DIT (conjugate twiddles), bit-reversed in, natural out, unnormalised. Returns the exponent.
int ifft_dit(Row row, int log2n, const std::vector<std::int32_t>& tw, const FixedPointConfig& c, std::uint64_t& sat) {
  const int n = 1 << log2n, W = c.data.word, Ft = c.twiddle.fraction, mode = c.mode_bits();
  int e = 0;
  for (int st = 0; st < log2n; ++st) {
    const int half = 1 << st, step = n >> (st + 1);
    const int s = stage_shift(row, n, c);
    e += s;
    for (int g = 0; g < n; g += 2 * half)
      for (int j = 0; j < half; ++j) {
        const Complex a = row.get(g + j), b = row.get(g + j + half);
        const Complex w{tw[2 * static_cast<std::size_t>(j * step)], -static_cast<std::int64_t>(tw[2 * static_cast<std::size_t>(j * step) + 1])};
        const Complex p = cmul(b, w);
        const Complex u{requant(p.re, Ft, W, mode, sat), requant(p.im, Ft, W, mode, sat)};
        row.set(g + j, {requant(a.re + u.re, s, W, mode, sat), requant(a.im + u.im, s, W, mode, sat)});
        row.set(g + j + half, {requant(a.re - u.re, s, W, mode, sat), requant(a.im - u.im, s, W, mode, sat)});
      }
  }
  return e;
}

template <typename Real>
std::vector<std::int32_t> adc_impl(std::span<const Real> x, const FixedPointTables& t, SaturationCounts& sat) {
  const auto& c = t.config;
  const std::size_t rows = static_cast<std::size_t>(t.n_p) * t.channels, n = static_cast<std::size_t>(t.n_range);
  std::vector<std::int32_t> out(2 * rows * n, 0);
  const Real g = static_cast<Real>(t.adc_gain);
  const Real hi = static_cast<Real>(std::ldexp(1.0, c.adc_bits - 1) - 1), lo = -static_cast<Real>(std::ldexp(1.0, c.adc_bits - 1));
  const int shift = c.adc_bits - 1 - c.data.fraction;
  auto& s = sat[static_cast<int>(FxpStage::adc)];
  for (std::size_t row = 0; row < rows; ++row)
    for (int i = 0; i < t.n_s; ++i)
      for (int part = 0; part < 2; ++part) {
        const Real v = x[2 * (row * static_cast<std::size_t>(t.source_row) + static_cast<std::size_t>(i)) + part] * g;
        Real code = std::isfinite(v) ? (c.rounding == FxpRounding::truncate ? std::floor(v) : std::nearbyint(v)) : Real(0);
        if (code > hi || code < lo) {  // the ADC clips, whatever the overflow option
          ++s;
          code = std::clamp(code, lo, hi);
        }
        out[2 * (row * n + static_cast<std::size_t>(i)) + part] = static_cast<std::int32_t>(
            requant(static_cast<std::int64_t>(code), shift, c.data.word, c.mode_bits(), s));
      }
  return out;
}

}  // namespace

std::int64_t requant(std::int64_t v, int shift_right, int word, int mode, std::uint64_t& overflows) {
  const std::int64_t hi = (std::int64_t{1} << (word - 1)) - 1, lo = -(std::int64_t{1} << (word - 1));
  if (shift_right > 0) {
    const int s = std::min(shift_right, 63);
    const std::int64_t q = v >> s;
    v = (mode & kTruncate) ? q : q + ((v >> (s - 1)) & 1);
  } else if (shift_right < 0) {
    const int k = std::min(-shift_right, 62);
    if (v > (hi >> k) || v < -((-lo) >> k)) {
      ++overflows;
      if (!(mode & kWrap)) return v > 0 ? hi : lo;
      return wrap_to(static_cast<std::int64_t>(static_cast<std::uint64_t>(v) << k), word);
    }
    return v * (std::int64_t{1} << k);
  }
  if (v > hi || v < lo) {
    ++overflows;
    return (mode & kWrap) ? wrap_to(v, word) : (v > hi ? hi : lo);
  }
  return v;
}

std::uint64_t requant_unsigned(std::uint64_t v, int shift_right, int word, int mode, std::uint64_t& overflows) {
  const std::uint64_t hi = (std::uint64_t{1} << word) - 1;
  if (shift_right > 0) {
    const int s = std::min(shift_right, 63);
    const std::uint64_t q = v >> s;
    v = (mode & kTruncate) ? q : q + ((v >> (s - 1)) & 1);
  } else if (shift_right < 0) {
    const int k = std::min(-shift_right, 62);
    if (v > (hi >> k)) {
      ++overflows;
      return (mode & kWrap) ? ((v << k) & hi) : hi;
    }
    return v << k;
  }
  if (v > hi) {
    ++overflows;
    return (mode & kWrap) ? (v & hi) : hi;
  }
  return v;
}

std::vector<std::int32_t> adc(std::span<const float> x, const FixedPointTables& t, SaturationCounts& sat) {
  return adc_impl(x, t, sat);
}
std::vector<std::int32_t> adc(std::span<const double> x, const FixedPointTables& t, SaturationCounts& sat) {
  return adc_impl(x, t, sat);
}

void range_compress(std::vector<std::int32_t>& cube, std::vector<int>& exponents, const FixedPointTables& t,
                    SaturationCounts& sat) {
  const auto& c = t.config;
  const std::size_t rows = static_cast<std::size_t>(t.n_p) * t.channels, n = static_cast<std::size_t>(t.n_range);
  exponents.assign(rows, 0);
  auto& s = sat[static_cast<int>(FxpStage::range)];
  for (std::size_t row = 0; row < rows; ++row) {
    Row r(cube.data(), row * n, 1);
    int e = fft_dif(r, t.log2_range, t.range_twiddle, c, s);
    for (std::size_t k = 0; k < n; ++k) {
      const Complex h{t.filter[2 * k], t.filter[2 * k + 1]};
      const Complex p = cmul(r.get(static_cast<int>(k)), h);
      r.set(static_cast<int>(k), {requant(p.re, c.filter.fraction, c.data.word, c.mode_bits(), s),
                                  requant(p.im, c.filter.fraction, c.data.word, c.mode_bits(), s)});
    }
    e += ifft_dit(r, t.log2_range, t.range_twiddle, c, s);
    exponents[row] = e;
  }
}

RangeOutput range_output(const std::vector<std::int32_t>& cube, const std::vector<int>& exponents,
                         const FixedPointTables& t, SaturationCounts& sat) {
  const auto& c = t.config;
  const int mode = c.mode_bits(), W = c.data.word;
  const std::size_t rows = static_cast<std::size_t>(t.n_p) * t.channels, n_s = static_cast<std::size_t>(t.n_s);
  RangeOutput out;
  out.range.resize(2 * rows * n_s);
  out.doppler_input.resize(2 * rows * n_s);
  auto& sr = sat[static_cast<int>(FxpStage::range)];
  auto& sd = sat[static_cast<int>(FxpStage::doppler)];
  for (std::size_t row = 0; row < rows; ++row) {
    const int shift = t.log2_range - exponents[row];
    const std::int64_t w = t.doppler_window[row / static_cast<std::size_t>(t.channels)];
    for (std::size_t i = 0; i < 2 * n_s; ++i) {
      const std::int64_t z = requant(cube[2 * row * static_cast<std::size_t>(t.n_range) + i], shift, W, mode, sr);
      out.range[2 * row * n_s + i] = static_cast<std::int32_t>(z);
      out.doppler_input[2 * row * n_s + i] = static_cast<std::int32_t>(requant(z * w, c.twiddle.fraction, W, mode, sd));
    }
  }
  return out;
}

void doppler_fft(std::vector<std::int32_t>& cube, std::vector<int>& exponents, const FixedPointTables& t,
                 SaturationCounts& sat) {
  const std::size_t n_s = static_cast<std::size_t>(t.n_s), ch = static_cast<std::size_t>(t.channels);
  exponents.assign(ch * n_s, 0);
  for (std::size_t c = 0; c < ch; ++c)
    for (std::size_t r = 0; r < n_s; ++r)
      exponents[c * n_s + r] = fft_dif(Row(cube.data(), c * n_s + r, ch * n_s), t.log2_doppler, t.doppler_twiddle,
                                       t.config, sat[static_cast<int>(FxpStage::doppler)]);
}

void power(const std::vector<std::int32_t>& cube, const std::vector<int>& exponents, const FixedPointTables& t,
           bool accumulate, std::vector<std::uint32_t>& power, std::vector<std::int32_t>& cross,
           SaturationCounts& sat) {
  const auto& c = t.config;
  const int mode = c.mode_bits(), Fd = c.data.fraction, Fp = c.power.fraction, Wp = c.power.word;
  const std::size_t n_s = static_cast<std::size_t>(t.n_s), ch = static_cast<std::size_t>(t.channels);
  const std::size_t cells = static_cast<std::size_t>(t.n_p) * n_s;
  power.resize(cells, 0);
  if (ch > 1) cross.resize(cells, 0);
  auto& s = sat[static_cast<int>(FxpStage::power)];
  for (int dd = 0; dd < t.n_p; ++dd) {
    const int d = (dd + t.n_p - t.n_p / 2) % t.n_p;
    const std::size_t bd = static_cast<std::size_t>(bit_reverse(d, t.log2_doppler));
    for (std::size_t r = 0; r < n_s; ++r) {
      const std::size_t out = static_cast<std::size_t>(dd) * n_s + r;
      const std::size_t at = 2 * ((bd * ch) * n_s + r);
      const std::int64_t sr = cube[at], si = cube[at + 1];
      const int es = exponents[r];
      const std::uint64_t p2 = static_cast<std::uint64_t>(sr * sr) + static_cast<std::uint64_t>(si * si);
      std::uint64_t p = requant_unsigned(p2, 2 * Fd - Fp - 2 * es, Wp, mode, s);
      if (accumulate) p = requant_unsigned(p + power[out], 0, Wp, mode, s);
      power[out] = static_cast<std::uint32_t>(p);
      if (ch > 1) {
        const std::size_t ad = at + 2 * n_s;
        const std::int64_t dr = cube[ad], di = cube[ad + 1];
        const auto x = static_cast<std::int64_t>(static_cast<std::uint64_t>(dr * sr) + static_cast<std::uint64_t>(di * si));
        std::int64_t v = requant(x, 2 * Fd - Fp - es - exponents[n_s + r], Wp, mode, s);
        if (accumulate) v = requant(v + cross[out], 0, Wp, mode, s);
        cross[out] = static_cast<std::int32_t>(v);
      }
    }
  }
}

CfarResult cfar(const std::vector<std::uint32_t>& power, const FixedPointTables& t, bool integrated,
                SaturationCounts& sat) {
  const auto& c = t.config;
  const auto& w = t.window;
  const int n_s = t.n_s, n_p = t.n_p;
  const int wr = w.guard_range + w.train_range, wd = w.guard_doppler + w.train_doppler;
  const auto& scale = integrated ? t.cfar_scale_k : t.cfar_scale_1;
  CfarResult res;
  res.detected.assign(power.size(), 0);
  res.sums.assign(power.size(), 0);
  auto at = [&](int d, int r) -> std::uint64_t {
    return power[static_cast<std::size_t>((d % n_p + n_p) % n_p) * n_s + r];
  };
  const int k = kCfarScaleFraction + c.cfar_sum.fraction - c.power.fraction;
  for (int d = 0; d < n_p; ++d)
    for (int r = t.gate_first; r <= t.gate_last; ++r) {
      std::uint64_t sum = 0;  // straight over the window: the kernel's prefix sums give the same integer
      for (int j = -wd; j <= wd; ++j)
        for (int i = std::max(0, r - wr); i <= std::min(n_s - 1, r + wr); ++i)
          if (std::abs(j) > w.guard_doppler || std::abs(i - r) > w.guard_range) sum += at(d + j, i);
      const std::uint64_t sq = requant_unsigned(sum, c.power.fraction - c.cfar_sum.fraction, c.cfar_sum.word,
                                                c.mode_bits(), sat[static_cast<int>(FxpStage::cfar)]);
      const std::uint64_t threshold = sq * scale[static_cast<std::size_t>(r)];  // < 2^64: both below 2^32
      const std::uint64_t p = at(d, r);
      // p 2^k > threshold, exactly.
      const bool hit = k >= 0 ? p > (threshold >> std::min(k, 63))
                              : (p > 0 && ((p - 1) >> std::min(-k, 63)) >= threshold);
      const std::size_t cell = static_cast<std::size_t>(d) * n_s + r;
      res.detected[cell] = hit ? 1 : 0;
      res.sums[cell] = static_cast<std::uint32_t>(sq);
    }
  return res;
}

}  // namespace semta::dsp::reference::fxp
