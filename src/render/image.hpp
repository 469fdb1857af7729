// An RGB picture in memory (8 bits per channel, rows top to bottom) and the drawing it needs
// for the cross-section pictures: filled convex polygons, lines, rectangles. Integer pixels,
// pixel (i, j) covers [i, i+1) x [j, j+1); every operation clips to the picture.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <vector>

namespace nhmd::render {

struct Rgb {
  std::uint8_t r = 0, g = 0, b = 0;
  friend bool operator==(const Rgb&, const Rgb&) = default;
};

class Image {
 public:
  /// width, height >= 1; every pixel starts as `background`.
  Image(int width, int height, Rgb background);
  [[nodiscard]] int width() const { return width_; }
  [[nodiscard]] int height() const { return height_; }
  /// The pixel at column i, row j (0 <= i < width, 0 <= j < height).
  [[nodiscard]] Rgb at(int i, int j) const;
  void set(int i, int j, Rgb c);  // ignored outside the picture
  /// The bytes, row after row, 3 per pixel (r, g, b).
  [[nodiscard]] std::span<const std::uint8_t> bytes() const { return data_; }

  /// Fills the pixels whose centres lie in the convex polygon `p` (pixel coordinates, either
  /// orientation), half-open on its right and lower edges so that polygons sharing an edge
  /// cover each pixel once. Fewer than 3 corners, or no area: nothing.
  void fill_convex_polygon(std::span<const std::array<double, 2>> p, Rgb c);
  /// A 1-pixel line from a to b (pixel coordinates; both ends drawn).
  void draw_line(std::array<double, 2> a, std::array<double, 2> b, Rgb c);
  /// A line `width` pixels thick (a width x width square stamped along it).
  void draw_thick_line(std::array<double, 2> a, std::array<double, 2> b, int width, Rgb c);
  /// The pixels [x0, x1) x [y0, y1).
  void fill_rect(int x0, int y0, int x1, int y1, Rgb c);
  /// The 1-pixel outline of [x0, x1) x [y0, y1).
  void draw_rect(int x0, int y0, int x1, int y1, Rgb c);

 private:
  int width_, height_;
  std::vector<std::uint8_t> data_;
};

}  // namespace nhmd::render
