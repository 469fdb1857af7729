// PNG encoding of an Image: 8-bit RGB, no interlace, every row with filter 0, one IDAT chunk
// of zlib-deflated data (level 9), each chunk with its CRC-32 (PNG specification, 2nd ed.).
// The same image gives the same bytes (for the zlib that is linked).
#pragma once
#include <string>

#include "render/image.hpp"

namespace nhmd::render {

/// The PNG file of `image`, byte for byte.
[[nodiscard]] std::string encode_png(const Image& image);

/// Writes encode_png(image) to `path` atomically (a temporary name, then renamed).
void write_png(const std::string& path, const Image& image);

}  // namespace nhmd::render
