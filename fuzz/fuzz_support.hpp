#pragma once
// What the fuzz targets share: the only exception a reader may throw on bad
// input is InputError; anything else (another exception, a crash, a sanitizer
// report, a timeout, running out of memory) is a finding.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <string>

#include "core/errors.hpp"

namespace skyherd::fuzz {

// Calls f(); InputError is the expected outcome of bad input, any other
// exception aborts (libFuzzer then saves the input).
template <class F>
void expect_only_input_errors(const char* what, F&& f) {
  try {
    f();
  } catch (const InputError& e) {
    // A message must be one line: a control character from the input would
    // garble the terminal (excerpt() escapes them).
    const std::string m = e.what();
    for (const char c : m)
      if (static_cast<unsigned char>(c) < 0x20 && c != '\t') {
        std::fprintf(stderr, "%s: control character in the message: %s\n", what, m.c_str());
        std::abort();
      }
  } catch (const std::exception& e) {
    std::fprintf(stderr, "%s: unexpected %s\n", what, e.what());
    std::abort();
  }
}

}  // namespace skyherd::fuzz
