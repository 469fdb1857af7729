// The seven cell types of NHMD in the paper's order, and one constexpr descriptor table each.
// This is the only place in src/ that knows a node order: everything else asks these tables.
//
// Internal node order (documented in README "Node order"): Gmsh's, for every type. It equals
// VTK's except for the prism, whose VTK order is {0,2,1,3,5,4} of ours (and vice versa). For a
// cell of positive volume the first face's nodes (0,1,2[,3]) turn counter-clockwise seen from
// the rest of the cell, i.e. det(p1-p0, p2-p0, p_apex-p0) > 0, and every local face below is
// listed with its normal (right-hand rule) pointing out of the cell.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace nhmd {

/// Paper order: Num_Elements[0..6] counts hexahedra, prisms, pyramids, tetrahedra,
/// quadrilaterals, triangles, lines.
enum class CellType : std::uint8_t { hexahedron = 0, prism = 1, pyramid = 2, tetrahedron = 3,
                                     quadrilateral = 4, triangle = 5, line = 6 };
inline constexpr int num_cell_types = 7;
inline constexpr std::array<CellType, 7> all_cell_types = {
    CellType::hexahedron, CellType::prism, CellType::pyramid, CellType::tetrahedron,
    CellType::quadrilateral, CellType::triangle, CellType::line};

struct LocalFace {
  std::uint8_t size = 0;                 // 3 or 4 nodes
  std::array<std::uint8_t, 4> nodes{};   // local node indices, outward for a positive cell
};

struct CellDescriptor {
  CellType type;
  std::string_view name;                 // nhmd/meshio name: hexahedron, wedge, ...
  int dimension;
  std::uint8_t num_nodes;
  std::uint8_t num_edges;
  std::uint8_t num_faces;                // 3D: bounding faces; 2D: 1 (the cell itself); line: 0
  std::array<std::array<std::uint8_t, 2>, 12> edges{};
  std::array<LocalFace, 6> faces{};
  /// For each local edge, the local faces that contain it (3D: two; 2D: face 0; line: none).
  std::array<std::array<std::uint8_t, 2>, 12> edge_faces{};
  std::uint8_t faces_per_edge;           // 2, 1 or 0
};

namespace detail {
inline constexpr std::uint8_t X = 0xFF;
inline constexpr CellDescriptor kDescriptors[7] = {
    {CellType::hexahedron, "hexahedron", 3, 8, 12, 6,
     {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {4, 5}, {5, 6}, {6, 7}, {7, 4}, {0, 4}, {1, 5}, {2, 6}, {3, 7}}},
     {{{4, {0, 3, 2, 1}}, {4, {4, 5, 6, 7}}, {4, {0, 1, 5, 4}}, {4, {1, 2, 6, 5}}, {4, {2, 3, 7, 6}},
       {4, {3, 0, 4, 7}}}},
     {{{0, 2}, {0, 3}, {0, 4}, {0, 5}, {1, 2}, {1, 3}, {1, 4}, {1, 5}, {2, 5}, {2, 3}, {3, 4}, {4, 5}}},
     2},
    {CellType::prism, "wedge", 3, 6, 9, 5,
     {{{0, 1}, {1, 2}, {2, 0}, {3, 4}, {4, 5}, {5, 3}, {0, 3}, {1, 4}, {2, 5}}},
     {{{3, {0, 2, 1, X}}, {3, {3, 4, 5, X}}, {4, {0, 1, 4, 3}}, {4, {1, 2, 5, 4}}, {4, {2, 0, 3, 5}}}},
     {{{0, 2}, {0, 3}, {0, 4}, {1, 2}, {1, 3}, {1, 4}, {2, 4}, {2, 3}, {3, 4}}},
     2},
    {CellType::pyramid, "pyramid", 3, 5, 8, 5,
     {{{0, 1}, {1, 2}, {2, 3}, {3, 0}, {0, 4}, {1, 4}, {2, 4}, {3, 4}}},
     {{{4, {0, 3, 2, 1}}, {3, {0, 1, 4, X}}, {3, {1, 2, 4, X}}, {3, {2, 3, 4, X}}, {3, {3, 0, 4, X}}}},
     {{{0, 1}, {0, 2}, {0, 3}, {0, 4}, {1, 4}, {1, 2}, {2, 3}, {3, 4}}},
     2},
    {CellType::tetrahedron, "tetra", 3, 4, 6, 4,
     {{{0, 1}, {1, 2}, {2, 0}, {0, 3}, {1, 3}, {2, 3}}},
     {{{3, {0, 2, 1, X}}, {3, {0, 1, 3, X}}, {3, {1, 2, 3, X}}, {3, {2, 0, 3, X}}}},
     {{{0, 1}, {0, 2}, {0, 3}, {1, 3}, {1, 2}, {2, 3}}},
     2},
    {CellType::quadrilateral, "quad", 2, 4, 4, 1,
     {{{0, 1}, {1, 2}, {2, 3}, {3, 0}}},
     {{{4, {0, 1, 2, 3}}}},
     {{{0, X}, {0, X}, {0, X}, {0, X}}},
     1},
    {CellType::triangle, "triangle", 2, 3, 3, 1,
     {{{0, 1}, {1, 2}, {2, 0}}},
     {{{3, {0, 1, 2, X}}}},
     {{{0, X}, {0, X}, {0, X}}},
     1},
    {CellType::line, "line", 1, 2, 1, 0,
     {{{0, 1}}},
     {},
     {{{X, X}}},
     0},
};
}  // namespace detail

