#include "scenario/validate_fixed_point.hpp"

#include "core/errors.hpp"

namespace semta::scenario {

void validate_fixed_point(const Scene& s, const Locations& where) {
  const auto& f = s.fixed_point;
  auto fail = [&](const std::string& section, const std::string& key, const std::string& expected,
                  const std::string& got) {
    throw ConfigError(where.of(section, key) + ": [" + section + "] " + key + ": expected " + expected + ", got " +
                      got);
  };
  struct Format {
    const char* word_key;
    const char* fraction_key;
    int word, fraction;
  };
  const Format formats[] = {
      {"range_filter_word", "range_filter_fraction", f.range_filter_word, f.range_filter_fraction},
      {"fft_data_word", "fft_data_fraction", f.fft_data_word, f.fft_data_fraction},
      {"fft_twiddle_word", "fft_twiddle_fraction", f.fft_twiddle_word, f.fft_twiddle_fraction},
      {"power_word", "power_fraction", f.power_word, f.power_fraction},
      {"cfar_sum_word", "cfar_sum_fraction", f.cfar_sum_word, f.cfar_sum_fraction},
  };
  for (const auto& x : formats)
    if (x.fraction > x.word)
      fail("fixed_point", x.fraction_key,
           std::string("a fraction no longer than ") + x.word_key + " = " + std::to_string(x.word) + " bits",
           std::to_string(x.fraction));
  if (!s.simulation.fixed_point) return;
  const int n_p = s.radar.n_p;
  if (n_p < 2 || (n_p & (n_p - 1)) != 0)
    fail("radar", "n_p", "a power of two with simulation.fixed_point = true (radix-2 integer Doppler FFT)",
         std::to_string(n_p));
}

}  // namespace semta::scenario
