#pragma once
// PNG files through libpng: RGBA, 8 bits per channel.
#include <string>

#include "render/image.hpp"

namespace skyherd {

// Writes the image; compression 0 (none, fastest) .. 9 (smallest).
// Throws RenderError naming the file.
void write_png(const std::string& path, const ImageView& image, int compression = 3);

// Reads a PNG as RGBA (grey, palette and RGB are expanded; 16-bit is
// stripped to 8). Throws RenderError naming the file.
Image read_png(const std::string& path);

}  // namespace skyherd
