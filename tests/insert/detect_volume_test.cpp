// The removal for volume targets (insert/detect_volume.hpp), judged by the test's own geometry
// (volume_cases.hpp: the tool's surface from the oracles' cell tables, an own exact inside test,
// S' made here by scaling S): no kept cell has a node inside or on S', meets S' or S, or holds
// S'; every removed cell has one of those reasons (or lies within the extra layers); the
// target's 2D cells and lines follow the 3D cells they bound; the terminal faces are exactly
// the faces between kept and removed 3D cells, oriented out of the kept cell.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "generators/box.hpp"
#include "generators/tet_ball.hpp"
#include "insert/detect_volume.hpp"
#include "support/insert_cases.hpp"
#include "volume_cases.hpp"

namespace nhmd::test {
namespace {

using insert::Detection;
using insert::Removal;
using insert::TargetCell;
using volume::Case;

// Node -> the 3D cells that use it (input positions, ascending).
std::vector<std::vector<std::size_t>> cells_of_nodes(const MeshArrays& m) {
  std::vector<std::vector<std::size_t>> out(m.num_points());
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (dimension(m.cell_types[c]) == 3)
      for (index_t v : m.cell(c))
        if (out[v].empty() || out[v].back() != c) out[v].push_back(c);
  return out;
}

// The 3D cells having every node of cell c.
std::vector<std::size_t> bounding_3d(const MeshArrays& m, const std::vector<std::vector<std::size_t>>& around,
                                     std::size_t c) {
  std::vector<std::size_t> out;
  const auto n = m.cell(c);
  for (std::size_t k : around[n[0]]) {
    const auto kn = m.cell(k);
    if (std::all_of(n.begin(), n.end(), [&](index_t v) { return std::find(kn.begin(), kn.end(), v) != kn.end(); }))
      out.push_back(k);
  }
  return out;
}

// True if the S' node p lies strictly inside 3D cell c (own inside test over the cell's faces).
bool cell_holds(const MeshArrays& m, std::size_t c, const geo::Point3& p) {
  OwnSurface s;
  const auto n = m.cell(c);
  for (index_t v : n) s.points.push_back(m.points[v]);
  const CellDescriptor& d = descriptor(m.cell_types[c]);
  for (int f = 0; f < d.num_faces; ++f) {
    const LocalFace& lf = d.faces[f];
    if (lf.size == 3) s.triangles.push_back({lf.nodes[0], lf.nodes[1], lf.nodes[2]});
    else {
      s.triangles.push_back({lf.nodes[0], lf.nodes[1], lf.nodes[2]});
      s.triangles.push_back({lf.nodes[0], lf.nodes[2], lf.nodes[3]});
    }
  }
  return OwnInside(s).side(p) == OwnSide::inside;
}

// Why cell c must be removed by its own geometry, or "" if nothing requires it.
struct Judge {
  const Case& k;
  OwnSurface s_own, offset_own;
  OwnInside in_offset;
  volume::OwnGuard guard_s, guard_offset;
  explicit Judge(const Case& c)
      : k(c), s_own(own_tool_surface(c.tool)), offset_own(volume::own_offset_surface(c)), in_offset(offset_own),
        guard_s(s_own), guard_offset(offset_own) {}
  [[nodiscard]] std::string why(std::size_t c) const {
    const MeshArrays& m = k.target;
    for (index_t v : m.cell(c))
      if (in_offset.side(m.points[v]) != OwnSide::outside) return "node " + std::to_string(v) + " inside or on S'";
    if (dimension(m.cell_types[c]) == 3) {
      for (const auto& t : volume::face_triangles(m, c, m.points)) {
        if (guard_offset.meets(t[0], t[1], t[2])) return "a face meets S'";
        if (guard_s.meets(t[0], t[1], t[2])) return "a face meets S";
      }
      geo::Box3 box;
      for (index_t v : m.cell(c)) box.extend(m.points[v]);
      for (const auto& f : offset_own.faces)
        for (index_t v : f)
          if (box.contains(offset_own.points[v]) && cell_holds(m, c, offset_own.points[v])) return "holds S'";
    }
    return {};
  }
};

// Every property of the header, for extra_layers = 0 and 1.
void expect_removal_properties(Case& k) {
  SCOPED_TRACE(k.name);
  const MeshArrays& m = k.target;
  const Judge judge(k);
  const auto around = cells_of_nodes(m);

  insert::detect_undesired_volume(*k.ctx, k.offset, 0);
  const Detection d0 = k.ctx->detection;
  ASSERT_EQ(d0.cell_removal.size(), m.num_cells());
  std::size_t removed3d = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) != 3) continue;
    const std::string why = judge.why(c);
    const bool removed = d0.removed(TargetCell(c));
    removed3d += removed;
    EXPECT_EQ(removed, !why.empty()) << "3D cell " << c << (removed ? " removed for nothing" : " kept: " + why);
  }
  EXPECT_GT(removed3d, 0u);

  // Lower-dimensional cells follow the 3D cells that have all their nodes.
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) == 3) continue;
    const auto owners = bounding_3d(m, around, c);
    const bool removed = d0.removed(TargetCell(c));
    if (owners.empty()) {
      EXPECT_EQ(removed, !judge.why(c).empty()) << "cell " << c << " bounds no 3D cell";
      continue;
    }
    const bool any_kept = std::any_of(owners.begin(), owners.end(), [&](std::size_t o) { return !d0.removed(TargetCell(o)); });
    EXPECT_EQ(removed, !any_kept) << "cell " << c << " of dimension " << dimension(m.cell_types[c]);
  }

  // Terminal faces: the faces of kept 3D cells that a removed 3D cell also has, each once,
  // oriented as in its kept cell (outward from it).
  std::map<std::vector<index_t>, std::vector<std::size_t>> face_cells;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const CellDescriptor& d = descriptor(m.cell_types[c]);
    if (d.dimension != 3) continue;
    for (int f = 0; f < d.num_faces; ++f) {
      std::vector<index_t> key;
      for (int i = 0; i < d.faces[f].size; ++i) key.push_back(m.cell(c)[d.faces[f].nodes[i]]);
      std::sort(key.begin(), key.end());
      face_cells[key].push_back(c);
    }
  }
  std::set<std::vector<index_t>> expected;
  for (const auto& [key, cells] : face_cells) {
    const bool kept = std::any_of(cells.begin(), cells.end(), [&](std::size_t c) { return !d0.removed(TargetCell(c)); });
    const bool gone = std::any_of(cells.begin(), cells.end(), [&](std::size_t c) { return d0.removed(TargetCell(c)); });
    if (kept && gone) expected.insert(key);
  }
  std::set<std::vector<index_t>> got;
  for (const auto& f : d0.terminal_faces) {
    std::vector<index_t> key(f.nodes.begin(), f.nodes.begin() + f.size);
    std::sort(key.begin(), key.end());
    EXPECT_TRUE(got.insert(key).second) << "terminal face listed twice";
    ASSERT_FALSE(d0.removed(f.kept_cell));
    // The face in its kept cell's own order, up to rotation.
    const std::size_t c = f.kept_cell.value;
    const CellDescriptor& d = descriptor(m.cell_types[c]);
    bool found = false;
    for (int lf = 0; lf < d.num_faces && !found; ++lf) {
      if (d.faces[lf].size != f.size) continue;
      for (int r = 0; r < f.size && !found; ++r) {
        bool same = true;
        for (int i = 0; i < f.size; ++i) same = same && m.cell(c)[d.faces[lf].nodes[(i + r) % f.size]] == f.nodes[i];
        found = same;
      }
    }
    EXPECT_TRUE(found) << "terminal face not oriented as a face of kept cell " << c;
  }
  EXPECT_EQ(got, expected);
  EXPECT_FALSE(got.empty());

  // One extra layer: every 3D cell sharing a node with a removed one, and nothing else.
  insert::detect_undesired_volume(*k.ctx, k.offset, 1);
  const Detection d1 = k.ctx->detection;
  std::vector<bool> near(m.num_points(), false);
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (dimension(m.cell_types[c]) == 3 && d0.removed(TargetCell(c)))
      for (index_t v : m.cell(c)) near[v] = true;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) != 3) continue;
    const auto n = m.cell(c);
    const bool expect = std::any_of(n.begin(), n.end(), [&](index_t v) { return near[v]; });
    EXPECT_EQ(d1.removed(TargetCell(c)), expect) << "cell " << c << " with one extra layer";
    if (expect && !d0.removed(TargetCell(c))) EXPECT_EQ(d1.cell_removal[c], Removal::extra_layer);
  }

  // Deterministic, and the threads only speed up the node classification.
  insert::detect_undesired_volume(*k.ctx, k.offset, 0, 2);
  EXPECT_EQ(k.ctx->detection.cell_removal, d0.cell_removal);
  EXPECT_EQ(k.ctx->detection.terminal_nodes, d0.terminal_nodes);
  EXPECT_EQ(k.ctx->detection.terminal_faces.size(), d0.terminal_faces.size());
}

