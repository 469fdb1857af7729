// Gmsh (4.8, GPL-2.0-or-later, through its C++ API from libgmsh-dev) as a third, independent
// opinion on whole-cell validity: Plugin(AnalyseMeshQuality) with JacobianDeterminant = 1
// computes per element minJ/maxJ from Bezier bounds of the Jacobian determinant (Johnen,
// Remacle and Geuzaine, JCP 2013), in FLOATING POINT and to Gmsh's own tolerance: a sign it
// reports is trusted only away from 0 (tests compare where |minJ/maxJ| exceeds a resolution).
// Gmsh's API is one global state per process: Gmsh is initialized on first use and finalized
// at exit; calls are serialized by a mutex, so do not call Gmsh elsewhere in the same process
// at the same time. Node order: nhmd's is Gmsh's for every type (no permutation here).
#pragma once
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::ref {

/// minJ/maxJ of every cell of `mesh` as Gmsh's AnalyseMeshQuality reports it (negative: the
/// Jacobian is negative somewhere in the cell), except -1 for a cell whose minJ/maxJ is >= 0
/// but whose Jacobian (Gmsh's getJacobians) is <= 0 at its reference centre (inverted
/// everywhere: minJ and maxJ both negative); NaN for cells that are not 3D.
[[nodiscard]] std::vector<double> gmsh_jacobian_ratios(const MeshArrays& mesh);

}  // namespace nhmd::ref
