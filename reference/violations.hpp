// The --violations file of `nhmd check`: the offenders of a CheckReport as a mesh that ParaView
// and meshio open, whatever the verdict (README "The violations file").
#pragma once
#include <array>
#include <cstdint>
#include <string_view>

#include "io/vtk_annotated.hpp"
#include "reference/check.hpp"

namespace nhmd::ref {

/// What each offender's cells are in the violations file (cell data "role"; field data "role.NAME").
enum class ViolationRole : std::int8_t {
  none = -1,  // the one marker vertex of a file without offenders (meshio 5.0 reads no VTU of 0 cells)
  cell = 0,   // an offending cell, copied
  face = 1,   // an offending face (triangle, quad) or edge (line)
  node = 2,   // an offending node, as a vertex cell
  point = 3,  // a witness point that is no node (coordinates only), as a vertex cell
};
inline constexpr std::array<std::pair<ViolationRole, std::string_view>, 5> violation_roles = {{
    {ViolationRole::none, "none"}, {ViolationRole::cell, "cell"}, {ViolationRole::face, "face"},
    {ViolationRole::node, "node"}, {ViolationRole::point, "point"}}};

/// The offenders of `r` (each oracle's kept ones) over the checked mesh `m`: the offending cells
/// copied, faces as triangles or quads (edges as lines), nodes and witness points as vertex cells
/// (VTK_VERTEX). Only the points they use are written, with point data "node_id" (the file's
/// number of the node, -1 for a witness point) and "node" (its 0-based position, -1). Cell data:
/// "oracle" (index in r.verdicts), "offender" (index in that oracle's offenders), "role"
/// (ViolationRole), "kind" (index of the offender's kind among the report's kinds, in name
/// order). Field data names every code: "oracle.<name>", "role.<name>", "kind.<name>", and
/// "violations" (all of the report's, kept or not) and "passed" (1 or 0). A report without kept
/// offenders (a pass, or --max-offenders 0) gives one vertex cell of role none (-1; oracle,
/// offender and kind -1) at the checked mesh's first node (the origin if it has none).
[[nodiscard]] io::AnnotatedVtk violations_mesh(const MeshArrays& m, const CheckReport& r);

}  // namespace nhmd::ref
