// The insertion tests' own view of a tool: its closed surface (boundary faces of its 3D cells
// from the oracles' cell tables, reference/cell_tables.hpp, or its 2D cells) and an exact
// inside test by ray parity in a seeded, slightly tilted +x direction, retried in another
// direction whenever the ray meets an edge or a vertex or runs in a triangle's plane. Written
// without src/insert (whose InsideTest counts the paper's special cases on an exact +x ray
// with symbolic perturbation instead): a wrong inside answer there is not repeated here. It
// uses only the exact signs of src/geometry/predicates.hpp.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::test {

struct OwnSurface {
  std::vector<std::array<double, 3>> points;      // the tool's points, all of them (same ids)
  std::vector<std::array<index_t, 3>> triangles;  // outward; quads split at their smallest node id
  std::vector<std::vector<index_t>> faces;        // the polygons before the split
};

/// The boundary faces of the tool's 3D cells (a face whose sorted node set appears once) if it
/// has any, else its 2D cells. Quads are split along the diagonal through the smallest node id
/// (ref::quad_split, the oracles' restatement of the rule).
[[nodiscard]] OwnSurface own_tool_surface(const MeshArrays& tool);

enum class OwnSide { outside, inside, boundary };
[[nodiscard]] const char* side_name(OwnSide s);

/// Exact side of a point with respect to a closed surface. Throws std::runtime_error if 64
/// ray directions all meet an edge or vertex (a surface that is not closed may answer
/// anything; callers check closedness separately).
class OwnInside {
 public:
  explicit OwnInside(const OwnSurface& s, std::uint64_t seed = 20261216);
  [[nodiscard]] OwnSide side(const std::array<double, 3>& p) const;

 private:
  struct Tri {
    std::array<double, 3> a, b, c;
    double ylo, yhi, zlo, zhi;
  };
  [[nodiscard]] std::vector<std::size_t> candidates(double ylo, double yhi, double zlo, double zhi) const;
  std::vector<Tri> tris_;
  std::vector<std::array<double, 2>> dirs_;  // (dy, dz) of the tilted rays (dx = 1)
  std::array<double, 3> lo_{}, hi_{};
  // A uniform grid over (y, z) of the triangles' boxes.
  int g_ = 1;
  std::vector<std::vector<std::size_t>> cells_;
};

}  // namespace nhmd::test
