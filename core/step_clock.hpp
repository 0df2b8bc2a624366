#pragma once
// The time of a step, t_k = k dt, as the exact decimal a user types: with
// dt = 0.06, step 30 is "1.8" (the product in doubles, 30 * 0.06, is
// 1.7999999999999998). dt is taken as the shortest decimal that round-trips
// (what the scenario file says, "0.06"), k dt is formed exactly in integers,
// and t_s() is the double nearest that decimal, so `t == 1.8` finds the row
// and a time read back from a CSV file equals the one the run used.
#include <cstdint>
#include <string>

namespace skyherd {

class StepClock {
 public:
  explicit StepClock(double dt_s);  // dt finite and > 0, else std::invalid_argument

  double t_s(std::int64_t step) const;           // step >= 0
  void append_t(std::string* out, std::int64_t step) const;
  std::string format_t(std::int64_t step) const;
  double dt_s() const { return dt_s_; }

 private:
  double dt_s_;
  // dt = mantissa * 10^-decimals exactly (decimals may be negative: 5e3).
  std::uint64_t mantissa_ = 0;
  int decimals_ = 0;
};

}  // namespace skyherd
