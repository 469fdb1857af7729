// Connection of line targets to the tool (paper 3.2): each terminal node of the kept line
// cells is joined to its closest tool-surface node by a new line cell. A joining segment that
// would cross the tool (it may, for a non-convex tool or a node far from the surface) is
// replaced by the one to the next closest node whose segment meets the tool only at that node
// (beyond the paper: with paper_only such a node is reported as a failure instead).
#pragma once
#include <array>
#include <string>
#include <vector>

#include "insert/context.hpp"

namespace nhmd::insert {

struct LineConnection {
  /// New line cells: (target node, tool node), each in its own mesh's numbering.
  std::vector<std::array<index_t, 2>> lines;
  /// How many lines had to use a node other than the closest one.
  std::size_t not_closest = 0;
  /// Evidence of what could not be connected (empty on success).
  std::vector<std::string> failures;
};

/// Terminal nodes handled here: nodes of a kept and of a removed line cell that no kept 2D
/// cell uses (those are joined by the surface strip), for the removal in ctx.detection.
/// Deterministic.
[[nodiscard]] LineConnection connect_lines(const InsertionContext& ctx, bool paper_only = false);

}  // namespace nhmd::insert
