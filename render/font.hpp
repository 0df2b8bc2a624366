#pragma once
// The overlay's bitmap font: 5x7 glyphs (plus a descender row) for
// printable ASCII (32..126), drawn for skyherd (render/font.cpp, as ASCII
// art) and under the project's licence. Each glyph sits in a 6x10 cell
// (1 px column gap, 2 px line gap).
#include <cstdint>
#include <string>

namespace skyherd::font {

inline constexpr int kGlyphW = 5;
inline constexpr int kGlyphH = 8;
inline constexpr int kCellW = 6;
inline constexpr int kCellH = 10;
inline constexpr int kFirst = 32;
inline constexpr int kLast = 126;

// Row `row` (0 = top) of character c: bit 4 is the leftmost column. Characters
// outside 32..126 are drawn as '?'.
std::uint8_t glyph_row(char c, int row);

// Width and height in pixels of a single line of text at a scale.
inline int text_width(const std::string& s, int scale) { return static_cast<int>(s.size()) * kCellW * scale; }
inline int line_height(int scale) { return kCellH * scale; }

}  // namespace skyherd::font
