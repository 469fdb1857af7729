// The self-check of a volume connection (beyond the paper, which does not check its result).
// It certifies the fill without one intersection test, by a degree argument:
//   (a) every filler cell and every modified target cell is valid over its whole extent
//       (geo::whole_cell_validity == valid: the Jacobian determinant positive everywhere), and
//       star-shaped from its centroid (geometry/cell_star.hpp: the piecewise-linear view of a
//       cell that the overlap oracle takes, where a thin cell on a warped quad can fail);
//   (b) the faces pair up: every face of a filler is met, with the opposite orientation, by
//       exactly one other filler face, S'' face (a terminal face, oriented out of its kept cell)
//       or S''' face (a face of S, outward), and every S'' and S''' face by exactly one filler
//       face. Quads pair only with quads (conformity: no quad met by two triangles).
// Together with the inputs (valid, non-overlapping cells: the input check) and the target's
// untouched outer boundary, (a) and (b) make the output a positively oriented pseudo-manifold
// whose boundary is the target's boundary (and the tool's surface for a shell tool): the
// number of cells covering a point equals the winding number of that boundary, 1 inside the
// target, so no two cells overlap and the gap is filled exactly. The oracles of reference/
// judge the same output independently (`nhmd check --target --tool`).
#pragma once
#include <span>
#include <vector>

#include "insert/context.hpp"
#include "insert/evidence.hpp"
#include "insert/front.hpp"

namespace nhmd::insert {

/// Adds one line of evidence per violation (and blames its target nodes). `modified`: the
/// kept target cells whose nodes moved.
void check_volume_connection(const InsertionContext& ctx, std::span<const FrontFace> s2,
                             std::span<const FrontFace> s3, std::span<const FillerCell> fillers,
                             std::span<const TargetCell> modified, Evidence& ev);

}  // namespace nhmd::insert