MeshArrays ball(double r = 0.3, int subdivisions = 1) {
  gen::BallSpec b;
  b.radius = r;
  b.subdivisions = subdivisions;
  return gen::tet_ball(b);
}

gen::BoxSpec box8(double jitter = 0.0, std::uint64_t seed = 0) {
  gen::BoxSpec s;
  s.cells = {8, 8, 8};
  s.jitter = jitter;
  s.seed = seed;
  return s;
}

TEST(DetectVolume, PaperCasesKeepNothingThatReachesIntoSPrime) {
  for (const char* kind : {"paper-fig11", "paper-fig8", "case-cone-tip", "case-coarser-tool"}) {
    auto k = volume::catalog_case(kind);
    expect_removal_properties(*k);
  }
}

TEST(DetectVolume, ToolSmallerThanACellRemovesTheCellThatHoldsIt) {
  auto k = volume::catalog_case("case-smaller-than-cell");
  expect_removal_properties(*k);
  insert::detect_undesired_volume(*k->ctx, k->offset, 0);
  const Detection& d = k->ctx->detection;
  EXPECT_EQ(d.removed_node_inside, 0u);
  std::size_t removed = 0;
  for (std::size_t c = 0; c < k->target.num_cells(); ++c) removed += d.removed(TargetCell(c));
  EXPECT_EQ(removed, 1u) << "the sphere lies inside one hex and meets none of its faces";
}

