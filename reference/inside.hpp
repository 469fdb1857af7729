// Inside oracles: where a point lies with respect to a tool's closed surface, decided twice
// and independently: CGAL Side_of_triangle_mesh (exact predicates, AABB tree) and TetGen
// (tetrahedralize the surface in a box, flood the tets, locate the point with orient3d).
#pragma once
#include <array>
#include <memory>
#include <span>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

enum class Side { outside = 0, inside = 1, boundary = 2 };
[[nodiscard]] const char* side_name(Side s);

struct Surface {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<index_t, 3>> triangles;
};

/// The tool's closed surface: the boundary faces of its 3D cells if it has any (volume tool),
/// else its 2D cells; quads split along the diagonal through the smallest node id. Only the
/// nodes the triangles use are kept. Throws InputError if there are no faces.
[[nodiscard]] Surface tool_surface(const MeshArrays& tool);

/// CGAL Side_of_triangle_mesh on the surface. Throws InputError if it is not a closed
/// 2-manifold (CGAL's precondition).
class CgalInside {
 public:
  explicit CgalInside(const Surface& s);
  ~CgalInside();
  [[nodiscard]] Side side(const std::array<double, 3>& p) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// TetGen's opinion: the surface and an enclosing box (twice its size) tetrahedralized with
/// `-pYM` (surface preserved, nothing merged); tets classified by the parity of the surface
/// faces crossed from the box; a point is located among the tets containing it (exact
/// orient3d): all on one side gives that side, tets on both sides give "boundary".
class TetgenInside {
 public:
  explicit TetgenInside(const Surface& s);
  ~TetgenInside();
  [[nodiscard]] Side side(const std::array<double, 3>& p) const;
  [[nodiscard]] std::size_t num_tets() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Asks both oracles about every point; a disagreement is a violation ("inside_disagreement",
/// with the point and both answers). Measures: points, inside, outside, boundary (CGAL's).
[[nodiscard]] Verdict compare_inside(const Surface& s, std::span<const std::array<double, 3>> points);

}  // namespace nhmd::ref
