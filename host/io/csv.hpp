#pragma once
// A CSV table assembled in memory (a header and rows of fields) and written
// atomically. Numbers use the shortest representation that round-trips.
#include <charconv>
#include <filesystem>
#include <string>
#include <vector>

namespace semta::io {

class NumericCsv {
 public:
  explicit NumericCsv(std::vector<std::string> columns);

  NumericCsv& row();  // starts a row; then add() each field in column order
  NumericCsv& add(double v);
  NumericCsv& add(int v);
  NumericCsv& add(long long v);
  NumericCsv& add(const std::string& v);
  NumericCsv& add(const char* v) { return add(std::string(v)); }

  std::size_t rows() const { return rows_; }
  std::string text() const;  // throws Error when a row has the wrong number of fields
  void write(const std::filesystem::path& path) const;

 private:
  std::vector<std::string> columns_;
  std::string body_;
  std::size_t rows_ = 0, fields_in_row_ = 0;
  bool bad_row_ = false;
};

std::string format_double(double v);

}  // namespace semta::io