[[nodiscard]] constexpr const CellDescriptor& descriptor(CellType t) {
  return detail::kDescriptors[static_cast<int>(t)];
}
[[nodiscard]] constexpr int num_nodes(CellType t) { return descriptor(t).num_nodes; }
[[nodiscard]] constexpr int dimension(CellType t) { return descriptor(t).dimension; }
[[nodiscard]] constexpr std::string_view name(CellType t) { return descriptor(t).name; }

/// Parses a type name as written by `name()` (also accepts "tetrahedron", "prism", "quadrilateral").
[[nodiscard]] std::optional<CellType> cell_type_from_name(std::string_view s);

/// The one quad-split rule of nhmd. A quad (n0 n1 n2 n3) whose four nodes are not coplanar has
/// no flat interior: wherever src/ needs it as triangles (the tool's surface S and its inside
/// test, the filler guard, the self-check, the tool's faces and the target's quads alike) it is
/// split along the diagonal through its smallest node id: rotated so that node m0 comes first,
/// (m0 m1 m2) and (m0 m2 m3). The choice depends on the node ids only, not on where the node
/// list starts, so two cells sharing a quad split it the same way. Returns local positions
/// 0..3. reference/cell_tables.hpp restates the rule on its own (an oracle shares no code).
///
/// The one exception, where the tool meets the target: a target quad tested against the tool
/// (detection, paper 3.1) is covered by both of its triangulations (quad_both_splits), so a
/// warped target quad is removed whichever way a reader splits it. (Issue 11 makes the region
/// between the two triangulations of a warped *tool* quad count as tool in the same spirit.)
template <class Id>
[[nodiscard]] constexpr std::array<std::array<std::uint8_t, 3>, 2> quad_split(std::span<const Id, 4> ids) {
  std::uint8_t m = 0;
  for (std::uint8_t i = 1; i < 4; ++i)
    if (ids[i] < ids[m]) m = i;
  const auto at = [&](int k) { return static_cast<std::uint8_t>((m + k) % 4); };
  return {{{at(0), at(1), at(2)}, {at(0), at(2), at(3)}}};
}
/// Both triangulations of a quad, local positions: (0 1 2), (0 2 3), (1 2 3), (1 3 0). For the
/// exception above only.
inline constexpr std::array<std::array<std::uint8_t, 3>, 4> quad_both_splits = {
    {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}}};

/// VTK <-> internal node order. Only the prism differs; the permutation is its own inverse.
inline constexpr std::array<std::uint8_t, 6> prism_vtk_permutation = {0, 2, 1, 3, 5, 4};

/// VTK and Gmsh element type ids for the seven linear types (see architecture guide).
[[nodiscard]] constexpr int vtk_type_id(CellType t) {
  constexpr int ids[7] = {12, 13, 14, 10, 9, 5, 3};
  return ids[static_cast<int>(t)];
}
[[nodiscard]] constexpr int gmsh_type_id(CellType t) {
  constexpr int ids[7] = {5, 6, 7, 4, 3, 2, 1};
  return ids[static_cast<int>(t)];
}
[[nodiscard]] std::optional<CellType> cell_type_from_vtk(int id);
[[nodiscard]] std::optional<CellType> cell_type_from_gmsh(int id);

}  // namespace nhmd
