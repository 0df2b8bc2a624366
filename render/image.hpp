#pragma once
// A frame in memory: RGBA, 8 bits per channel, rows top to bottom, tightly
// packed (width * 4 bytes per row).
#include <cstddef>
#include <cstdint>
#include <vector>

namespace skyherd {

struct ImageView {
  int width = 0, height = 0;
  const std::uint8_t* rgba = nullptr;

  const std::uint8_t* pixel(int x, int y) const {
    return rgba + (static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x)) * 4;
  }
  std::size_t bytes() const { return static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 4; }
};

struct Image {
  int width = 0, height = 0;
  std::vector<std::uint8_t> rgba;

  ImageView view() const { return {width, height, rgba.data()}; }
  static Image copy_of(const ImageView& v) {
    Image im;
    im.width = v.width;
    im.height = v.height;
    im.rgba.assign(v.rgba, v.rgba + v.bytes());
    return im;
  }
};

}  // namespace skyherd
