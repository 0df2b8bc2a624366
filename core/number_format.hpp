#pragma once
// Numbers written so they read back exactly: the shortest decimal that
// round-trips (std::to_chars), e.g. 0.06 stays "0.06".
#include <string>

namespace skyherd {

void append_number(std::string* out, double x);
std::string format_number(double x);

}  // namespace skyherd
