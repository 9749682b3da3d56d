// ParamSchema<S>: an algorithm's keys bound to the fields of its own settings struct S. The
// schema gives the ParamInfo list the catalogue prints and parse_algorithm_spec checks against
// (defaults read from a default-constructed S, so they cannot drift from the code), and applies a
// checked spec to an S. Each key is declared once, in the algorithm's own file:
//
//   ParamSchema<Settings>()
//       .number("c", 0, 100, "UCB1 exploration constant", [](Settings& s) -> auto& { return s.engine.exploration_c; })
//       .choice<TreePolicy>("policy", "tree policy", {{"ucb1", kUcb1}, ...}, [](Settings& s) -> auto& { ... });
//
// A field may be std::optional<T>: unset shows as "auto" (the algorithm picks by other keys).
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <functional>
#include <optional>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "staralgo/planner/algorithm_spec.h"

namespace staralgo::planner {

namespace schema_detail {

template <class T>
struct Unwrap {
  using type = T;
  static constexpr bool optional = false;
};
template <class T>
struct Unwrap<std::optional<T>> {
  using type = T;
  static constexpr bool optional = true;
};

inline std::string show_number(double v) {
  if (std::isfinite(v) && v == std::floor(v) && std::fabs(v) < 1e15) return fmt::format("{}", static_cast<long long>(v));
  return fmt::format("{}", v);
}

}  // namespace schema_detail

template <class S>
class ParamSchema {
 public:
  using Apply = std::function<void(S&, const SpecSetting&)>;

  /// An integer (the field is integral) or real number in [lo, hi].
  template <class Field>
  ParamSchema& number(const char* key, double lo, double hi, const char* help, Field field) {
    using Raw = std::remove_cvref_t<decltype(field(std::declval<S&>()))>;
    using U = schema_detail::Unwrap<Raw>;
    using T = typename U::type;
    ParamInfo info;
    info.key = key;
    info.type = std::is_integral_v<T> ? ParamType::kInt : ParamType::kReal;
    info.min = lo;
    info.max = hi;
    info.help = help;
    S defaults{};
    if constexpr (U::optional) {
      const auto& v = field(defaults);
      info.default_value = v ? schema_detail::show_number(static_cast<double>(*v)) : "auto";
    } else {
      info.default_value = schema_detail::show_number(static_cast<double>(field(defaults)));
    }
    add(std::move(info), [field](S& s, const SpecSetting& v) {
      if constexpr (std::is_integral_v<T>) field(s) = static_cast<T>(v.integer);  // in range: checked by the parser
      else field(s) = static_cast<T>(v.number);
    });
    return *this;
  }

  /// A boolean.
  template <class Field>
  ParamSchema& flag(const char* key, const char* help, Field field) {
    ParamInfo info;
    info.key = key;
    info.type = ParamType::kBool;
    info.min = 0;
    info.max = 1;
    info.help = help;
    S defaults{};
    info.default_value.push_back(field(defaults) ? '1' : '0');  // (assigning a literal trips GCC 12's -Wrestrict false positive)
    add(std::move(info), [field](S& s, const SpecSetting& v) { field(s) = v.number != 0; });
    return *this;
  }

  /// One of named values of E.
  template <class E, class Field>
  ParamSchema& choice(const char* key, const char* help, std::vector<std::pair<const char*, E>> options, Field field) {
    using Raw = std::remove_cvref_t<decltype(field(std::declval<S&>()))>;
    using U = schema_detail::Unwrap<Raw>;
    static_assert(std::is_same_v<typename U::type, E>, "the field's type must be the choice's enum");
    ParamInfo info;
    info.key = key;
    info.type = ParamType::kChoice;
    info.help = help;
    S defaults{};
    const auto& d = field(defaults);
    info.default_value = "auto";
    for (const auto& [name, value] : options) {
      info.choices.emplace_back(name);
      if constexpr (U::optional) {
        if (d && *d == value) info.default_value = name;
      } else {
        if (d == value) info.default_value = name;
      }
    }
    add(std::move(info), [field, options](S& s, const SpecSetting& v) { field(s) = options[static_cast<std::size_t>(v.number)].second; });
    return *this;
  }

  /// A key with its own conversion (e.g. a list); `info` carries its type and default.
  ParamSchema& custom(ParamInfo info, Apply apply) {
    add(std::move(info), std::move(apply));
    return *this;
  }

  const std::vector<ParamInfo>& infos() const noexcept { return infos_; }

  /// Applies the spec's settings that are this schema's keys (others are left to the planner).
  void apply(const AlgorithmSpec& spec, S& s) const {
    for (const SpecSetting& v : spec.settings)
      for (std::size_t k = 0; k < infos_.size(); ++k)
        if (infos_[k].key == v.key) apply_[k](s, v);
  }

 private:
  void add(ParamInfo info, Apply apply) {
    infos_.push_back(std::move(info));
    apply_.push_back(std::move(apply));
  }
  std::vector<ParamInfo> infos_;
  std::vector<Apply> apply_;
};

}  // namespace staralgo::planner
