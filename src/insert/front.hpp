// The two-step advancing front of paper 3.3, which fills the gap between S'' (the target's
// side: the extracted terminal faces) and S''' (the tool's side: for a tool inside the target,
// S itself; part 3 will cut S''' out of S by the polyline P). Both come as faces in work nodes,
// oriented into the gap.
//
// Step 1 (front_sides.cpp): each S'' node is mapped to its closest S''' node; each S'' edge
//   (p, q) is joined to the shortest S''' path between m(p) and m(q) by a triangle (one node),
//   a quad (one edge) or a fan of triangles (a longer path): the side faces.
// Step 2 (front_pockets.cpp): around each S'' face the side faces of its edges close a ring;
//   the face, its ring and the S''' faces the ring encloses form a closed pocket, recognised as
//   a tet, pyramid, prism or hex when its faces form one (pocket_cells.cpp), otherwise filled
//   from one added interior point (a point of the pocket's kernel, kernel.cpp) with pyramids
//   on its quads and tets on its triangles.
// Step 3: the same for pockets left over S''' faces, closed by the side faces made before.
//
// Every cell is checked by the filler guard (filler_guard.hpp) as it is made: exact
// orientation, whole-cell validity, no overlap with kept cells, the tool, S'' or earlier cells.
// What goes beyond the paper is named, counted and switched off by paper_only: the remedies
// where a pocket cannot be closed with valid cells (another interior point, a split pocket);
// what is still stuck is reported (failures, stuck_nodes for a room round, failing pockets for
// --violations), and the caller writes nothing.
#pragma once
#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/vec3.hpp"
#include "insert/ids.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::insert {

class InsertionContext;

/// A face of S'' or S''': 3 or 4 work nodes, oriented into the gap (right-hand rule).
struct FrontFace {
  std::uint8_t size = 3;
  std::array<WorkNode, 4> nodes{};
};

/// A cell the front made: nodes in nhmd's order (mesh/cell_type.hpp), positive orientation.
struct FillerCell {
  CellType type = CellType::tetrahedron;
  std::array<WorkNode, 8> nodes{};
};

/// A pocket the front could not fill: its boundary faces (work nodes), for the report and
/// `nhmd insert --violations`.
struct FailedPocket {
  std::vector<FrontFace> faces;
  std::string why;
};

struct VolumeConnection {
  std::vector<FillerCell> cells;  // in the order made; their added points are ctx.added_points
  std::size_t side_triangles = 0, side_quads = 0;  // step 1 (a fan counts its triangles)
  std::size_t pockets_primitive = 0;  // pockets that were one cell
  std::size_t pockets_star = 0;       // pockets filled from an added point (or, a remedy, a node)
  std::size_t pockets_s3 = 0;         // step 3: pockets over S''' faces
  /// Remedies (beyond the paper; none with paper_only): pockets that needed another interior
  /// point than the first candidate (or the star from one of their nodes), pockets split cell
  /// by cell by the local front (front_fill.cpp; only with split_pockets), side faces that
  /// were not the plain ones (another mapped node, fan split or path; a quad as two triangles).
  std::size_t remedy_point = 0, remedy_split = 0, remedy_side = 0;
  /// Remedy (beyond the paper): pockets made of several S'' faces (remedy_merge): faces whose
  /// shared edge has no valid side face, or a face no cell fills, joined with their neighbours.
  std::size_t remedy_merge = 0;
  std::vector<std::string> failures;   // one line per failure, naming the place
  std::vector<FailedPocket> failed_pockets;
  std::vector<index_t> stuck_nodes;    // target node ids near the failures (for make_room)
  [[nodiscard]] bool ok() const { return failures.empty(); }
};

/// Fills the gap between s2 (S'') and s3 (S''') with cells; writes ctx.added_points (cleared
/// first). Positions through ctx.point. Deterministic. split_pockets lets a pocket no star
/// fills be split by the local front, merge_pockets lets failed pockets be filled together
/// with their neighbours (remedy_merge); both remedies, off with paper_only whatever they say.
[[nodiscard]] VolumeConnection connect_volume(InsertionContext& ctx, const std::vector<FrontFace>& s2,
                                              const std::vector<FrontFace>& s3, bool paper_only,
                                              bool split_pockets = true, bool merge_pockets = true);

}  // namespace nhmd::insert
