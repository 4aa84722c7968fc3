#include "sim/range_offset_curve.hpp"

#include <fstream>
#include <sstream>
#include <string>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/numeric_csv.hpp"

namespace semta::sim {

RangeOffsetCurve::RangeOffsetCurve(std::vector<double> range_m, std::vector<double> offset_m,
                                   std::string_view source)
    : offset_(std::move(range_m), std::move(offset_m), std::string(source) + ": range offset curve") {}

RangeOffsetCurve RangeOffsetCurve::parse(std::string_view csv_text, std::string_view source) {
  const NumericCsv table = NumericCsv::parse(csv_text, source);
  return RangeOffsetCurve(table.column("range_m"), table.column("offset_m"), source);
}

RangeOffsetCurve RangeOffsetCurve::load(const std::filesystem::path& file) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw IoError("cannot read range offset curve " + file.string());
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) throw IoError("error reading range offset curve " + file.string());
  return parse(text.str(), file.string());
}

std::optional<RangeOffsetCurve> RangeOffsetCurve::embedded() {
  const auto text = semta::embedded::find(kEmbeddedName);
  if (!text) return std::nullopt;
  return parse(*text, kEmbeddedName);
}

}  // namespace semta::sim
