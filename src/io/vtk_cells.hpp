// VTK cell types and node orders, shared by the legacy .vtk and the XML .vtu readers/writers.
// VTK orders nodes as Gmsh (our internal order) except the wedge: {0,2,1,3,5,4} either way.
// Read policy: the 7 linear types; pixel (8) and voxel (11) become quad and hexahedron;
// VTK_VERTEX (1) cells are dropped (Gmsh and meshio write them for physical points, and nhmd has
// no point cells); the second-order types 21-34 (quadratic edge ... biquadratic triangle) become
// the linear cell of their corners (VTK lists them first, in the linear type's order) with
// ReadOptions::linear (io/high_order.hpp) and are rejected without it, naming --linear; every
// other type id is rejected with InputError. The second-order wedges (26, 31, 32) keep their
// corners in our order, not vtkWedge's: VTK 9.1's vtkCellValidator finds a quadratic wedge whose
// corners are in Gmsh's order valid and the {0,2,1,3,5,4} one "faces oriented incorrectly" (the
// opposite of its linear wedge, whatever vtkQuadraticWedge.h says), and Gmsh 4.8 writes them so.
#pragma once
#include <array>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "io/high_order.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::io {

inline constexpr int vtk_vertex_id = 1;

/// Human name of a VTK cell type id for messages ("quadratic triangle", "unknown").
[[nodiscard]] std::string_view vtk_cell_type_name(std::int64_t id);

/// Number of nodes a VTK cell of type `id` must have if nhmd reads it (vertex: 1), or -1 if
/// nhmd does not read that type.
[[nodiscard]] int vtk_cell_node_count(std::int64_t id);

/// A second-order VTK type (21-34) nhmd reads with --linear: its node count and the VTK id of
/// the linear type of its first nodes (its corners).
struct VtkHighOrder {
  int nodes = 0;
  int linear = 0;
};
[[nodiscard]] std::optional<VtkHighOrder> vtk_high_order(std::int64_t id);

/// The nodes a VTK cell of type `id` lists in the file: vtk_cell_node_count(), or the
/// second-order count when `linear`; -1 if nhmd does not read it so.
[[nodiscard]] int vtk_file_node_count(std::int64_t id, bool linear);

/// Throws InputError("<where>VTK cell type N (name) is not supported ...", or "... is second
/// order: ... --linear ..." for a second-order type without `linear`) unless nhmd reads VTK
/// type `id`.
void check_vtk_cell_type(std::int64_t id, const std::string& where, bool linear = false);

/// Appends a cell given in VTK order to `m` in internal order. Returns false (and appends
/// nothing) for a VTK_VERTEX. A second-order cell is appended as its linear corner cell and its
/// other nodes given to `linearizer` when it is enabled. Throws InputError prefixed by `where`
/// for an unsupported type (second order without an enabled linearizer) or a wrong node count.
/// Node indices are not checked here.
bool append_vtk_cell(MeshArrays& m, std::int64_t vtk_type, std::span<const index_t> vtk_nodes, const std::string& where,
                     Linearizer* linearizer = nullptr);

/// The file ids of a VTK or VTU mesh (MeshArrays::file_ids): 0-based point ids, 0-based cell
/// ids of the file (they skip the dropped VTK_VERTEX cells: kept[i] says whether file cell i
/// became a cell of `m`). `format`: "VTK" or "VTU".
void set_vtk_file_ids(MeshArrays& m, const std::vector<bool>& kept, const std::string& format);

/// Nodes of cell `c` in VTK order; returns the node count.
int vtk_cell_nodes(const MeshArrays& m, std::size_t c, std::array<index_t, 8>& out);

/// Cell-data and array names are one token in legacy VTK: percent-encode blanks, '%' and
/// control characters on write (as VTK 9 does), decode on read.
[[nodiscard]] std::string vtk_encode_name(std::string_view name);
[[nodiscard]] std::string vtk_decode_name(std::string_view token);

}  // namespace nhmd::io
