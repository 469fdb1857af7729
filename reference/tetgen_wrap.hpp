// The one wrapper around TetGen (library and program): tetrahedralizing a triangle PLC,
// TetGen's self-intersection report (-d, parsed from the `tetgen` program's output), and
// TetGen's own exact orient3d. Nothing else in nhmd includes tetgen.h.
#pragma once
#include <array>
#include <string>
#include <vector>

#include "mesh/index.hpp"

namespace nhmd::ref::tetgen {

using Point = std::array<double, 3>;

struct Plc {
  std::vector<Point> points;
  std::vector<std::array<index_t, 3>> triangles;
  std::vector<int> markers;  // one per triangle (facet marker), or empty for all 1
};

struct TetMesh {
  std::vector<Point> points;
  std::vector<std::array<int, 4>> tets;
  std::vector<std::array<int, 4>> neighbors;        // -1 where none (with switch n)
  std::vector<double> attributes;                   // one per tet when regions are given
  std::vector<std::array<int, 3>> subfaces;         // output faces (sorted nodes), with markers
  std::vector<int> subface_markers;
};

/// Runs tetrahedralize(switches) on the PLC (0-based). regions: (x, y, z, attribute) seeds.
/// Throws std::runtime_error("tetgen: error code N ...") if TetGen gives up.
[[nodiscard]] TetMesh tetrahedralize(const Plc& plc, const std::string& switches,
                                     const std::vector<std::array<double, 4>>& regions = {});

/// The volume of the tets of tetrahedralize(plc, switches, regions) whose region attribute is
/// `attribute` (switch A expected), computed in a child process: TetGen 1.5.0 as Debian builds
/// it keeps its assertions, and on some inputs one fires (insphere_s, locate) and would abort
/// the caller. Where the child does not come back, the same PLC is run again with its points
/// reversed, then in two seeded shuffles (the region is the same whatever the order); throws
/// std::runtime_error naming each attempt's end if all four fail, or TetGen's error code.
/// The attribute of a tet is that of its component (the tets joined across faces not on the
/// PLC): TetGen 1.5.0 leaves 0 on some tets it makes after carving (data/tetgen/README.md).
[[nodiscard]] double region_volume(const Plc& plc, const std::string& switches,
                                   const std::vector<std::array<double, 4>>& regions, double attribute);

struct SelfIntersectionReport {
  long intersecting_pairs = 0;   // TetGen's "Found N pairs of faces are intersecting"
  std::string output;            // the program's stdout, for evidence
};
/// Writes the PLC as .smesh to a fresh temporary folder and runs `tetgen -d` on it. TetGen
/// exits 0 either way, so its report is parsed; throws std::runtime_error if it cannot be.
[[nodiscard]] SelfIntersectionReport detect_self_intersections(const Plc& plc);

/// TetGen's (Shewchuk's) exact orient3d, static filter off: positive when d lies below the
/// plane of a, b, c seen counter-clockwise from above, i.e. the sign of det(a-d, b-d, c-d).
[[nodiscard]] double orient3d(const Point& a, const Point& b, const Point& c, const Point& d);

}  // namespace nhmd::ref::tetgen
