#include "core/text.hpp"

#include <cstdio>

namespace skyherd {

Utf8Char decode_utf8(std::string_view t, std::size_t i) {
  const auto byte = [&](std::size_t k) { return static_cast<unsigned char>(t[k]); };
  const unsigned char b0 = byte(i);
  if (b0 < 0x80) return {b0, 1};
  std::size_t n = 0;
  char32_t c = 0, min = 0;
  if ((b0 & 0xE0) == 0xC0) n = 2, c = b0 & 0x1F, min = 0x80;
  else if ((b0 & 0xF0) == 0xE0) n = 3, c = b0 & 0x0F, min = 0x800;
  else if ((b0 & 0xF8) == 0xF0) n = 4, c = b0 & 0x07, min = 0x10000;
  else return {};
  if (i + n > t.size()) return {};
  for (std::size_t k = 1; k < n; ++k) {
    if ((byte(i + k) & 0xC0) != 0x80) return {};
    c = (c << 6) | (byte(i + k) & 0x3F);
  }
  if (c < min || c > 0x10FFFF || (c >= 0xD800 && c <= 0xDFFF)) return {};
  return {c, n};
}

bool is_printable(char32_t c) {
  return c == 0x09 || c == 0x0A || c == 0x0D || (c >= 0x20 && c <= 0x7E) || c == 0x85 ||
         (c >= 0xA0 && c <= 0xD7FF) || (c >= 0xE000 && c <= 0xFFFD) ||
         (c >= 0x10000 && c <= 0x10FFFF);
}

std::optional<BadCharacter> find_bad_character(std::string_view text) {
  int line = 1, column = 1, offset = 0;
  for (std::size_t i = 0; i < text.size();) {
    const Utf8Char ch = decode_utf8(text, i);
    char buf[48];
    if (ch.length == 0) {
      std::snprintf(buf, sizeof buf, "invalid UTF-8 byte 0x%02X",
                    static_cast<unsigned char>(text[i]));
      return BadCharacter{line, column, offset, buf};
    }
    if (!is_printable(ch.code)) {
      if (ch.code == 0)
        std::snprintf(buf, sizeof buf, "NUL character");
      else
        std::snprintf(buf, sizeof buf, "control character U+%04X", static_cast<unsigned>(ch.code));
      return BadCharacter{line, column, offset, buf};
    }
    if (ch.code == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    i += ch.length;
    ++offset;
  }
  return std::nullopt;
}

}  // namespace skyherd
