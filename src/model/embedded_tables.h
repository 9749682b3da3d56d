// The Brood War tables compiled into the library (generated from data/units at build time).
#pragma once
#include <string_view>
namespace staralgo::model::detail {
std::string_view embedded_units_csv() noexcept;
std::string_view embedded_weapons_csv() noexcept;
}  // namespace staralgo::model::detail
