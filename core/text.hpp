#pragma once
// What text input may hold: UTF-8, printable (YAML 1.2's c-printable set).
// Used before any YAML is parsed (scenarios, sweeps, overrides) and by
// messages that echo input (excerpt(), core/errors.hpp).
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>

namespace skyherd {

// The code point of the UTF-8 sequence at text[i] and its length in bytes;
// length 0 when the bytes there are not valid UTF-8 (bad lead or continuation
// byte, overlong form, surrogate, beyond U+10FFFF, cut short).
struct Utf8Char {
  char32_t code = 0;
  std::size_t length = 0;
};
Utf8Char decode_utf8(std::string_view text, std::size_t i);

// YAML 1.2 c-printable: tab, line feed, carriage return, U+0020..U+007E,
// U+0085, U+00A0..U+D7FF, U+E000..U+FFFD, U+10000..U+10FFFF.
bool is_printable(char32_t c);

// The first character that text must not hold, with its 1-based line and
// column (in characters) and what it is ("control character U+0001",
// "invalid UTF-8 byte 0xFF", "NUL character"); nullopt when all is well.
struct BadCharacter {
  int line = 1;
  int column = 1;
  int offset = 0;  // characters before it
  std::string what;
};
std::optional<BadCharacter> find_bad_character(std::string_view text);

}  // namespace skyherd
