// The filler guard: the exact test every new cell passes as it is made, before it enters the
// result (paper 3.2 makes triangles; part 2 makes quads and 3D cells through the same guard).
// A candidate is valid when it is not degenerate and meets no kept target cell, no tool
// triangle and no active earlier filler anywhere else than in the nodes they share (exact:
// geometry/overlap.hpp). Kept cells are the context's target simplices under the current
// removal mask; the tool is S's triangles and, by the warped-quad rule (README), the other
// triangulation of each warped quad of S (the context's guard, tool_surface.hpp
// guard_triangles), so no filler reaches between a warped quad's two triangulations; earlier fillers are those accepted here and not
// withdrawn (a repair withdraws the fillers it replaces with set_active(h, false)).
//
// A cell is checked as pieces: a line is a segment, a triangle itself, a quad its two triangles
// by the one split rule (mesh/cell_type.hpp quad_split), a 3D cell the triangles of its faces.
//
// 3D cells (the volume front, paper 3.3) are checked further: whole-cell validity must be
// `valid` (geometry/cell_validity.hpp; `undecided` counts as invalid); a face of the cell may
// coincide with a tool face or a kept face (below) only as its reverse (the cell lies on the
// other side), and with a face of an earlier 3D filler only as its reverse; and no node of a
// kept item, tool triangle or active filler lies strictly inside the cell (the containment
// test: an item that meets none of the cell's faces beyond shared nodes is wholly inside or
// wholly outside, so one of its free nodes decides). Inside is decided exactly by a cone
// decomposition of the cell's face triangles from one of its nodes; where the point lies on a
// face of every such cone, it counts as inside (the cell is refused).
// Kept faces: the context's target simplices cover only 1D and 2D target cells; a volume target's
// kept 3D cells are represented by the faces that bound the gap (S'', add_kept_face), which a
// filler may not cross. With no kept face and no 3D cell the guard behaves as for surfaces.
#pragma once
#include <array>
#include <cstddef>
#include <span>
#include <vector>

#include "geometry/box_tree.hpp"
#include "geometry/overlap.hpp"
#include "insert/context.hpp"
#include "insert/ids.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::insert {

class FillerGuard {
 public:
  /// A cell accepted by the guard.
  using Handle = std::size_t;
  using Triangle = std::array<WorkNode, 3>;

  /// Reads ctx (its trees, its removal mask at each call); ctx must outlive the guard.
  explicit FillerGuard(const InsertionContext& ctx) : ctx_(ctx) {}

  /// True if the triangle is not degenerate (repeated or collinear nodes) and meets no kept
  /// cell, tool triangle or active filler beyond shared nodes. An active filler with the same
  /// node set is not a conflict (the same triangle made twice is merged by the caller).
  [[nodiscard]] bool valid(const Triangle& t) const { return valid(CellType::triangle, t); }
  /// The same for a cell of any type, its nodes in the cell table's order (cell_type.hpp).
  [[nodiscard]] bool valid(CellType type, std::span<const WorkNode> nodes) const;

  /// A face of a kept 3D cell that no filler may cross (an S'' face: 3 or 4 work nodes,
  /// oriented out of its kept cell, into the gap). A 3D filler may have it as a face only
  /// reversed.
  void add_kept_face(std::span<const WorkNode> face);

  /// Adds the cell (active) without checking it, and returns its handle.
  Handle accept(const Triangle& t) { return accept(CellType::triangle, t); }
  Handle accept(CellType type, std::span<const WorkNode> nodes);
  /// Withdraws (false) or restores (true) an accepted cell.
  void set_active(Handle h, bool on) { active_[h] = on ? 1 : 0; }
  [[nodiscard]] bool active(Handle h) const { return active_[h] != 0; }
  /// The nodes of an accepted triangle (h must be one).
  [[nodiscard]] Triangle triangle(Handle h) const;
  [[nodiscard]] std::size_t size() const { return cells_.size(); }
  /// The type and nodes of an accepted cell.
  [[nodiscard]] CellType type(Handle h) const { return cells_[h].type; }
  [[nodiscard]] std::span<const WorkNode> nodes(Handle h) const {
    return {cells_[h].nodes.data(), static_cast<std::size_t>(num_nodes(cells_[h].type))};
  }

 private:
  struct Cell {
    CellType type;
    std::array<WorkNode, 8> nodes;
    std::size_t first_piece, pieces;
  };
  // The pieces of a cell (segments, triangles), raw work ids with points.
  void pieces(CellType type, std::span<const WorkNode> nodes, std::vector<geo::IdSimplex>& out) const;
  [[nodiscard]] bool degenerate(CellType type, std::span<const WorkNode> nodes,
                                const std::vector<geo::IdSimplex>& pieces) const;
  // The 3D checks beyond the pieces (see the header comment).
  [[nodiscard]] bool valid_volume(CellType type, std::span<const WorkNode> nodes,
                                  const std::vector<geo::IdSimplex>& pieces) const;

  const InsertionContext& ctx_;
  std::vector<Cell> cells_;
  std::vector<char> active_;           // per cell
  std::vector<geo::IdSimplex> pieces_;  // of every accepted cell, in order
  std::vector<std::size_t> piece_cell_;  // piece -> its cell
  std::vector<geo::Box3> piece_boxes_;
  geo::BoxTree piece_tree_;
  std::size_t in_tree_ = 0;  // pieces [0, in_tree_) are in piece_tree_; the later ones are scanned
  std::vector<char> piece_solid_;  // per piece: 1 if its cell is 3D (its orientation counts)
  // Kept faces (add_kept_face): their pieces, the sorted nodes of their whole face, boxes.
  struct KeptFace {
    std::array<index_t, 4> key;  // sorted raw ids, invalid_index padding
    std::array<index_t, 4> ids;  // as given
    std::uint8_t size;
  };
  std::vector<KeptFace> kept_faces_;
  std::vector<geo::IdSimplex> kept_pieces_;
  std::vector<std::size_t> kept_piece_face_;
  std::vector<geo::Box3> kept_boxes_;
  geo::BoxTree kept_tree_;
  std::size_t kept_in_tree_ = 0;
};

}  // namespace nhmd::insert
