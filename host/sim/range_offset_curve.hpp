#pragma once
// The range offset curve of the centroid (the seed's range_off: "Apply range
// offset curve defined in Results/Error Curves to centroid algorithm"): the
// mean error of the power-weighted range centroid as a function of range,
// measured with the full simulator, subtracted from each centroid:
//   range_m <- range_m - offset(range_m).
// File format (scenarios/curves/range_offset.csv or any file named by the
// user): CSV with '#' comment lines and the header line "range_m,offset_m",
// range strictly increasing; linear interpolation, constant beyond the ends.
// No curve is built in: without a file there is no correction.
#include <filesystem>
#include <optional>
#include <string_view>

#include "sim/piecewise_linear.hpp"

namespace semta::sim {

class RangeOffsetCurve {
 public:
  // Where the built-in curve lives when the build embeds one.
  static constexpr std::string_view kEmbeddedName = "scenarios/curves/range_offset.csv";

  RangeOffsetCurve(std::vector<double> range_m, std::vector<double> offset_m, std::string_view source);

  // Throw InputError naming the source and line on malformed text; load
  // throws IoError when the file cannot be read.
  static RangeOffsetCurve parse(std::string_view csv_text, std::string_view source);
  static RangeOffsetCurve load(const std::filesystem::path& file);
  // The curve embedded in the binary, or nullopt when the build holds none.
  static std::optional<RangeOffsetCurve> embedded();

  double offset_m(double range_m) const { return offset_(range_m); }
  double corrected_range_m(double range_m) const { return range_m - offset_(range_m); }

 private:
  PiecewiseLinear offset_;
};

}  // namespace semta::sim
