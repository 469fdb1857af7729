// Inside oracles: where a point lies with respect to a tool's closed surface, decided twice
// and independently: CGAL Side_of_triangle_mesh (exact predicates, AABB tree) and TetGen
// (tetrahedralize the surface in a box, flood the tets, locate the point with orient3d).
#pragma once
#include <array>
#include <memory>
#include <optional>
#include <span>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

enum class Side { outside = 0, inside = 1, boundary = 2 };
[[nodiscard]] const char* side_name(Side s);

/// A warped quad of the tool's surface (its four corners not coplanar). The warped-quad rule
/// (README "The warped-quad rule"): the region between its two triangulations, which is the
/// tet of its four corners and holds the bilinear face, counts as tool: a point strictly
/// inside it is inside, a point on it (on either triangulation) is on the boundary, and a cell
/// that is not a tool cell must not reach into it, unless that quad is one of the cell's own
/// faces (a filler on the tool's face meets the tool across it). Tool against target only.
struct Sliver {
  std::array<std::array<double, 3>, 4> p;  // the quad's corners, in its order
  std::array<double, 3> lo, hi;            // their box
};

struct Surface {
  std::vector<std::array<double, 3>> points;
  std::vector<std::array<index_t, 3>> triangles;
  std::vector<Sliver> slivers;  // the warped quads, sorted by lo[0]
  double sliver_max_dx = 0;     // the largest hi[0] - lo[0] among them
};

/// The tool's closed surface: the boundary faces of its 3D cells if it has any (volume tool),
/// else its 2D cells; quads split along the diagonal through the smallest node id, and the
/// warped ones kept as slivers (CGAL's exact orientation decides "warped"). Only the nodes the
/// triangles use are kept. Throws InputError if there are no faces.
[[nodiscard]] Surface tool_surface(const MeshArrays& tool);

/// The warped-quad rule for point p, with the oracle's own exact orientation `orient` (the sign
/// of det(b - a, c - a, d - a)): inside if p is strictly inside a sliver's tet, boundary if it
/// lies on one (on either triangulation of the quad), else nullopt (the surface decides).
using OrientFn = int (*)(const std::array<double, 3>&, const std::array<double, 3>&, const std::array<double, 3>&,
                         const std::array<double, 3>&);
[[nodiscard]] std::optional<Side> sliver_side(const Surface& s, const std::array<double, 3>& p, OrientFn orient);

/// CGAL Side_of_triangle_mesh on the surface, after the warped-quad rule (CGAL orientation).
/// Throws InputError if it is not a closed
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
/// orient3d): all on one side gives that side, tets on both sides give "boundary". The
/// warped-quad rule first (TetGen's orient3d).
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
/// with the point and both answers). Tallies: points, inside, outside, boundary (CGAL's), tetgen_tets.
[[nodiscard]] Verdict compare_inside(const Surface& s, std::span<const std::array<double, 3>> points);

}  // namespace nhmd::ref
