#pragma once
// A numeric table in CSV text, the format of the curve files under
// scenarios/curves/: lines starting with '#' (after optional blanks) and blank
// lines are skipped, the first other line names the columns, every further
// line holds one finite number per column, comma separated.
#include <string>
#include <string_view>
#include <vector>

namespace semta {

class NumericCsv {
 public:
  // Throws InputError naming `source`, the line and what was expected.
  static NumericCsv parse(std::string_view text, std::string_view source);

  const std::vector<std::string>& columns() const { return columns_; }
  std::size_t rows() const { return rows_; }
  // The values of the named column; throws InputError naming the source and
  // the columns it has when the column is missing.
  const std::vector<double>& column(std::string_view name) const;
  const std::string& source() const { return source_; }
  // Line numbers (1-based) of the header and of each row, for errors that
  // name where a value came from.
  std::size_t header_line() const { return header_line_; }
  std::size_t line(std::size_t row) const { return row_lines_.at(row); }

 private:
  std::string source_;
  std::vector<std::string> columns_;
  std::vector<std::vector<double>> values_;  // values_[column][row]
  std::size_t rows_ = 0;
  std::size_t header_line_ = 0;
  std::vector<std::size_t> row_lines_;
};

}  // namespace semta
