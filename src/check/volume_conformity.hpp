// Conformity of the tool's 3D cells (input_check.hpp): faces matched by sorted node ids; a face
// is shared by at most two cells, which list it in opposite orders (they lie on its two
// sides), a quad face is never covered by triangle faces (matched by the wrong node set), and
// the two cells do not fold over it: each cell is the cone of its (split) faces from the
// centroid of its nodes (a tet: itself), the rule of the overlap oracle (reference/overlap.hpp,
// restated here), and the two cones over each triangle of the face must lie on its two sides.
// Hanging nodes and cells crossing each other show on the boundary (self_overlap) or in the
// coverage (tool_coverage).
#pragma once
#include "check/input_check.hpp"

namespace nhmd::check {

void check_volume_conformity(const MeshArrays& m, InputCheck& out);

}  // namespace nhmd::check
