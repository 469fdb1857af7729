// The tet ball tool: TetGen's quality tetrahedralisation of a subdivided-icosahedron sphere.
// TetGen is used only here (tet_ball.cpp), with TETLIBRARY so its errors throw.
#pragma once
#include <array>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::gen {

struct BallSpec {
  std::array<double, 3> center{0.5, 0.5, 0.5};
  double radius = 0.3;
  int subdivisions = 2;      // of the surface icosahedron (20 * 4^s boundary triangles)
  double max_volume = 0.0;   // TetGen -a bound; 0 -> (radius^3)/200
};

/// Positive tets filling the sphere surface; the surface triangles are kept (TetGen -Y), so
/// the tool's boundary is exactly tri_sphere(center, radius, subdivisions). Deterministic:
/// TetGen's own random choices start from a fixed seed. Throws std::runtime_error if TetGen
/// fails.
[[nodiscard]] MeshArrays tet_ball(const BallSpec& spec);

}  // namespace nhmd::gen