TEST(DetectVolume, EveryTargetType) {
  std::vector<std::unique_ptr<Case>> cases;
  cases.push_back(std::make_unique<Case>("hex-jittered", gen::hex_box(box8(0.1, 7)), ball()));
  cases.push_back(std::make_unique<Case>("tet-5", gen::tet_box(box8(), 5), ball()));
  cases.push_back(std::make_unique<Case>("tet-6-jittered", gen::tet_box(box8(0.1, 3), 6), ball()));
  cases.push_back(std::make_unique<Case>("prism", gen::prism_box(box8(0.05, 5)), ball(0.28)));
  for (std::uint64_t seed : {1, 2, 3})
    cases.push_back(std::make_unique<Case>("hybrid seed " + std::to_string(seed), gen::hybrid_box(box8(0.05, seed)),
                                           ball(0.32)));
  for (auto& k : cases) expect_removal_properties(*k);
}

TEST(DetectVolume, GmshBoundaryCellsFollowTheirVolumeCells) {
  const MeshArrays t = volume::gmsh_style(gen::hex_box(box8()), 0.5, 0.5);
  Case k("gmsh-style", t, ball());
  expect_removal_properties(k);
  insert::detect_undesired_volume(*k.ctx, k.offset, 0);
  const Detection& d = k.ctx->detection;
  // The embedded plane and line pass through the ball: some of them go, the box's skin stays.
  std::array<std::size_t, 4> removed_by_tag{};
  for (std::size_t c = 0; c < t.num_cells(); ++c)
    if (d.removed(TargetCell(c))) ++removed_by_tag[t.cell_data.at("gmsh:physical")[c] % 10];
  EXPECT_EQ(removed_by_tag[1], 0u) << "boundary faces of the box";
  EXPECT_GT(removed_by_tag[2], 0u) << "faces of the embedded plane";
  EXPECT_GT(removed_by_tag[3], 0u) << "embedded lines";
}

