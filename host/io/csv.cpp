#include "io/csv.hpp"

#include <cmath>

#include "core/errors.hpp"
#include "io/atomic_file.hpp"

namespace semta::io {

std::string format_double(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char buf[64];
  auto res = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, res.ptr);
}

NumericCsv::NumericCsv(std::vector<std::string> columns) : columns_(std::move(columns)) {}

NumericCsv& NumericCsv::row() {
  if (rows_ > 0 && fields_in_row_ != columns_.size()) bad_row_ = true;
  if (rows_ > 0) body_ += '\n';
  ++rows_;
  fields_in_row_ = 0;
  return *this;
}

NumericCsv& NumericCsv::add(const std::string& v) {
  if (fields_in_row_ > 0) body_ += ',';
  const bool quote = v.find_first_of(",\"\n") != std::string::npos;
  if (quote) {
    body_ += '"';
    for (char c : v) body_ += c == '"' ? std::string("\"\"") : std::string(1, c);
    body_ += '"';
  } else {
    body_ += v;
  }
  ++fields_in_row_;
  return *this;
}

NumericCsv& NumericCsv::add(double v) { return add(format_double(v)); }
NumericCsv& NumericCsv::add(int v) { return add(std::to_string(v)); }
NumericCsv& NumericCsv::add(long long v) { return add(std::to_string(v)); }

std::string NumericCsv::text() const {
  if (bad_row_ || (rows_ > 0 && fields_in_row_ != columns_.size()))
    throw Error("CSV table with columns " + std::to_string(columns_.size()) + " got a row of another width");
  std::string s;
  for (std::size_t i = 0; i < columns_.size(); ++i) s += (i ? "," : "") + columns_[i];
  s += '\n';
  s += body_;
  if (rows_ > 0) s += '\n';
  return s;
}

void NumericCsv::write(const std::filesystem::path& path) const { write_file_atomic(path, text()); }

}  // namespace semta::io
