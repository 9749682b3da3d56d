// A minimal CSV table (comma separated, no quoting: BWAPI's tables need none) with typed field
// access whose errors name the source, the line and the column.
#pragma once

#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

namespace staralgo::model::detail {

/// Every integer of a table lies within +-kMaxTableInteger (1e6): statistics scaled by 256 (hit
/// points, damage in fixed point) stay far from int overflow.
inline constexpr long long kMaxTableInteger = 1000000;

class CsvTable {
 public:
  /// Parses `text`; `source` names it in errors. Throws ParseError on ragged rows or an empty
  /// header.
  CsvTable(std::string_view text, std::string source);

  std::size_t rows() const noexcept { return rows_.size(); }
  bool has_column(std::string_view name) const { return columns_.count(std::string(name)) != 0; }
  /// Throws ParseError when the column is missing.
  std::size_t column(std::string_view name) const;

  std::string_view str(std::size_t row, std::size_t col) const { return rows_[row][col]; }
  std::string_view str(std::size_t row, std::string_view col) const { return str(row, column(col)); }
  /// Integer field within +-kMaxTableInteger; an empty field gives `fallback` when allowed,
  /// otherwise ParseError.
  int integer(std::size_t row, std::string_view col, bool empty_ok = false, int fallback = 0) const;
  double real(std::size_t row, std::string_view col, bool empty_ok = false, double fallback = 0) const;
  bool flag(std::size_t row, std::string_view col) const;
  /// Source line of a row (1-based, header is line 1).
  int line(std::size_t row) const noexcept { return lines_[row]; }
  const std::string& source() const noexcept { return source_; }
  [[noreturn]] void fail(std::size_t row, std::string_view col, std::string_view why) const;

 private:
  std::string source_;
  std::string text_;
  std::unordered_map<std::string, std::size_t> columns_;
  std::vector<std::string> header_;
  std::vector<std::vector<std::string_view>> rows_;
  std::vector<int> lines_;
};

}  // namespace staralgo::model::detail
