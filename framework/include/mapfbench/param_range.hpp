// The values a numeric parameter or option accepts, declared beside it (`at_least(1)`,
// `in_range(0.0, 1.0)`), checked by Params::get and the CLI, and said in words in every listing
// and error message, so the check, the help and the message cannot disagree.
#pragma once

#include <fmt/format.h>

#include <cmath>
#include <limits>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>

namespace mapfbench {

template <class T>
class ParamRange {
  static_assert(std::is_arithmetic_v<T> && !std::is_same_v<T, bool>,
                "ranges are for int and float parameters");

 public:
  ParamRange() = default;  // every value of T (every finite one, for floats)

  // at_least(1) serves an int64_t or a double parameter too; a float bound never narrows to an
  // integer one, and a bound the target type cannot hold is a programming error.
  template <class U>
  requires(std::is_floating_point_v<T> || std::is_integral_v<U>)
      ParamRange(const ParamRange<U>& other)  // NOLINT(google-explicit-constructor): by design
      : min_(convert(other.min())),
        max_(convert(other.max())),
        min_open_(other.min_open()),
        max_open_(other.max_open()) {}

  static ParamRange closed(std::optional<T> lo, std::optional<T> hi) {
    return ParamRange(lo, false, hi, false);
  }
  static ParamRange open(std::optional<T> lo, bool lo_open, std::optional<T> hi, bool hi_open) {
    return ParamRange(lo, lo_open, hi, hi_open);
  }

  bool contains(T v) const {
    if constexpr (std::is_floating_point_v<T>)
      if (!std::isfinite(v)) return false;
    if (min_ && (min_open_ ? !(v > *min_) : v < *min_)) return false;
    if (max_ && (max_open_ ? !(v < *max_) : v > *max_)) return false;
    return true;
  }

  // ">= 1", "< 1", "in [0, 1)"; empty when every value is allowed.
  std::string bounds() const {
    if (min_ && max_)
      return fmt::format("in {}{}, {}{}", min_open_ ? '(' : '[', *min_, *max_,
                         max_open_ ? ')' : ']');
    if (min_) return fmt::format("{} {}", min_open_ ? ">" : ">=", *min_);
    if (max_) return fmt::format("{} {}", max_open_ ? "<" : "<=", *max_);
    return "";
  }

  // "an int >= 1", "a float in [0, 1]", "an int": what an error message says is expected.
  std::string expects() const {
    const std::string b = bounds();
    return std::string(std::is_integral_v<T> ? "an int" : "a float") + (b.empty() ? "" : " " + b);
  }

  // This range with T's own limit on a side it leaves open, for a whole number beyond what T
  // holds: "4294967296" for an int with at_least(1) is expected "in [1, 2147483647]".
  ParamRange with_type_limits(bool lower, bool upper) const {
    ParamRange r = *this;
    if (lower && !min_) {
      r.min_ = std::numeric_limits<T>::lowest();
      r.min_open_ = false;
    }
    if (upper && !max_) {
      r.max_ = std::numeric_limits<T>::max();
      r.max_open_ = false;
    }
    return r;
  }

  const std::optional<T>& min() const { return min_; }
  const std::optional<T>& max() const { return max_; }
  bool min_open() const { return min_open_; }
  bool max_open() const { return max_open_; }

 private:
  ParamRange(std::optional<T> lo, bool lo_open, std::optional<T> hi, bool hi_open)
      : min_(lo), max_(hi), min_open_(lo_open), max_open_(hi_open) {}

  template <class U>
  static std::optional<T> convert(const std::optional<U>& b) {
    if (!b) return std::nullopt;
    if constexpr (std::is_integral_v<T>)
      if (!std::in_range<T>(*b)) throw std::logic_error("range bound does not fit the parameter");
    return static_cast<T>(*b);
  }

  std::optional<T> min_, max_;
  bool min_open_ = false, max_open_ = false;
};

// The declared forms. Integer literals give int ranges (also for wider parameters), floating
// ones float ranges: at_least(1), at_most(100), greater_than(0.0), in_range(0.0, 1.0).
template <class T>
ParamRange<T> at_least(T lo) {
  return ParamRange<T>::closed(lo, std::nullopt);
}
template <class T>
ParamRange<T> at_most(T hi) {
  return ParamRange<T>::closed(std::nullopt, hi);
}
template <class T>
ParamRange<T> greater_than(T lo) {
  return ParamRange<T>::open(lo, true, std::nullopt, false);
}
template <class T>
ParamRange<T> less_than(T hi) {
  return ParamRange<T>::open(std::nullopt, false, hi, true);
}
// Both ends included: [lo, hi].
template <class T>
ParamRange<T> in_range(T lo, T hi) {
  return ParamRange<T>::closed(lo, hi);
}
// Lower end included, upper end excluded: [lo, hi), e.g. a ratio that must stay below 1.
template <class T>
ParamRange<T> in_half_open_range(T lo, T hi) {
  return ParamRange<T>::open(lo, false, hi, true);
}

// A number read from text (a YAML scalar or a command-line value) and checked against a range:
// whole numbers (decimal, or YAML's 0x / 0o forms) for integer T, beyond-T values being out of
// range rather than truncated; finite decimals for floats (YAML's .inf and .nan, and overflowing
// values like 1e999, are never accepted).
template <class T>
struct ParsedNumber {
  T value{};
  std::string error;  // empty on success, else e.g. "expects an int >= 1, got 0"
};
template <class T>
ParsedNumber<T> parse_number(std::string_view text, const ParamRange<T>& range);

}  // namespace mapfbench
