#include "sim/error_curves.hpp"

#include <cmath>
#include <string>

#include "core/embedded_files.hpp"
#include "core/errors.hpp"
#include "core/numeric_csv.hpp"

namespace semta::sim {
namespace {

PiecewiseLinear log_curve(const NumericCsv& table, std::string_view column) {
  std::vector<double> log_std;
  for (double s : table.column(column)) {
    if (!(s > 0))
      throw InputError(table.source() + ": column '" + std::string(column) +
                       "': expected standard deviations > 0, found " + std::to_string(s));
    log_std.push_back(std::log(s));
  }
  return PiecewiseLinear(table.column("snr_db"), std::move(log_std), table.source() + ": " + std::string(column));
}

}  // namespace

ErrorCurves::ErrorCurves(PiecewiseLinear log_range, PiecewiseLinear log_doppler, PiecewiseLinear log_angle)
    : log_range_(std::move(log_range)), log_doppler_(std::move(log_doppler)), log_angle_(std::move(log_angle)) {}

ErrorCurves ErrorCurves::parse(std::string_view csv_text, std::string_view source) {
  const NumericCsv table = NumericCsv::parse(csv_text, source);
  return ErrorCurves(log_curve(table, "range_std_res"), log_curve(table, "doppler_std_res"),
                     log_curve(table, "angle_std_res"));
}

ErrorCurves ErrorCurves::crb() {
  const auto text = semta::embedded::find(kCrbName);
  if (!text) throw Error("the build did not embed " + std::string(kCrbName));
  return parse(*text, kCrbName);
}

std::optional<ErrorCurves> ErrorCurves::measured() {
  const auto text = semta::embedded::find(kMeasuredName);
  if (!text) return std::nullopt;
  return parse(*text, kMeasuredName);
}

ErrorCurves ErrorCurves::best_available() {
  if (auto m = measured()) return *m;
  return crb();
}

double ErrorCurves::range_std_res(double snr_db) const { return std::exp(log_range_(snr_db)); }
double ErrorCurves::range_floor_std_res() const { return std::exp(log_range_.y().back()); }
double ErrorCurves::doppler_std_res(double snr_db) const { return std::exp(log_doppler_(snr_db)); }
double ErrorCurves::angle_std_res(double snr_db) const { return std::exp(log_angle_(snr_db)); }

}  // namespace semta::sim
