// Overlap of cells that share node ids: do two triangles/segments of one mesh intersect
// anywhere else than in what their shared nodes span? Exact, built on geometry/intersect.hpp.
// Used to remove target cells that touch the tool (paper 3.1) and to self-check the filler.
#pragma once
#include <array>

#include "geometry/vec3.hpp"
#include "mesh/index.hpp"

namespace nhmd::geo {

/// A triangle (size 3) or a segment (size 2) with node ids of one common numbering: two
/// simplices that share an id share that point, and contact there is allowed.
struct IdSimplex {
  int size = 3;
  std::array<index_t, 3> ids{};
  std::array<Point3, 3> p{};
};

/// True if s and t intersect anywhere else than in the sub-simplex spanned by their shared
/// ids: a fold (two triangles on one edge, coplanar, apexes on the same side), a crossing, a
/// touch at a point that is not a shared node. Identical simplices overlap. Neither may be
/// degenerate (collinear triangle, zero-length segment): check with collinear() first.
[[nodiscard]] bool improper_intersection(const IdSimplex& s, const IdSimplex& t);

}  // namespace nhmd::geo
