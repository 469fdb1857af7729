// A kernel point of a pocket of the volume front (paper 3.3, step 2): the pocket is filled
// from one added point, which fills it validly only if the point sees every face from inside
// (it lies in the kernel, the intersection of the inner half-spaces of the face planes). This
// proposes the point: the centre of the largest ball inside those half-spaces (and the
// pocket's box), a small dense linear program solved in floating point by the simplex method.
// Floating point only proposes; the filler guard decides every cell made from it exactly.
#pragma once
#include <array>
#include <span>

#include "geometry/vec3.hpp"

namespace nhmd::insert {

struct KernelPoint {
  geo::Point3 point{};
  /// The radius of the ball: > 0 if the half-spaces have an interior (in floating point),
  /// <= 0 (how far the best point lies outside) if not.
  double depth = 0;
};

/// The Chebyshev centre of the inner half-spaces of `triangles` (outward, right-hand rule; a
/// degenerate triangle is skipped) within their bounding box. Deterministic.
[[nodiscard]] KernelPoint kernel_point(std::span<const std::array<geo::Point3, 3>> triangles);

}  // namespace nhmd::insert
