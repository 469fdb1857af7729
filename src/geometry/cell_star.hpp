// Is a 3D cell star-shaped from the centroid of its nodes? The overlap oracle's view of a cell
// (reference/overlap.hpp, restated here: src/ may not include reference/): the cone of its faces
// (quads split on the diagonal through the smallest node id, mesh/cell_type.hpp quad_split) from
// the centroid of its nodes (summed in node order, then divided: a floating-point point, the same
// one the oracle takes). A cone tet that is inverted is a face seen from behind: that cone pokes
// out of the cell into what lies beyond the face, though the cell's map may be valid everywhere
// (a strongly warped quad face over a thin cell). The orientations are exact (orient3d).
// Users: the input check (cell_not_star_shaped), the extraction's acceptance of moved kept cells,
// the filler guard and the volume self-check.
#pragma once
#include <span>

#include "geometry/vec3.hpp"
#include "mesh/cell_type.hpp"
#include "mesh/index.hpp"

namespace nhmd::geo {

/// The first local face of the cell (descriptor order) with an inverted cone tet, or with a flat
/// one when `strict`; -1 if there is none. A tet is its own cone: always -1. `ids` decide the
/// quad split (the output's node ids, or any numbering in the same order); p: the nodes' points.
[[nodiscard]] int face_seen_from_behind(CellType t, std::span<const index_t> ids, std::span<const Vec3> p,
                                        bool strict);

}  // namespace nhmd::geo
