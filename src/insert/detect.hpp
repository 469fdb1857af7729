// Detection and removal of the undesired target entities (paper 3.1): target cells with a
// node inside the tool, or that touch the tool's closed surface at all (a tool smaller than a
// cell, a corner poking in, a cell lying on the surface), then `extra_layers` more layers; the
// new terminal nodes, edges and faces (the interface kept | removed) are marked. make_room grows
// the removal later around given nodes, where the connection needs it.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "insert/inside.hpp"
#include "insert/tool_surface.hpp"
#include "mesh/index.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::insert {

/// Why a target cell was removed (kept cells have `kept`).
/// `room`: removed after detection to give the connection room (see make_room).
enum class Removal : std::uint8_t { kept, node_inside, touches_tool, extra_layer, room };

/// An edge of a kept 2D cell that a removed 2D cell also has: a, b in the order of the first
/// kept cell that has it (so a filler triangle (b, a, x) continues that cell's orientation).
struct TerminalEdge {
  index_t a = 0, b = 0;
  index_t kept_cell = 0;  // input cell index in the target
};

/// A face of a kept 3D cell that a removed 3D cell also has (for volume targets, part 2),
/// oriented outward from the kept cell.
struct TerminalFace {
  std::uint8_t size = 0;
  std::array<index_t, 4> nodes{};
  index_t kept_cell = 0;
};

struct Detection {
  std::vector<Side> node_side;          // per target node
  std::vector<Removal> cell_removal;    // per target input cell
  std::vector<index_t> terminal_nodes;  // ascending: nodes of kept and of removed cells
  std::vector<TerminalEdge> terminal_edges;  // ascending (min(a,b), max(a,b))
  std::vector<TerminalFace> terminal_faces;  // ascending by sorted node set
  std::array<std::size_t, 7> removed_by_type{};
  std::size_t removed_node_inside = 0, removed_touching = 0, removed_extra = 0, removed_room = 0;
  [[nodiscard]] bool removed(index_t cell) const { return cell_removal[cell] != Removal::kept; }
};

/// Classifies every target node against the tool surface and removes cells as above.
/// `tool` must be validated (closed). Node and tool ids are independent numberings.
/// Deterministic; `threads` only speeds up the classification.
[[nodiscard]] Detection detect_undesired(const MeshArrays& target, const ToolSurface& tool,
                                         const InsideTest& inside, int extra_layers,
                                         unsigned threads = 1);

/// Removes every kept target cell that uses one of `nodes` (reason Removal::room) and marks the
/// terminal entities of the grown removal again. For a connection that found no valid filler
/// at those terminal nodes: the hole grows by one local layer there, and the new terminal nodes
/// lie further from the tool. Returns how many cells were removed (0: nothing changed).
std::size_t make_room(const MeshArrays& target, Detection& d, const std::vector<index_t>& nodes);

}  // namespace nhmd::insert
