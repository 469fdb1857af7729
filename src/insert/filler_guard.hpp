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
// What the pieces do not see: an item wholly inside a new 3D cell, meeting none of its faces
// (part 2's volume cells need that test added here).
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

  /// Adds the cell (active) without checking it, and returns its handle.
  Handle accept(const Triangle& t) { return accept(CellType::triangle, t); }
  Handle accept(CellType type, std::span<const WorkNode> nodes);
  /// Withdraws (false) or restores (true) an accepted cell.
  void set_active(Handle h, bool on) { active_[h] = on ? 1 : 0; }
  [[nodiscard]] bool active(Handle h) const { return active_[h] != 0; }
  /// The nodes of an accepted triangle (h must be one).
  [[nodiscard]] Triangle triangle(Handle h) const;
  [[nodiscard]] std::size_t size() const { return cells_.size(); }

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

  const InsertionContext& ctx_;
  std::vector<Cell> cells_;
  std::vector<char> active_;           // per cell
  std::vector<geo::IdSimplex> pieces_;  // of every accepted cell, in order
  std::vector<std::size_t> piece_cell_;  // piece -> its cell
  std::vector<geo::Box3> piece_boxes_;
  geo::BoxTree piece_tree_;
  std::size_t in_tree_ = 0;  // pieces [0, in_tree_) are in piece_tree_; the later ones are scanned
};

}  // namespace nhmd::insert
