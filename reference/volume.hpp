// Exact volume oracle: the volume balances of an insertion (architecture guide, guarantee 5)
// decided in exact rational arithmetic, with no tolerance. Plain arrays in, CGAL inside
// (Exact_rational sums; the union by Polygon_mesh_processing corefinement on the exact
// constructions kernel). Shares no code with src/.
//
// The volume of a mesh is the flux of its 3D cells' faces (divergence theorem). A triangle
// face counts as itself; a quad face as the fan of four triangles from its centroid, which is
// exactly the average of its two diagonal splits: the rule does not depend on node numbering
// (the same face in T, S and O counts the same, so shared faces cancel exactly and equal
// boundaries give equal volumes), and for a planar quad it is the polygon itself. The volume a
// shell encloses is the flux of its 2D cells by the same rule.
//
// Decisions (decide_volume):
//   target          vol(O) == vol(T)                 (a volume tool inside T)
//   target_enclosed vol(O) == vol(T) - |encl(S)|     (a closed shell tool inside T)
//   union_with_tool vol(O) == vol(T union S)         (a volume tool partly outside T)
// T union S is computed exactly from the two boundary surfaces (quads fanned from their
// centroids, as above): corefinement, then the flux of the result. It needs both boundaries
// closed, bounding a volume and free of self-intersections; otherwise the decision is
// "not decided" with the reason (never a guess). Exact means exact: an output whose boundary
// only approximates the union's (fillers bridging a tool that crosses T's boundary at points
// that are not nodes of both, or inputs rotated with rounding so that designed coplanar faces
// are no longer coplanar) is reported unequal with its exact difference.
#pragma once
#include <string>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::ref {

enum class VolumeRule { target, target_enclosed, union_with_tool };

struct VolumeDecision {
  bool decided = false;  // false: the oracle cannot decide this case (why_not says why)
  bool equal = false;    // decided: vol(O) equals the expected volume exactly
  double output = 0, expected = 0;  // the exact values, rounded, for messages
  double difference = 0;            // output - expected, exact then rounded (0 iff equal)
  std::string why_not;
  /// One line: "vol(O) X, expected Y (rule): equal exactly" or "... differs by D", or why_not.
  [[nodiscard]] std::string summary() const;
};

/// Decides one volume balance of output O of inserting `tool` into `target`.
[[nodiscard]] VolumeDecision decide_volume(const MeshArrays& output, const MeshArrays& target, const MeshArrays& tool,
                                           VolumeRule rule);

/// The exact volume of the 3D cells (rule above), rounded to the nearest double.
[[nodiscard]] double exact_volume_of_3d_cells(const MeshArrays& m);
/// The exact volume enclosed by the 2D cells of a closed shell (signed: positive if outward).
[[nodiscard]] double exact_enclosed_volume(const MeshArrays& shell);

[[nodiscard]] const char* rule_name(VolumeRule r);

}  // namespace nhmd::ref
