// Small text helpers for names and lists (internal).
#pragma once

#include <string>
#include <string_view>
#include <vector>

namespace staralgo::model::detail {

std::string_view trim(std::string_view s) noexcept;
/// Lower case, spaces and dashes folded to '_'.
std::string normalize_name(std::string_view s);
/// Splits on commas and semicolons, trimming, dropping empty items.
std::vector<std::string_view> split_list(std::string_view s);
/// Levenshtein distance, case-insensitive.
int edit_distance(std::string_view a, std::string_view b);
/// `s` as an error message quotes it: at most 64 characters (a longer one is cut, with its length).
std::string shown(std::string_view s);
/// The candidate nearest to `s` (by edit distance on normalized names; only its first 64
/// characters are compared); empty when none.
std::string nearest(std::string_view s, const std::vector<std::string_view>& candidates);

}  // namespace staralgo::model::detail
