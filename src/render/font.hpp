// A built-in 5x7 bitmap font (printable ASCII, 32..126; g j p q y with two rows below the
// baseline) for the labels of the pictures, so that rendering needs no font files. Each glyph
// cell is 6x10 units (one column of spacing, descenders, one row of spacing) at scale 1; other
// characters draw as '?'.
#pragma once
#include <string_view>

#include "render/image.hpp"

namespace nhmd::render {

inline constexpr int glyph_advance = 6;  // units per character, times the scale
inline constexpr int glyph_height = 10;

/// Width in pixels of `text` drawn at `scale`.
[[nodiscard]] int text_width(std::string_view text, int scale);
/// Draws `text` with its top-left corner at pixel (x, y), each font unit a scale x scale block.
void draw_text(Image& image, int x, int y, std::string_view text, int scale, Rgb colour);

}  // namespace nhmd::render
