#include "core/number_parse.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <type_traits>

#include "core/errors.hpp"

namespace skyherd {
namespace {

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::size_t skip_digits(std::string_view t, std::size_t i) {
  while (i < t.size() && is_digit(t[i])) ++i;
  return i;
}

bool equals_lower(std::string_view t, std::string_view lower) {
  if (t.size() != lower.size()) return false;
  for (std::size_t i = 0; i < t.size(); ++i)
    if (std::tolower(static_cast<unsigned char>(t[i])) != lower[i]) return false;
  return true;
}

bool is_non_finite_word(std::string_view t) {
  if (t == ".nan" || t == ".NaN" || t == ".NAN") return true;
  if (!t.empty() && (t[0] == '+' || t[0] == '-')) t.remove_prefix(1);
  return t == ".inf" || t == ".Inf" || t == ".INF" || equals_lower(t, "inf") ||
         equals_lower(t, "infinity") || equals_lower(t, "nan");
}

// Without a leading '+' (std::from_chars takes '-' only).
std::string_view unsigned_part(std::string_view t) {
  return !t.empty() && t[0] == '+' ? t.substr(1) : t;
}

}  // namespace

const char* const kSeedAllowed = "an integer from 0 to 18446744073709551615";

NumberSyntax number_syntax(std::string_view t) {
  if (is_non_finite_word(t)) return NumberSyntax::NonFinite;
  std::size_t i = (!t.empty() && (t[0] == '+' || t[0] == '-')) ? 1 : 0;
  const std::size_t int_end = skip_digits(t, i);
  std::size_t end = int_end;
  const bool has_dot = end < t.size() && t[end] == '.';
  if (has_dot) end = skip_digits(t, end + 1);
  const bool int_digits = int_end > i, frac_digits = has_dot && end > int_end + 1;
  if (!int_digits && !frac_digits) return NumberSyntax::None;
  const bool has_exp = end < t.size() && (t[end] == 'e' || t[end] == 'E');
  if (has_exp) {
    std::size_t j = end + 1;
    if (j < t.size() && (t[j] == '+' || t[j] == '-')) ++j;
    end = skip_digits(t, j);
    if (end == j) return NumberSyntax::None;
  }
  if (end != t.size()) return NumberSyntax::None;
  return has_dot || has_exp ? NumberSyntax::Real : NumberSyntax::Integer;
}

NumberStatus parse_real(std::string_view text, double* out) {
  const NumberSyntax syn = number_syntax(text);
  if (syn == NumberSyntax::None) return NumberStatus::NotANumber;
  if (syn == NumberSyntax::NonFinite) return NumberStatus::NotFinite;
  const std::string_view t = unsigned_part(text);
  double x = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), x);
  // The grammar is a subset of from_chars' (which also reads "5." and ".5").
  if (res.ec == std::errc::result_out_of_range || !std::isfinite(x)) return NumberStatus::OutOfRange;
  if (res.ec != std::errc() || res.ptr != t.data() + t.size()) return NumberStatus::NotANumber;
  *out = x;
  return NumberStatus::Ok;
}

namespace {

// A decimal integer of type T (from_chars rejects a '-' for unsigned T: out of range).
template <class T>
NumberStatus parse_whole(std::string_view text, T* out) {
  const NumberSyntax syn = number_syntax(text);
  if (syn == NumberSyntax::NonFinite) return NumberStatus::NotFinite;
  if (syn != NumberSyntax::Integer) return NumberStatus::NotANumber;
  if (std::is_unsigned_v<T> && text[0] == '-') return NumberStatus::OutOfRange;
  const std::string_view t = unsigned_part(text);
  T x = 0;
  const auto res = std::from_chars(t.data(), t.data() + t.size(), x);
  if (res.ec != std::errc() || res.ptr != t.data() + t.size()) return NumberStatus::OutOfRange;
  *out = x;
  return NumberStatus::Ok;
}

}  // namespace

NumberStatus parse_integer(std::string_view text, std::int64_t* out) { return parse_whole(text, out); }

NumberStatus parse_unsigned(std::string_view text, std::uint64_t* out) { return parse_whole(text, out); }

std::uint64_t parse_seed(std::string_view text, const std::string& key) {
  std::uint64_t x = 0;
  switch (parse_unsigned(text, &x)) {
    case NumberStatus::Ok:
      return x;
    case NumberStatus::OutOfRange:
      throw InputError("", 0, 0, key, excerpt(text) + " is out of range", kSeedAllowed);
    default:
      throw InputError("", 0, 0, key,
                       text.empty() ? "expected a seed, got nothing"
                                    : "expected a seed, got '" + excerpt(text) + "'",
                       kSeedAllowed);
  }
}

}  // namespace skyherd
