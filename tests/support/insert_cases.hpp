// Small targets and tools built by the insertion tests themselves (quad and triangle planes,
// two crossing quad planes, line networks, closed triangle shells), and an independent check
// of the guarantees of the architecture guide for line and surface insertions.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::test {

/// The plane z = z0 over [lo, hi]^2 with n x n quads (triangles if `triangles`: each quad split
/// on alternating diagonals). Nodes (i, j) at index i + (n+1) j.
MeshArrays plane_grid(int n, double lo, double hi, double z0, bool triangles = false);
/// The planes z = 0.5 and y = 0.5 over [0, 1] (n even), sharing the nodes of y = z = 0.5.
MeshArrays crossing_planes(int n);
/// Lines along x, y and z through the grid nodes of [0,1]^3 with n cells per axis, every
/// `spacing`-th grid line, split at each node, sharing nodes where they cross.
MeshArrays line_grid(int n, int spacing);
/// A closed, outward triangle shell: a UV sphere (stacks >= 2, slices >= 3) around c.
MeshArrays uv_sphere(const std::array<double, 3>& c, double r, int stacks, int slices);
/// A hex box tool (generators/box.hpp).
MeshArrays hex_tool(const std::array<double, 3>& lo, const std::array<double, 3>& hi,
                    const std::array<int, 3>& cells);

/// Checks guarantees 1-3 of the architecture guide (plus no degenerate filler triangle, and the
/// orientation rule: where the target's 2D cells are consistently oriented, two 2D cells of the
/// output on an edge that only they use traverse it in opposite directions) on
/// output `out` of inserting `tool` into `target`, with nothing of src/insert: the tool's
/// surface and the inside test are the tests' own (own_inside.hpp), the faces and the quad
/// split the oracles' tables (reference/cell_tables.hpp). Returns one line per violation. The
/// output layout is nhmd insert's: tool nodes and cells first.
/// What it borrows from the code under test, said here: src/geometry's exact predicates and
/// triangle tests. Overlaps are found on triangles shrunk by 2^-16 (geo::triangles_intersect)
/// and confirmed exactly with geo::improper_intersection, the rule src/insert's filler guard
/// uses too, so a wrong rule there is not caught here; reference_check's CGAL overlap oracle
/// is the independent judge of overlaps.
std::vector<std::string> check_insertion(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out);

/// One violation found by insertion_violations: the guarantee it breaks, as the corpus
/// manifest names it ("tool-kept", "outside", "conforming", "valid"), and what was found.
struct Violation {
  std::string property;
  std::string text;
};
/// check_insertion's violations with the property each breaks (check_insertion = their texts).
std::vector<Violation> insertion_violations(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out);

/// The independent oracles of reference/ (CGAL, TetGen: nhmd check --target --tool) on an
/// insertion output where they are built (NHMD_HAVE_REFERENCE): empty if they all pass, else
/// their summary. Always empty without them.
std::vector<std::string> reference_check(const MeshArrays& target, const MeshArrays& tool, const MeshArrays& out);

/// The first `max` lines, one per line, for failure messages.
std::string joined(const std::vector<std::string>& lines, std::size_t max = 10);

}  // namespace nhmd::test
