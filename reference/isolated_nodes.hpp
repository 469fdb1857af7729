// Isolated nodes: nodes that no cell uses. A warning of the conformity oracle, not a violation
// (README "Isolated nodes"): Gmsh and meshio files often have them (geometry points, nodes of
// entities without a physical group), and they break no property of the cells.
#pragma once
#include "mesh/mesh_arrays.hpp"
#include "reference/verdict.hpp"

namespace nhmd::ref {

/// Adds the tally "isolated_nodes" (always, 0 too) and one warning of kind "isolated_node" per
/// node no cell uses (node and coordinates), in node order.
void report_isolated_nodes(const MeshArrays& mesh, Verdict& v);

}  // namespace nhmd::ref
