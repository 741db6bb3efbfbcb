// Text to number under a declared range: the one place ints and floats of parameters and
// command-line options are parsed, so every caller gets the same overflow rules and messages.
#include "mapfbench/param_range.hpp"

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstdlib>

namespace mapfbench {

namespace {

template <class T>
ParsedNumber<T> fail(const ParamRange<T>& range, std::string_view text, bool quote) {
  ParsedNumber<T> r;
  r.error = "expects " + range.expects() + ", got " + (quote ? "'" : "") + std::string(text) +
            (quote ? "'" : "");
  return r;
}

// A whole number as sign + magnitude; `overflow` when the magnitude exceeds 64 bits.
struct WholeNumber {
  bool negative = false;
  unsigned long long magnitude = 0;
  bool overflow = false;
};

bool parse_whole(std::string_view s, WholeNumber& out) {
  if (!s.empty() && (s[0] == '-' || s[0] == '+')) {
    out.negative = s[0] == '-';
    s.remove_prefix(1);
  }
  int base = 10;
  if (s.size() > 2 && s[0] == '0' && (s[1] == 'x' || s[1] == 'o')) {
    base = s[1] == 'x' ? 16 : 8;
    s.remove_prefix(2);
  }
  if (s.empty() || s[0] == '-' || s[0] == '+') return false;
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), out.magnitude, base);
  if (end != s.data() + s.size()) return false;
  if (ec == std::errc::result_out_of_range) {
    out.overflow = true;
    return true;
  }
  return ec == std::errc();
}

template <class T>
ParsedNumber<T> parse_integer(std::string_view text, const ParamRange<T>& range) {
  WholeNumber w;
  if (!parse_whole(text, w)) return fail(range, text, true);
  constexpr unsigned long long kMinMagnitude = 1ULL << 63;  // |INT64_MIN|
  bool below = false, above = false;
  T value{};
  if (w.negative && (w.magnitude != 0 || w.overflow)) {
    if (w.overflow || w.magnitude > kMinMagnitude) {
      below = true;
    } else {
      const long long v = w.magnitude == kMinMagnitude ? std::numeric_limits<long long>::min()
                                                       : -static_cast<long long>(w.magnitude);
      if (std::in_range<T>(v))
        value = static_cast<T>(v);
      else
        below = true;
    }
  } else if (w.overflow || !std::in_range<T>(w.magnitude)) {
    above = true;
  } else {
    value = static_cast<T>(w.magnitude);
  }
  if (below || above) return fail(range.with_type_limits(below, above), text, false);
  if (!range.contains(value)) return fail(range, text, false);
  return {value, ""};
}

template <class T>
ParsedNumber<T> parse_float(std::string_view text, const ParamRange<T>& range) {
  std::string_view s = text;
  if (!s.empty() && s[0] == '+') s.remove_prefix(1);
  T value{};
  bool finite = true;
  // YAML's spellings of infinity and not-a-number.
  for (const char* name :
       {".inf", ".Inf", ".INF", "-.inf", "-.Inf", "-.INF", ".nan", ".NaN", ".NAN"})
    if (s == name) finite = false;
  if (finite) {
    if (s.empty() || s[0] == '+') return fail(range, text, true);
    const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), value);
    if (end != s.data() + s.size()) return fail(range, text, true);
    if (ec == std::errc::result_out_of_range) {
      // from_chars leaves the value unset here; strtod (the program keeps the "C" locale, and
      // the syntax is already checked) tells overflow (1e999: never finite) from underflow
      // (1e-999: a number that rounds to zero).
      value = static_cast<T>(std::strtod(std::string(s).c_str(), nullptr));
    } else if (ec != std::errc()) {
      return fail(range, text, true);
    }
    if (!std::isfinite(value)) finite = false;
  }
  if (!finite) {
    ParsedNumber<T> r;
    const std::string b = range.bounds();
    r.error = "expects a finite float" + (b.empty() ? "" : " " + b) + ", got " + std::string(text);
    return r;
  }
  if (!range.contains(value)) return fail(range, text, false);
  return {value, ""};
}

}  // namespace

template <class T>
ParsedNumber<T> parse_number(std::string_view text, const ParamRange<T>& range) {
  if constexpr (std::is_integral_v<T>)
    return parse_integer(text, range);
  else
    return parse_float(text, range);
}

template ParsedNumber<int> parse_number(std::string_view, const ParamRange<int>&);
template ParsedNumber<int64_t> parse_number(std::string_view, const ParamRange<int64_t>&);
template ParsedNumber<uint64_t> parse_number(std::string_view, const ParamRange<uint64_t>&);
template ParsedNumber<double> parse_number(std::string_view, const ParamRange<double>&);

}  // namespace mapfbench
