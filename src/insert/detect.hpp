// Detection and removal of the undesired target entities (paper 3.1): target cells with a
// node inside the tool, or that touch the tool's closed surface at all (a tool smaller than a
// cell, a corner poking in, a cell lying on the surface), then `extra_layers` more layers; the
// new terminal nodes, edges and faces (the interface kept | removed) are marked. make_room grows
// the removal later around given nodes, where the connection needs it. Both are functions of
// the insertion context (context.hpp): they read its structures and write its Detection, the
// removal mask beside the target's NHMD (which is not rebuilt when the removal changes).
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "geometry/vec3.hpp"
#include "insert/ids.hpp"
#include "insert/inside.hpp"
#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd {
class Nhmd;
}

namespace nhmd::insert {

/// Why a target cell was removed (kept cells have `kept`).
/// `room`: removed after detection to give the connection room (see make_room).
enum class Removal : std::uint8_t { kept, node_inside, touches_tool, extra_layer, room };

/// An edge of a kept 2D cell that a removed 2D cell also has: target nodes a, b in the order of
/// the first kept cell that has it (so a filler triangle (b, a, x) continues that cell's
/// orientation).
struct TerminalEdge {
  index_t a = 0, b = 0;
  TargetCell kept_cell{0};
};

/// A face of a kept 3D cell that a removed 3D cell also has (for volume targets, part 2),
/// oriented outward from the kept cell.
struct TerminalFace {
  std::uint8_t size = 0;
  std::array<index_t, 4> nodes{};
  TargetCell kept_cell{0};
};

/// The removal: a mask over the target's cells (by input position), with why, and the terminal
/// entities of the current removal. Node ids are the target's.
struct Detection {
  std::vector<Side> node_side;          // per target node
  std::vector<Removal> cell_removal;    // per target cell (index: TargetCell::value)
  std::vector<index_t> terminal_nodes;  // ascending: nodes of kept and of removed cells
  std::vector<TerminalEdge> terminal_edges;  // ascending (min(a,b), max(a,b))
  std::vector<TerminalFace> terminal_faces;  // ascending by sorted node set
  std::array<std::size_t, 7> removed_by_type{};
  std::size_t removed_node_inside = 0, removed_touching = 0, removed_extra = 0, removed_room = 0;
  [[nodiscard]] bool removed(TargetCell cell) const { return cell_removal[cell.value] != Removal::kept; }
};

class InsertionContext;

/// Classifies every target node against the tool surface and removes cells as above, into
/// ctx.detection (replacing it). Deterministic; `threads` only speeds up the classification.
void detect_undesired(InsertionContext& ctx, int extra_layers, unsigned threads = 1);

/// Removes every kept target cell that uses one of `nodes` (target node ids; reason
/// Removal::room) from ctx.detection and marks the
/// terminal entities of the grown removal again. For a connection that found no valid filler
/// at those terminal nodes: the hole grows by one local layer there, and the new terminal nodes
/// lie further from the tool. Returns how many cells were removed (0: nothing changed).
/// `keep` (optional, one entry per target cell): cells marked 1 are never removed for room
/// (the volume pipeline keeps the target's boundary cells, so the hole stays closed).
std::size_t make_room(InsertionContext& ctx, const std::vector<index_t>& nodes,
                      const std::vector<char>* keep = nullptr);

// --- shared with the removal for volume targets (detect_volume.cpp) ---

/// The triangles (or the segment) target cell c is tested with at m.points: a line's segment,
/// a 2D cell's triangles, a 3D cell's face triangles, every quad by both of its triangulations
/// (quad_both_splits, so a warped quad is covered whichever way a reader splits it). Clears both.
void cell_simplices(const MeshArrays& m, index_t c, std::vector<std::array<geo::Point3, 3>>& tris,
                    std::vector<std::array<geo::Point3, 2>>& segs);

/// Counts d's removed cells by reason and type and marks the terminal nodes, edges and faces of
/// d's removal (replacing earlier marks), as detect_undesired and make_room do.
void mark_terminals(const MeshArrays& target, const Nhmd& mesh, Detection& d);

}  // namespace nhmd::insert
