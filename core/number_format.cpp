#include "core/number_format.hpp"

#include <charconv>

namespace skyherd {

void append_number(std::string* out, double x) {
  char buf[32];
  const auto res = std::to_chars(buf, buf + sizeof buf, x);
  out->append(buf, res.ptr);
}

std::string format_number(double x) {
  std::string s;
  append_number(&s, x);
  return s;
}

}  // namespace skyherd
