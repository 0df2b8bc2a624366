#include "core/step_clock.hpp"

#include <charconv>
#include <cmath>
#include <cstdlib>
#include <stdexcept>

namespace skyherd {

namespace {

using u128 = unsigned __int128;

// 10^0 .. 10^22, all exact in a double.
constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                             1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

std::string u128_digits(u128 x) {
  if (x == 0) return "0";
  std::string s;
  for (; x > 0; x /= 10) s.insert(s.begin(), static_cast<char>('0' + static_cast<int>(x % 10)));
  return s;
}

}  // namespace

StepClock::StepClock(double dt_s) : dt_s_(dt_s) {
  if (!(std::isfinite(dt_s) && dt_s > 0)) throw std::invalid_argument("StepClock: dt must be finite and > 0");
  // Shortest round-trip form in scientific notation: "6e-02", "1.25e+00".
  char buf[40];
  const auto res = std::to_chars(buf, buf + sizeof buf, dt_s, std::chars_format::scientific);
  const std::string s(buf, res.ptr);
  const size_t e = s.find('e');
  std::string digits;
  for (size_t i = 0; i < e; ++i)
    if (s[i] != '.') digits += s[i];
  const int exp10 = std::atoi(s.c_str() + e + 1);
  // value = digits * 10^(exp10 - (digits - 1))
  decimals_ = static_cast<int>(digits.size()) - 1 - exp10;
  mantissa_ = std::strtoull(digits.c_str(), nullptr, 10);
}

std::string StepClock::format_t(std::int64_t step) const {
  if (step < 0) throw std::invalid_argument("StepClock: negative step");
  u128 x = static_cast<u128>(mantissa_) * static_cast<u128>(step);
  int dec = decimals_;
  for (; dec < 0; ++dec) x *= 10;  // dt >= 10: whole numbers
  std::string d = u128_digits(x);
  if (dec == 0 || x == 0) return d;
  if (static_cast<int>(d.size()) <= dec) d.insert(0, static_cast<size_t>(dec) + 1 - d.size(), '0');
  d.insert(d.size() - static_cast<size_t>(dec), 1, '.');
  while (d.back() == '0') d.pop_back();
  if (d.back() == '.') d.pop_back();
  return d;
}

void StepClock::append_t(std::string* out, std::int64_t step) const { *out += format_t(step); }

double StepClock::t_s(std::int64_t step) const {
  if (step < 0) throw std::invalid_argument("StepClock: negative step");
  // Both operands exact and the division correctly rounded: the nearest
  // double to the decimal, without a string, while the product fits in 53 bits.
  const u128 x = static_cast<u128>(mantissa_) * static_cast<u128>(step);
  if (decimals_ >= 0 && decimals_ <= 22 && x < (static_cast<u128>(1) << 53))
    return static_cast<double>(static_cast<std::uint64_t>(x)) / kPow10[decimals_];
  return std::strtod(format_t(step).c_str(), nullptr);
}

}  // namespace skyherd
