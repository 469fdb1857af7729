// The numberings the insertion mixes, each with its own type: a target cell by its position in
// the target's MeshArrays (TargetCell, not the NHMD CellId, which is sorted by type), and the
// "work nodes" of the filler cells, which are a tool node, a target node, or (volume targets,
// paper 3.3) a point the front added inside a pocket. One WorkNumbering says how they share one
// range of integers: tool nodes first, as in the output (a tool node t is t, a target node v is
// tool_nodes + v, added point k is tool_nodes + target_nodes + k); nothing else re-derives it.
#pragma once
#include <compare>

#include "mesh/index.hpp"

namespace nhmd::insert {

struct TargetCellTag {};
/// A target cell by its position in the target's input MeshArrays.
using TargetCell = Id<TargetCellTag>;

/// A node of the filler cells: a tool node or a target node (see WorkNumbering). Ordered as the
/// output orders nodes: every tool node before every target node.
struct WorkNode {
  index_t value = invalid_index;
  constexpr WorkNode() = default;
  friend constexpr bool operator==(WorkNode, WorkNode) = default;
  friend constexpr auto operator<=>(WorkNode, WorkNode) = default;

 private:
  friend class WorkNumbering;
  constexpr explicit WorkNode(index_t v) : value(v) {}
};

class WorkNumbering {
 public:
  WorkNumbering() = default;
  WorkNumbering(index_t tool_nodes, index_t target_nodes) : tool_n_(tool_nodes), target_n_(target_nodes) {}
  [[nodiscard]] WorkNode tool(index_t t) const { return WorkNode(t); }
  [[nodiscard]] WorkNode target(index_t v) const { return WorkNode(tool_n_ + v); }
  /// The k-th point added by the volume front (InsertionContext::added_points).
  [[nodiscard]] WorkNode added(index_t k) const { return WorkNode(tool_n_ + target_n_ + k); }
  /// The work node whose raw value is `raw` (a value read back from a WorkNode).
  [[nodiscard]] WorkNode from_raw(index_t raw) const { return WorkNode(raw); }
  [[nodiscard]] bool is_tool(WorkNode w) const { return w.value < tool_n_; }
  [[nodiscard]] bool is_added(WorkNode w) const { return w.value >= tool_n_ + target_n_; }
  [[nodiscard]] bool is_target(WorkNode w) const { return !is_tool(w) && !is_added(w); }
  /// The tool node id of a tool work node, the target node id of a target work node, the index
  /// into added_points of an added one.
  [[nodiscard]] index_t tool_id(WorkNode w) const { return w.value; }
  [[nodiscard]] index_t target_id(WorkNode w) const { return w.value - tool_n_; }
  [[nodiscard]] index_t added_id(WorkNode w) const { return w.value - tool_n_ - target_n_; }
  [[nodiscard]] index_t tool_nodes() const { return tool_n_; }
  [[nodiscard]] index_t target_nodes() const { return target_n_; }

 private:
  index_t tool_n_ = 0;
  index_t target_n_ = 0;
};

}  // namespace nhmd::insert