TEST(DetectVolume, AnOrphanSurfaceCellIsJudgedByItself) {
  // A triangle that bounds no 3D cell: across the ball it goes, far from it it stays.
  MeshArrays t = gen::hex_box(box8());
  const index_t n = static_cast<index_t>(t.points.size());
  t.points.push_back({0.45, 0.45, 0.5});
  t.points.push_back({0.55, 0.45, 0.5});
  t.points.push_back({0.5, 0.55, 0.5});
  t.points.push_back({0.01, 0.01, 0.01});
  t.points.push_back({0.03, 0.01, 0.01});
  t.points.push_back({0.02, 0.03, 0.01});
  t.add_cell(CellType::triangle, {n, n + 1, n + 2});
  t.add_cell(CellType::triangle, {n + 3, n + 4, n + 5});
  Case k("orphans", t, ball());
  expect_removal_properties(k);
  const Detection& d = k.ctx->detection;
  EXPECT_TRUE(d.removed(TargetCell(t.num_cells() - 2)));
  EXPECT_FALSE(d.removed(TargetCell(t.num_cells() - 1)));
}

TEST(DetectVolume, EveryToolType) {
  std::vector<std::unique_ptr<Case>> cases;
  cases.push_back(std::make_unique<Case>("hex cube", gen::hex_box(box8()), hex_tool({0.3, 0.32, 0.34}, {0.7, 0.66, 0.69}, {3, 3, 3})));
  cases.push_back(std::make_unique<Case>("warped hex block", gen::hex_box(box8()),
                                         volume::jittered(hex_tool({0.3, 0.32, 0.34}, {0.7, 0.66, 0.69}, {2, 3, 2}), 0.01, 5)));
  cases.push_back(std::make_unique<Case>("triangle shell", gen::tet_box(box8(0.05, 9), 6), uv_sphere({0.52, 0.49, 0.5}, 0.27, 7, 11)));
  for (auto& k : cases) expect_removal_properties(*k);
}

TEST(DetectVolume, RotatedCases) {
  for (const char* kind : {"paper-fig11", "paper-fig8"})
    for (std::uint64_t seed : {2, 3}) {
      auto k = volume::catalog_case(kind, 1.1, "rotate", seed);
      expect_removal_properties(*k);
    }
}

TEST(DetectVolume, WithTheOffsetOfMakeOffset) {
  // S' as the pipeline makes it (offset.hpp: 0.5 d_m along the normals, halved where needed).
  for (const char* kind : {"paper-fig11", "paper-fig8", "case-cone-tip", "case-coarser-tool"}) {
    auto k = volume::catalog_case(kind, 0.0);
    ASSERT_TRUE(k->offset.ok()) << kind;
    expect_removal_properties(*k);
  }
}

TEST(DetectVolume, SeededRandomCases) {
  // Explicit seeds (each case's name, printed on failure, starts with its seed); explore more
  // with NHMD_RANDOM_CASES=N and NHMD_RANDOM_FIRST_SEED=S in the environment.
  const auto [first, count] = volume::random_seeds(16);
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    auto k = volume::random_case(seed);
    expect_removal_properties(*k);
  }
}

}  // namespace
}  // namespace nhmd::test
