// The cut of a mesh's 3D cells (polygons) and 2D cells (segments) by an axis-aligned plane, in
// the plane's own 2D coordinates: for a picture (a measurement, floating point), not for topology.
// A cell is cut when it reaches strictly below the plane and up to or above it
// (min d < 0 <= max d, d = coordinate - offset), so a plane through a layer of nodes shows
// each point of it once: as the top face of the cell below. Its section polygon is the
// convex hull of the points where its edges cross the plane and of its nodes on the plane
// (exact for cells with planar faces; a picture's approximation for curved hex faces).
#pragma once
#include <array>
#include <cstddef>
#include <vector>

#include "mesh/mesh_arrays.hpp"

namespace nhmd::render {

struct Plane {
  int axis = 2;       // 0 x, 1 y, 2 z: the plane's normal
  double at = 0.0;    // the plane is {p : p[axis] == at}
};

/// The plane's 2D coordinates (u, v) of a point: x-normal (y, z), y-normal (x, z),
/// z-normal (x, y), so that a picture of (u right, v up) is seen from the positive side for
/// x and z and from the negative side for y (z up, as a user looks at a front view).
[[nodiscard]] std::array<double, 2> plane_coordinates(const Plane& plane, const std::array<double, 3>& p);

struct SectionPolygon {
  std::size_t cell = 0;                     // index of the cut cell in the mesh
  std::vector<std::array<double, 2>> corners;  // convex, counter-clockwise in (u, v), >= 3 corners
};

/// The section polygons of every cut 3D cell in cell order (a cell that only touches the
/// plane in a point or an edge gives no polygon).
[[nodiscard]] std::vector<SectionPolygon> section_polygons(const MeshArrays& mesh, const Plane& plane);

struct SectionSegment {
  std::size_t cell = 0;
  std::array<double, 2> a{}, b{};  // distinct ends in (u, v)
};

/// The cuts of the 2D cells (triangles, quads: a surface target, boundary faces), in cell
/// order: the segment between the two farthest of its crossing points and its nodes on the
/// plane. Closed rule here (min d <= 0 <= max d): an edge lying in the plane is drawn from
/// both cells that share it, so that a surface through a layer of nodes shows no gaps. A 2D
/// cell lying in the plane is not cut.
[[nodiscard]] std::vector<SectionSegment> section_segments(const MeshArrays& mesh, const Plane& plane);

}  // namespace nhmd::render
