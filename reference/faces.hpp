// Face and edge bookkeeping of the oracles, from the reference tables (cell_tables.hpp):
// faces of 3D cells grouped by sorted node ids, boundary faces, unique edges. Plain C++.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "reference/cell_tables.hpp"

namespace nhmd::ref {

struct FaceRef {
  std::array<index_t, 4> key;  // sorted node ids, padded with invalid_index for a triangle
  index_t cell;
  std::uint8_t local;
  std::uint8_t size;
};

/// Node ids of a face in the cell's (outward) order; entry 3 is invalid_index for a triangle.
[[nodiscard]] std::array<index_t, 4> face_nodes(const MeshArrays& m, const FaceRef& f);

/// Faces of all 3D cells sorted by key; group g is faces[start[g] .. start[g+1]).
struct FaceGroups {
  std::vector<FaceRef> faces;
  std::vector<std::size_t> start;
  [[nodiscard]] std::size_t num_groups() const { return start.empty() ? 0 : start.size() - 1; }
};
[[nodiscard]] FaceGroups group_faces(const MeshArrays& m);

/// True if b is a with the opposite orientation (same nodes, reversed cyclic order).
[[nodiscard]] bool opposite_orientation(const std::array<index_t, 4>& a, const std::array<index_t, 4>& b, int size);

/// Faces of 3D cells that no other 3D cell shares (node-id matching), outward, in group order.
[[nodiscard]] std::vector<std::array<index_t, 4>> boundary_faces(const MeshArrays& m);

/// Triangles of a list of faces (quads split by quad_split), keeping the orientation.
[[nodiscard]] std::vector<std::array<index_t, 3>> triangulate(const std::vector<std::array<index_t, 4>>& faces);

/// Unique edges (sorted node pairs) of all cells.
[[nodiscard]] std::vector<std::array<index_t, 2>> unique_edges(const MeshArrays& m);

}  // namespace nhmd::ref
