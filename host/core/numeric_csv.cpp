#include "core/numeric_csv.hpp"

#include <charconv>
#include <cmath>

#include "core/errors.hpp"

namespace semta {
namespace {

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  const auto last = s.find_last_not_of(" \t\r");
  return s.substr(first, last - first + 1);
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  for (;;) {
    const auto comma = line.find(',');
    fields.push_back(trim(line.substr(0, comma)));
    if (comma == std::string_view::npos) return fields;
    line.remove_prefix(comma + 1);
  }
}

[[noreturn]] void fail(std::string_view source, std::size_t line, const std::string& what) {
  throw InputError(std::string(source) + ":" + std::to_string(line) + ": " + what);
}

}  // namespace

NumericCsv NumericCsv::parse(std::string_view text, std::string_view source) {
  NumericCsv table;
  table.source_ = source;
  std::size_t line_number = 0;
  while (!text.empty()) {
    const auto newline = text.find('\n');
    const std::string_view raw = text.substr(0, newline);
    text.remove_prefix(newline == std::string_view::npos ? text.size() : newline + 1);
    ++line_number;
    const std::string_view line = trim(raw);
    if (line.empty() || line.front() == '#') continue;
    const auto fields = split_fields(line);
    if (table.columns_.empty()) {
      for (auto f : fields) {
        if (f.empty()) fail(source, line_number, "empty column name in the header line");
        table.columns_.emplace_back(f);
      }
      table.values_.resize(fields.size());
      table.header_line_ = line_number;
      continue;
    }
    if (fields.size() != table.columns_.size())
      fail(source, line_number,
           "expected " + std::to_string(table.columns_.size()) + " comma-separated numbers, found " +
               std::to_string(fields.size()) + " fields");
    for (std::size_t c = 0; c < fields.size(); ++c) {
      double value = 0;
      const char* first = fields[c].data();
      const char* last = first + fields[c].size();
      const auto [end, error] = std::from_chars(first, last, value);
      if (fields[c].empty() || error != std::errc() || end != last || !std::isfinite(value))
        fail(source, line_number,
             "column '" + table.columns_[c] + "': expected a finite number, found '" + std::string(fields[c]) + "'");
      table.values_[c].push_back(value);
    }
    ++table.rows_;
    table.row_lines_.push_back(line_number);
  }
  if (table.columns_.empty()) fail(source, line_number, "no header line naming the columns");
  return table;
}

const std::vector<double>& NumericCsv::column(std::string_view name) const {
  for (std::size_t c = 0; c < columns_.size(); ++c)
    if (columns_[c] == name) return values_[c];
  std::string have;
  for (const auto& c : columns_) have += (have.empty() ? "" : ",") + c;
  throw InputError(source_ + ":" + std::to_string(header_line_) + ": expected a column '" + std::string(name) + "', the header has " + have);
}

}  // namespace semta
