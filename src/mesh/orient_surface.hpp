// `nhmd orient`: makes the 2D cells of a mesh follow the orientation rule
// (mesh/surface_orientation.hpp, README "Orientation") and gives each closed component a
// positive enclosed volume, decided exactly.
//
// - A component is a set of 2D cells connected across manifold edges (edges exactly two 2D
//   cells use); a non-manifold edge does not connect (two closed shells touching along an
//   edge are two components).
// - Within a component, the orientation of its first cell (in mesh order) is propagated across
//   its manifold edges, so that the two cells of each traverse it in opposite directions. A
//   component where that meets itself with the wrong sign (a Moebius strip) is non_orientable.
// - A component is closed when every edge is used as often in each direction by its own cells
//   (after the propagation); then its enclosed volume is well defined (it does not depend on
//   the fixed point) and its sign decides: 6V = sum over its triangles (quads split by
//   mesh/cell_type.hpp's quad_split) of det(a - o, b - o, c - o), o the first node of its first
//   cell, summed in floating point with a proved error bound and, where the bound does not
//   decide, exactly in GMP rationals. Negative: every cell of it is reversed. Zero (a flat,
//   doubled sheet): zero_volume.
// - A component that is not closed is open (an edge used an odd number of times by its cells)
//   or unbalanced (every edge used evenly, but a non-manifold edge more often in one direction):
//   it has no inside, so it is made consistent keeping the orientation of the majority of its
//   cells (on a tie, its first cell's), and reported.
// - Reversing a cell keeps its first node: (a b c) -> (a c b), (a b c d) -> (a d c b). Cell
//   data, point data, file numbering, 3D and 1D cells are kept as they are.
#pragma once
#include <cstddef>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "mesh/surface_orientation.hpp"

namespace nhmd {

struct OrientComponent {
  enum class Kind { closed, open, unbalanced, non_orientable, zero_volume };
  Kind kind = Kind::closed;
  index_t first_cell = 0;     // its first 2D cell, position in the mesh's cell order
  std::size_t cells = 0;      // its 2D cells
  std::size_t reversed = 0;   // of them, reversed
  std::size_t odd_edges = 0;  // edges its cells use an odd number of times (open)
  SurfaceEdge witness;        // open: an open edge; unbalanced: an unbalanced edge; non_orientable: the
                              // manifold edge where the propagation met itself (node ids)
};

struct OrientResult {
  MeshArrays mesh;  // the input with the 2D cells reversed as decided (unchanged where !ok())
  std::vector<OrientComponent> components;  // in order of their first cell
  std::size_t reversed = 0;                 // cells reversed in all
  /// Every component could be oriented (none non_orientable or zero_volume).
  [[nodiscard]] bool ok() const;
};

[[nodiscard]] const char* kind_name(OrientComponent::Kind k);

/// Orients the 2D cells of `mesh` by the rules above. Exact (node ids and exact signs).
[[nodiscard]] OrientResult orient_surface(const MeshArrays& mesh);

/// The exact sign of six times the volume enclosed by `triangles` (ids into `points`), seen from
/// `o` (sum of det(a - o, b - o, c - o)): +1, 0 or -1. For a closed, consistently oriented set of
/// triangles it does not depend on o.
[[nodiscard]] int enclosed_volume_sign(const std::vector<std::array<double, 3>>& points,
                                       const std::vector<std::array<index_t, 3>>& triangles,
                                       const std::array<double, 3>& o);

}  // namespace nhmd
