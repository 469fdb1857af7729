// The inside test of paper 3.1: a point is inside a closed triangle surface iff the segment
// from it to the +x side of the (scaled) bounding box crosses the surface an odd number of
// times. The paper's special cases (the segment through an edge, through a vertex, tangent to
// a triangle: a/b/c) are each counted exactly once by Simulation of Simplicity: the segment is
// moved to y + e, z + e^2 (e infinitesimal), which misses every vertex and edge and every
// triangle parallel to x, so each remaining crossing is one transversal hit of one triangle,
// decided by exact orient2d on the (y, z) projection and exact orient3d for the side of x.
// Moving the point does not change its side once the exact test has found it is not ON the
// surface (then it is `boundary`). Triangles are found through a uniform grid over the (y, z)
// projection: a cell lists every triangle whose projected box meets it. Deterministic.
#pragma once
#include <array>
#include <cstdint>
#include <span>
#include <string_view>
#include <vector>

#include "geometry/box_tree.hpp"
#include "geometry/vec3.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/index.hpp"

namespace nhmd::insert {

enum class Side : std::uint8_t { outside, inside, boundary };

/// "outside", "inside", "boundary".
[[nodiscard]] std::string_view to_string(Side s);

class InsideTest {
 public:
  /// `triangles` index `points`; the surface must be closed (every edge used an even number
  /// of times): validate it first (build_tool_surface). Orientation is not used. Copies data.
  /// `cell_scale` sets the grid's cell size relative to the mean projected triangle box (a
  /// speed/memory trade-off only: answers do not depend on it).
  InsideTest(std::span<const geo::Point3> points, std::span<const std::array<index_t, 3>> triangles,
             double cell_scale = 0.5);
  /// The surface's triangles, and the warped-quad rule (README) for its warped quads: a point
  /// strictly inside the tet of a warped quad's corners (between its two triangulations) is
  /// inside, a point on that tet (on either triangulation) is boundary.
  explicit InsideTest(const ToolSurface& surface);

  /// Exact side of p. Thread-safe (const).
  [[nodiscard]] Side classify(const geo::Point3& p) const;
  /// Sides of many points, in input order (out.size() == points.size()). `threads` = 0 uses
  /// the hardware concurrency; the result does not depend on the number of threads.
  void classify(std::span<const geo::Point3> points, std::span<Side> out, unsigned threads = 1) const;
  [[nodiscard]] std::vector<Side> classify(std::span<const geo::Point3> points, unsigned threads = 1) const;

  /// The surface's bounding box (points outside it are outside).
  [[nodiscard]] const geo::Box3& bounds() const { return box_; }
  [[nodiscard]] std::size_t num_triangles() const { return tris_.size(); }

 private:
  struct Tri {  // the box first: most candidates are rejected on it alone
    double xmin, xmax, ymin, ymax, zmin, zmax;
    geo::Point3 v[3];
  };
  /// classify(p) for p inside the box, in grid cell k.
  [[nodiscard]] Side classify_in_cell(const geo::Point3& p, std::size_t k) const;
  [[nodiscard]] std::size_t cell_y(double y) const;
  [[nodiscard]] std::size_t cell_z(double z) const;
  std::vector<Tri> tris_;
  geo::Box3 box_;
  // Grid over (y, z): ny_ x nz_ cells; cell (i, j) lists tri ids cell_tris_[cell_begin_[k] ..
  // cell_begin_[k+1]) with k = i + ny_ * j.
  std::size_t ny_ = 1, nz_ = 1;
  double inv_dy_ = 0, inv_dz_ = 0;
  std::vector<index_t> cell_begin_;
  std::vector<index_t> cell_tris_;
  // The warped-quad rule: the tets of the warped quads' corners, positively ordered.
  std::vector<std::array<geo::Point3, 4>> slivers_;
  geo::BoxTree sliver_tree_;
  /// inside / boundary by the rule, or outside if p is in no sliver's closed tet.
  [[nodiscard]] Side sliver_side(const geo::Point3& p) const;
};

/// The paper's baseline: the same exact test, looping over all triangles (no grid). For tests.
[[nodiscard]] Side classify_brute_force(std::span<const geo::Point3> points,
                                        std::span<const std::array<index_t, 3>> triangles, const geo::Point3& p);

}  // namespace nhmd::insert
