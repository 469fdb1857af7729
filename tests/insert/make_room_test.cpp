// make_room (insert/detect.hpp): growing the removal around given terminal
// nodes. Around every terminal node it is exactly one more node-adjacent layer,
// so it must agree with detect_undesired's own extra_layers + 1 (cells,
// terminal nodes, edges); around one node it removes exactly the kept cells
// that use it.
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>

#include "insert/context.hpp"
#include "insert/detect.hpp"
#include "support/insert_cases.hpp"

namespace nhmd::test {
namespace {

using insert::Detection;
using insert::Removal;

using insert::TargetCell;

// One insertion context per case; detect() replaces its removal (the context's structures
// are built once and reused, as insert_mesh's room rounds reuse them).
struct RoomCase {
  MeshArrays target, tool;
  std::unique_ptr<insert::InsertionContext> ctx;
  RoomCase(MeshArrays t, MeshArrays s)
      : target(std::move(t)), tool(std::move(s)),
        ctx(std::make_unique<insert::InsertionContext>(target, tool, "tool")) {}
  [[nodiscard]] Detection detect(int layers) const {
    insert::detect_undesired(*ctx, layers);
    return ctx->detection;
  }
  // Grows the removal of `d` (set into the context first) and returns how many cells.
  std::size_t make_room(Detection& d, const std::vector<index_t>& nodes) const {
    ctx->detection = d;
    const std::size_t grown = insert::make_room(*ctx, nodes);
    d = ctx->detection;
    return grown;
  }
};

std::vector<std::pair<index_t, index_t>> edge_keys(const Detection &d) {
  std::vector<std::pair<index_t, index_t>> k;
  for (const auto &e : d.terminal_edges) k.push_back(std::minmax(e.a, e.b));
  return k;
}

void expect_same_removal(const Detection &a, const Detection &b) {
  ASSERT_EQ(a.cell_removal.size(), b.cell_removal.size());
  for (std::size_t c = 0; c < a.cell_removal.size(); ++c)
    EXPECT_EQ(a.cell_removal[c] == Removal::kept, b.cell_removal[c] == Removal::kept) << "cell " << c;
  EXPECT_EQ(a.terminal_nodes, b.terminal_nodes);
  EXPECT_EQ(edge_keys(a), edge_keys(b));
  EXPECT_EQ(a.removed_by_type, b.removed_by_type);
}

TEST(MakeRoom, AroundEveryTerminalNodeIsOneMoreLayer) {
  for (const bool crossing : {false, true}) {
    const RoomCase s(crossing ? crossing_planes(16) : plane_grid(20, 0, 1, 0.5, false),
                     hex_tool({0.33, 0.31, 0.2}, {0.71, 0.68, 0.8}, {2, 2, 2}));
    for (int layers : {0, 1}) {
      Detection d = s.detect(layers);
      const std::size_t before = d.removed_node_inside + d.removed_touching + d.removed_extra;
      const std::vector<index_t> nodes = d.terminal_nodes;
      ASSERT_FALSE(nodes.empty());
      const std::size_t grown = s.make_room(d, nodes);
      const Detection next = s.detect(layers + 1);
      expect_same_removal(d, next);
      EXPECT_EQ(grown, d.removed_room);
      EXPECT_EQ(before + grown, next.removed_node_inside + next.removed_touching + next.removed_extra)
          << "crossing " << crossing << " layers " << layers;
      EXPECT_GT(grown, 0u);
    }
  }
}

TEST(MakeRoom, AroundOneNodeRemovesExactlyItsKeptCells) {
  const RoomCase s(plane_grid(12, 0, 1, 0.5, true), hex_tool({0.3, 0.3, 0.2}, {0.6, 0.6, 0.8}, {1, 1, 1}));
  Detection d = s.detect(0);
  const Detection before = d;
  const index_t v = d.terminal_nodes[d.terminal_nodes.size() / 2];
  std::size_t kept_with_v = 0;
  for (index_t c = 0; c < s.target.num_cells(); ++c) {
    const auto n = s.target.cell(c);
    kept_with_v += !before.removed(TargetCell(c)) && std::find(n.begin(), n.end(), v) != n.end();
  }
  ASSERT_GT(kept_with_v, 0u);
  EXPECT_EQ(s.make_room(d, {v}), kept_with_v);
  for (index_t c = 0; c < s.target.num_cells(); ++c) {
    const auto n = s.target.cell(c);
    const bool uses_v = std::find(n.begin(), n.end(), v) != n.end();
    if (before.removed(TargetCell(c)))
      EXPECT_EQ(d.cell_removal[c], before.cell_removal[c]);
    else
      EXPECT_EQ(d.cell_removal[c], uses_v ? Removal::room : Removal::kept) << "cell " << c;
  }
  // v is no longer terminal (all its cells are gone); its kept neighbours are.
  EXPECT_FALSE(std::binary_search(d.terminal_nodes.begin(), d.terminal_nodes.end(), v));
  // Nothing more to remove around v: a second call changes nothing.
  EXPECT_EQ(s.make_room(d, {v}), 0u);
}

}  // namespace
}  // namespace nhmd::test
