#include "csv_table.h"

#include <charconv>
#include <cmath>

#include <fmt/format.h>

#include "staralgo/core/checked.h"
#include "staralgo/core/error.h"

namespace staralgo::model::detail {

namespace {
std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  for (;;) {
    const std::size_t comma = line.find(',', start);
    out.push_back(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start));
    if (comma == std::string_view::npos) break;
    start = comma + 1;
  }
  return out;
}
}  // namespace

CsvTable::CsvTable(std::string_view text, std::string source) : source_(std::move(source)), text_(text) {
  std::string_view all(text_);
  int line_no = 0;
  bool have_header = false;
  while (!all.empty()) {
    std::size_t nl = all.find('\n');
    std::string_view line = all.substr(0, nl);
    all = nl == std::string_view::npos ? std::string_view{} : all.substr(nl + 1);
    ++line_no;
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    if (line.empty()) continue;
    auto fields = split(line);
    if (!have_header) {
      for (std::size_t i = 0; i < fields.size(); ++i) {
        if (fields[i].empty()) throw ParseError(fmt::format("{}:{}: empty column name at position {}", source_, line_no, i + 1));
        header_.emplace_back(fields[i]);
        columns_[header_.back()] = i;
      }
      have_header = true;
      continue;
    }
    if (fields.size() != header_.size())
      throw ParseError(fmt::format("{}:{}: {} fields, the header has {}", source_, line_no, fields.size(), header_.size()));
    rows_.push_back(std::move(fields));
    lines_.push_back(line_no);
  }
  if (!have_header) throw ParseError(fmt::format("{}: empty table (no header line)", source_));
}

std::size_t CsvTable::column(std::string_view name) const {
  auto it = columns_.find(std::string(name));
  if (it == columns_.end()) throw ParseError(fmt::format("{}: missing column '{}'", source_, name));
  return it->second;
}

void CsvTable::fail(std::size_t row, std::string_view col, std::string_view why) const {
  throw ParseError(fmt::format("{}:{}: field '{}': {}", source_, lines_[row], col, why));
}

int CsvTable::integer(std::size_t row, std::string_view col, bool empty_ok, int fallback) const {
  std::string_view s = str(row, col);
  if (s.empty()) {
    if (empty_ok) return fallback;
    fail(row, col, "empty, expected an integer");
  }
  // Integral reals such as "4.0" are accepted; every value goes through the checked helper, so
  // 2147483648 is "outside" rather than a wrapped negative number.
  long long v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  const double d = ec == std::errc() && p == s.data() + s.size() ? static_cast<double>(v) : real(row, col);
  try {
    return static_cast<int>(checked_integer(d, -kMaxTableInteger, kMaxTableInteger, "value"));
  } catch (const ParseError& e) {
    fail(row, col, e.what());
  }
}

double CsvTable::real(std::size_t row, std::string_view col, bool empty_ok, double fallback) const {
  std::string_view s = str(row, col);
  if (s.empty()) {
    if (empty_ok) return fallback;
    fail(row, col, "empty, expected a number");
  }
  double v = 0;
  auto [p, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  if (ec != std::errc() || p != s.data() + s.size() || !std::isfinite(v))
    fail(row, col, fmt::format("'{}' is not a finite number", s));
  return v;
}

bool CsvTable::flag(std::size_t row, std::string_view col) const {
  std::string_view s = str(row, col);
  if (s == "1") return true;
  if (s == "0" || s.empty()) return false;
  fail(row, col, fmt::format("'{}' is not 0 or 1", s));
}

}  // namespace staralgo::model::detail
