// The input check that `nhmd insert` runs before it works (issue 11): an insertion keeps the
// tool bit for bit, so an invalid tool can only give an invalid output, and a target that is
// already broken gives an output the oracles reject. Fast, exact, src/ only (the oracles of
// reference/ judge it in the tests). What each input must satisfy (README "nhmd insert"):
//   both   every cell has distinct node ids; 3D cells are valid over the whole
//          cell (geometry/cell_validity.hpp); 2D cells and lines are not degenerate (cell_checks.hpp)
//   tool   faces of its 3D cells conform (volume_conformity.hpp); its closed surface (the
//          boundary of its 3D cells, else its 2D cells) is closed and consistently oriented
//          (insert/tool_surface.hpp, reused) and does not intersect itself (self_overlap.hpp);
//          a volume tool covers each point near its boundary once (tool_coverage.hpp)
//   target its 2D cells and lines do not overlap each other (self_overlap.hpp)
// Problems hold cells and nodes by their 0-based position in the input's order; the messages
// name them by the file's own numbers where the input was read from a file (Gmsh element and
// node tags, MEDIT's 1-based indices, VTK's 0-based ids: MeshArrays::file_ids), with the
// position beside where they differ ("element 502 (position 1)", "node 1003 (position 2)"),
// and by position ("cell at position 1") for a mesh made in memory; a line says which.
#pragma once
#include <cstdint>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::check {

enum class ProblemKind : std::uint8_t {
  repeated_node,                // a cell lists one node id twice
  invalid_cell,                 // a 3D cell whose Jacobian determinant is not positive everywhere
  undecided_cell,               // whole-cell validity could not decide (treated as invalid)
  degenerate_cell,              // a 2D cell with collinear corners, a zero-length line
  cell_not_star_shaped,         // a 3D cell whose cone from its centroid has an inverted tet
  face_shared_by_more_than_two, // a face of 3D cells matched by three or more cells
  face_same_orientation,        // two 3D cells on the same side of their common face
  quad_met_by_triangles,        // a quad face whose node set is covered by triangle faces
  cells_fold_over_face,         // two cells whose cones over their common face overlap
  surface_open,                 // the tool's surface has edges used an odd number of times
  surface_misoriented,          // ... or two cells of a manifold edge traverse it alike
  surface_self_intersection,    // two triangles of the tool's surface meet beyond shared nodes
  tool_covered_twice,           // a point inside a tool cell is covered by another part too
  cells_overlap,                // two target 2D/1D cells meet beyond their shared nodes
};

[[nodiscard]] std::string_view to_string(ProblemKind k);

struct InputProblem {
  ProblemKind kind{};
  std::vector<index_t> cells;  // 0-based positions in the input's cell order
  std::string detail;          // what is wrong, with local indices or coordinates
};

struct InputCheck {
  std::string source;  // the file name (or "target"/"tool")
  std::vector<InputProblem> problems;  // the first kMaxStored of them, in check order
  std::size_t total = 0;               // all problems found
  [[nodiscard]] bool ok() const { return total == 0; }
  /// Records p (keeps at most kMaxStored).
  void add(InputProblem p);
  static constexpr std::size_t kMaxStored = 1000;
};

/// One line per stored problem, at most `max_lines`, then "... and N more"; cells named by
/// `m`'s file ids (m: the mesh that was checked).
[[nodiscard]] std::string describe(const InputCheck& c, const MeshArrays& m, std::size_t max_lines = 10);

/// The checks of one input in its role (the header's list). `threads` (0: the hardware's)
/// only splits the overlap tests: the result does not depend on it.
[[nodiscard]] InputCheck check_target(const MeshArrays& target, const std::string& source, unsigned threads = 1);
[[nodiscard]] InputCheck check_tool(const MeshArrays& tool, const std::string& source, unsigned threads = 1);

/// check_target and check_tool; throws InputError naming the file, the cells and what is wrong
/// (the tool's problems first when both fail). The arrays must be consistent (validate_arrays).
void require_valid_inputs(const MeshArrays& target, const MeshArrays& tool, const std::string& target_name,
                          const std::string& tool_name, unsigned threads = 1);

}  // namespace nhmd::check
