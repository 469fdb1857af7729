#include "render/image.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace nhmd::render {

Image::Image(int width, int height, Rgb background) : width_(width), height_(height) {
  if (width < 1 || height < 1) throw std::invalid_argument("render::Image: width and height must be >= 1");
  data_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height) * 3);
  for (std::size_t k = 0; k < data_.size(); k += 3) {
    data_[k] = background.r;
    data_[k + 1] = background.g;
    data_[k + 2] = background.b;
  }
}

Rgb Image::at(int i, int j) const {
  if (i < 0 || j < 0 || i >= width_ || j >= height_) throw std::out_of_range("render::Image::at: outside the picture");
  const std::size_t k = (static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i)) * 3;
  return {data_[k], data_[k + 1], data_[k + 2]};
}

void Image::set(int i, int j, Rgb c) {
  if (i < 0 || j < 0 || i >= width_ || j >= height_) return;
  const std::size_t k = (static_cast<std::size_t>(j) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(i)) * 3;
  data_[k] = c.r;
  data_[k + 1] = c.g;
  data_[k + 2] = c.b;
}

void Image::fill_convex_polygon(std::span<const std::array<double, 2>> p, Rgb c) {
  if (p.size() < 3) return;
  double ymin = p[0][1], ymax = p[0][1];
  for (const auto& q : p) ymin = std::min(ymin, q[1]), ymax = std::max(ymax, q[1]);
  // Rows whose centre y = j + 0.5 lies in [ymin, ymax).
  const int j0 = std::max(0, static_cast<int>(std::ceil(ymin - 0.5)));
  const int j1 = std::min(height_ - 1, static_cast<int>(std::ceil(ymax - 0.5)) - 1);
  for (int j = j0; j <= j1; ++j) {
    const double y = j + 0.5;
    double xl = INFINITY, xr = -INFINITY;
    for (std::size_t e = 0; e < p.size(); ++e) {
      const auto& a = p[e];
      const auto& b = p[(e + 1) % p.size()];
      // Half-open in y on each edge, so a vertex row is counted once per side.
      if ((a[1] <= y && y < b[1]) || (b[1] <= y && y < a[1])) {
        const double x = a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]);
        xl = std::min(xl, x);
        xr = std::max(xr, x);
      }
    }
    if (!(xl < xr)) continue;
    // Columns whose centre x = i + 0.5 lies in [xl, xr).
    const int i0 = std::max(0, static_cast<int>(std::ceil(xl - 0.5)));
    const int i1 = std::min(width_ - 1, static_cast<int>(std::ceil(xr - 0.5)) - 1);
    for (int i = i0; i <= i1; ++i) set(i, j, c);
  }
}

void Image::draw_line(std::array<double, 2> a, std::array<double, 2> b, Rgb c) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const double len = std::max(std::abs(dx), std::abs(dy));
  // Far outside coordinates are clipped by set(); cap the step count so a huge line is cheap.
  const int steps = static_cast<int>(std::min(std::ceil(len), 1e5));
  for (int s = 0; s <= steps; ++s) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(s) / steps;
    set(static_cast<int>(std::floor(a[0] + t * dx)), static_cast<int>(std::floor(a[1] + t * dy)), c);
  }
}

void Image::draw_thick_line(std::array<double, 2> a, std::array<double, 2> b, int width, Rgb c) {
  const double dx = b[0] - a[0], dy = b[1] - a[1];
  const int steps = static_cast<int>(std::min(std::ceil(std::max(std::abs(dx), std::abs(dy))), 1e5));
  const int lo = -(width / 2), hi = lo + width;
  for (int s = 0; s <= steps; ++s) {
    const double t = steps == 0 ? 0.0 : static_cast<double>(s) / steps;
    const int i = static_cast<int>(std::floor(a[0] + t * dx)), j = static_cast<int>(std::floor(a[1] + t * dy));
    fill_rect(i + lo, j + lo, i + hi, j + hi, c);
  }
}

void Image::fill_rect(int x0, int y0, int x1, int y1, Rgb c) {
  for (int j = std::max(0, y0); j < std::min(height_, y1); ++j)
    for (int i = std::max(0, x0); i < std::min(width_, x1); ++i) set(i, j, c);
}

void Image::draw_rect(int x0, int y0, int x1, int y1, Rgb c) {
  if (x1 <= x0 || y1 <= y0) return;
  for (int i = x0; i < x1; ++i) set(i, y0, c), set(i, y1 - 1, c);
  for (int j = y0; j < y1; ++j) set(x0, j, c), set(x1 - 1, j, c);
}

}  // namespace nhmd::render
