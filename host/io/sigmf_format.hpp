#pragma once
// What semta writes into and reads from a SigMF recording (sigmf.org, core
// 1.2): the names of the `semta:` extension keys, shared by the writer and
// the reader so the two cannot drift apart.
//
//   global    core:datatype cf32_le (cf64_le under precision = "double"), or
//             with simulation.fixed_point the ADC's codes: ci16_le (ci32_le
//             above 16 adc_bits) with semta:adc_scale = 1/g (amplitude per
//             code, dsp/adc_model.hpp), semta:adc_bits, semta:adc_rounding
//             ("nearest": code k is k steps, "truncate": [k, k+1) steps,
//             read as its centre k + 1/2, so the chain's ADC remakes k);
//             core:sample_rate = f_s, core:num_channels = 1 (sum) or 2 (sum,
//             difference), core:version, core:extensions [semta, required];
//             semta:signal "beams", semta:channels, semta:synthesis,
//             semta:unit, semta:scene (every scene key, io/sigmf_scene.hpp),
//             semta:samples_per_pri, semta:pulse_samples, semta:pulses_per_cpi,
//             semta:cpi_per_frame, semta:cpi_s, semta:frame_s, semta:fft_backend,
//             semta:skipped_frames (fast_simulation frames: no samples).
//   captures  one per CPI of n_p x n_s samples: core:sample_start,
//             core:frequency = f_c, core:datetime, semta:frame, semta:cpi,
//             semta:cpi_start_s, semta:time_s (the frame's measurement time),
//             semta:steer_angle_rad, semta:mode, semta:integration.
//   annotations one per frame over its CPIs: core:label "truth", semta:frame,
//             semta:truth {time_s, x_m, y_m, z_m, vx_mps, vy_mps, range_m,
//             radial_velocity_mps, angle_rad, snr_db}.
// Samples: [pulse][sample][channel] interleaved, the SigMF order for
// core:num_channels > 1.
#include <string_view>

namespace semta::io::sigmf_keys {

inline constexpr std::string_view kVersion = "1.2.0";  // SigMF core version written
inline constexpr std::string_view kExtensionVersion = "1.0.0";
inline constexpr std::string_view kMetaSuffix = ".sigmf-meta";
inline constexpr std::string_view kDataSuffix = ".sigmf-data";

}  // namespace semta::io::sigmf_keys
