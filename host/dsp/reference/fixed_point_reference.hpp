#pragma once
// Bit-true C++ integer model of the fixed-point chain (kernels/fixed_point_*.cl):
// plain loops, one function per stage, the reference the kernels must equal
// bit for bit. Every number is an integer of a FixedPointConfig format; the
// only floating point is the ADC's x g (fp32, or fp64 for double cubes: the
// same IEEE multiply the kernel does) before its rounding.
//
// Requantisation (the one rule every stage applies): v is an exact int64
// worth v 2^-Fin; the result in format (W, Fout) is, with s = Fin - Fout,
//   s > 0: floor(v / 2^s) + (nearest ? bit s-1 of v : 0)   (round half up, or truncate)
//   s < 0: v 2^-s
// then, outside [-2^(W-1), 2^(W-1) - 1] (unsigned: [0, 2^W - 1]), one
// overflow is counted and the value saturates or keeps its low W bits (wrap).
//
// Stages (data layout [pulse][channel][...], interleaved re, im):
//   adc            code = clamp(round(g x), +-2^(B-1)), then to the data format; rows zero-padded to N
//   range_compress forward DIF radix-2 FFT (natural -> bit-reversed), X Hn (filter format), inverse DIT
//                  FFT (bit-reversed -> natural); each FFT stage of a row scales by 1/2 per fft_scaling
//                  and the row's exponent e (stages that scaled) is added up
//   range_output   z = Z 2^(e - n) (the exact linear correlation with Hn, in the data format), then
//                  times w_d[p] (twiddle format) into the Doppler input [pulse][channel][n_s]
//   doppler_fft    forward DIF FFT along pulses per (channel, range bin), exponent per row
//   power          P = |S|^2 2^(2e), C = Re(D conj(S)) 2^(eS + eD) into the power format, rows fftshifted,
//                  optional accumulation (incoherent integration), power unsigned
//   cfar           S = exact sum of the training cells, then the CFAR sum format; detected when
//                  P 2^(20 + Fs - Fp) > (alpha/N)_q S_q, compared exactly
// A butterfly: DIF  top = rq(a + b, s), bot = rq(rq(a - b, s) W, Ft)
//              DIT  t = rq(b W, Ft), top = rq(a + t, s), bot = rq(a - t, s)
// with s = 1 every stage (per_stage) or, for block floating point, s = 1 when
// the row's largest |component| before the stage is >= 2^(W-3) (then no
// butterfly of an unscaled stage can overflow: |a + W b| < 2.42 2^(W-3)).
#include <cstdint>
#include <span>
#include <vector>

#include "dsp/fixed_point_tables.hpp"

namespace semta::dsp::reference::fxp {

std::int64_t requant(std::int64_t v, int shift_right, int word, int mode, std::uint64_t& overflows);
std::uint64_t requant_unsigned(std::uint64_t v, int shift_right, int word, int mode, std::uint64_t& overflows);

// channel_cube: [pulse][channel][t.source_row] complex (interleaved), fp32 or fp64.
std::vector<std::int32_t> adc(std::span<const float> channel_cube, const FixedPointTables& t, SaturationCounts& sat);
std::vector<std::int32_t> adc(std::span<const double> channel_cube, const FixedPointTables& t,
                              SaturationCounts& sat);

// In place on [pulse][channel][N]; exponents[row] = e1 + e2 of each row (pulse * channels + channel).
void range_compress(std::vector<std::int32_t>& cube, std::vector<int>& exponents, const FixedPointTables& t,
                    SaturationCounts& sat);

struct RangeOutput {
  std::vector<std::int32_t> range;         // [pulse][channel][n_s] compressed, data format
  std::vector<std::int32_t> doppler_input; // the same times the Doppler window
};
RangeOutput range_output(const std::vector<std::int32_t>& cube, const std::vector<int>& exponents,
                         const FixedPointTables& t, SaturationCounts& sat);

// In place on [pulse][channel][n_s] (output bit-reversed along pulses); exponents[channel * n_s + r].
void doppler_fft(std::vector<std::int32_t>& cube, std::vector<int>& exponents, const FixedPointTables& t,
                 SaturationCounts& sat);

// power, cross: [doppler][range], fftshifted rows (cross empty with one channel).
void power(const std::vector<std::int32_t>& cube, const std::vector<int>& exponents, const FixedPointTables& t,
           bool accumulate, std::vector<std::uint32_t>& power, std::vector<std::int32_t>& cross,
           SaturationCounts& sat);

// Detection flags [doppler][range] (1: detected; only range bins in the gate are tested) and the
// quantised training sums S_q of the tested cells (0 elsewhere).
struct CfarResult {
  std::vector<std::uint8_t> detected;
  std::vector<std::uint32_t> sums;
};
CfarResult cfar(const std::vector<std::uint32_t>& power, const FixedPointTables& t, bool integrated,
                SaturationCounts& sat);

}  // namespace semta::dsp::reference::fxp
