// S'', the extraction of S' by the target's cells (insert/extract.hpp), judged after the moves
// by the test's own geometry (volume_cases.hpp) and, where built, by the oracles of reference/
// on the kept cells at their moved positions: every kept 3D cell valid over its whole extent,
// no kept cells overlapping, S'' meeting no part of S, every S'' node outside S, the counts
// and lists of the Extraction true to the positions, full moves ending on S'.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <iostream>
#include <set>

#include <fmt/format.h>

#include "generators/box.hpp"
#include "generators/tet_ball.hpp"
#include "geometry/cell_validity.hpp"
#include "insert/detect_volume.hpp"
#include "insert/extract.hpp"
#include "support/insert_cases.hpp"
#include "volume_cases.hpp"

#ifdef NHMD_HAVE_REFERENCE
#include "reference/check.hpp"
#endif

namespace nhmd::test {
namespace {

using insert::Extraction;
using insert::ExtractionOptions;
using insert::TargetCell;
using volume::Case;

// Distance from p to the closed triangle abc (a measurement).
double point_triangle_distance(const geo::Point3& p, const geo::Point3& a, const geo::Point3& b, const geo::Point3& c) {
  // Ericson, Real-Time Collision Detection 5.1.5.
  using namespace geo;
  const Vec3 ab = sub(b, a), ac = sub(c, a), ap = sub(p, a);
  const double d1 = dot(ab, ap), d2 = dot(ac, ap);
  auto dist = [&](const Point3& q) { return std::sqrt(distance2(p, q)); };
  if (d1 <= 0 && d2 <= 0) return dist(a);
  const Vec3 bp = sub(p, b);
  const double d3 = dot(ab, bp), d4 = dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return dist(b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return dist(add(a, scale(ab, d1 / (d1 - d3))));
  const Vec3 cp = sub(p, c);
  const double d5 = dot(ab, cp), d6 = dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return dist(c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return dist(add(a, scale(ac, d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return dist(add(b, scale(sub(c, b), (d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double denom = 1 / (va + vb + vc);
  return dist(add(a, add(scale(ab, vb * denom), scale(ac, vc * denom))));
}

// The kept cells of the target at ctx.target_points, as a mesh for the oracles.
MeshArrays kept_mesh(const Case& k) {
  MeshArrays m;
  m.points = k.ctx->target_points;
  for (std::size_t c = 0; c < k.target.num_cells(); ++c)
    if (!k.ctx->detection.removed(TargetCell(c))) m.add_cell(k.target.cell_types[c], k.target.cell(c));
  return m;
}

struct Shares {
  std::size_t nodes = 0, full = 0, shortened = 0, dropped = 0;
  double min_quality = 1, mean_quality = 1;  // scaled Jacobian bound of the modified 3D cells
  double detect_ms = 0, extract_ms = 0;
};

double ms_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Runs the removal and the extraction and checks every property of extract.hpp on its own.
Shares expect_extraction_properties(Case& k, const ExtractionOptions& options = {}, int extra_layers = 0) {
  SCOPED_TRACE(k.name);
  const MeshArrays& t = k.target;
  const auto t0 = std::chrono::steady_clock::now();
  insert::detect_undesired_volume(*k.ctx, k.offset, extra_layers);
  const double detect_ms = ms_since(t0);
  const insert::Detection& det = k.ctx->detection;
  const auto t1 = std::chrono::steady_clock::now();
  const Extraction ex = insert::extract_offset(*k.ctx, k.offset, options);
  const double extract_ms = ms_since(t1);
  EXPECT_TRUE(ex.ok()) << (ex.failures.empty() ? "" : ex.failures.front());
  const std::vector<geo::Point3>& pts = k.ctx->target_points;
  EXPECT_EQ(pts.size(), t.points.size());

  // S'' nodes, their faces (at the input positions) and the kept cells around them.
  std::set<index_t> s2_nodes;
  for (const auto& f : ex.faces)
    for (int i = 0; i < f.size; ++i) s2_nodes.insert(f.nodes[i]);
  EXPECT_EQ(ex.faces.size(), det.terminal_faces.size());
  EXPECT_FALSE(s2_nodes.empty());

  // Only S'' nodes move; moved_nodes lists exactly the nodes that moved; the counts add up.
  std::vector<index_t> moved;
  for (index_t v = 0; v < t.points.size(); ++v)
    if (pts[v] != t.points[v]) {
      moved.push_back(v);
      EXPECT_TRUE(s2_nodes.count(v)) << "node " << v << " moved but is not on S''";
    }
  EXPECT_EQ(ex.moved_nodes, moved);
  EXPECT_EQ(ex.moves_full + ex.moves_shortened, moved.size());
  EXPECT_EQ(ex.moves_full + ex.moves_shortened + ex.moves_dropped, s2_nodes.size());
  std::vector<TargetCell> modified;
  for (std::size_t c = 0; c < t.num_cells(); ++c) {
    if (det.removed(TargetCell(c))) continue;
    const auto n = t.cell(c);
    if (std::any_of(n.begin(), n.end(), [&](index_t v) { return pts[v] != t.points[v]; }))
      modified.push_back(TargetCell(c));
  }
  EXPECT_EQ(ex.modified_cells, modified);

  // Every kept cell valid (3D: whole cell, exact; 2D: no three consecutive collinear corners).
  for (std::size_t c = 0; c < t.num_cells(); ++c) {
    if (det.removed(TargetCell(c))) continue;
    std::vector<geo::Vec3> corners;
    for (index_t v : t.cell(c)) corners.push_back(pts[v]);
    const int dim = dimension(t.cell_types[c]);
    if (dim == 3)
      EXPECT_EQ(geo::whole_cell_validity(t.cell_types[c], corners), geo::CellValidity::valid) << "kept cell " << c;
    if (dim == 2)
      for (std::size_t i = 0; i < corners.size(); ++i)
        EXPECT_FALSE(geo::collinear(corners[(i + corners.size() - 1) % corners.size()], corners[i],
                                    corners[(i + 1) % corners.size()]))
            << "kept 2D cell " << c;
  }

  // S'' at the moved positions meets no part of S (quads of both by both triangulations), and
  // its nodes lie strictly outside S.
  const OwnSurface s_own = own_tool_surface(k.tool);
  const volume::OwnGuard guard_s(s_own);
  const OwnInside in_s(s_own);
  for (const auto& f : ex.faces) {
    auto p = [&](int i) { return pts[f.nodes[i]]; };
    if (f.size == 3) EXPECT_FALSE(guard_s.meets(p(0), p(1), p(2))) << "S'' triangle meets S";
    else
      for (const auto& q : quad_both_splits) EXPECT_FALSE(guard_s.meets(p(q[0]), p(q[1]), p(q[2]))) << "S'' quad meets S";
  }
  for (index_t v : s2_nodes) EXPECT_EQ(in_s.side(pts[v]), OwnSide::outside) << "S'' node " << v;

  // A move is along the ray and within the bound; a full move ends on S' (a measurement).
  const OwnSurface offset_own = volume::own_offset_surface(k);
  std::size_t on_offset = 0;
  for (index_t v : moved) {
    double shortest = std::numeric_limits<double>::infinity();
    for (const auto& f : ex.faces)
      for (int i = 0; i < f.size; ++i) {
        const index_t a = f.nodes[i], b = f.nodes[(i + 1) % f.size];
        if (a == v || b == v) shortest = std::min(shortest, std::sqrt(geo::distance2(t.points[a], t.points[b])));
      }
    EXPECT_LE(std::sqrt(geo::distance2(pts[v], t.points[v])), options.max_ray * shortest * (1 + 1e-12)) << "node " << v;
    double nearest = std::numeric_limits<double>::infinity();
    for (const auto& tri : offset_own.triangles)
      nearest = std::min(nearest, point_triangle_distance(pts[v], offset_own.points[tri[0]], offset_own.points[tri[1]],
                                                          offset_own.points[tri[2]]));
    on_offset += nearest < 1e-9;
  }
  EXPECT_EQ(on_offset, ex.moves_full) << "full moves end on S', shortened ones do not";

#ifdef NHMD_HAVE_REFERENCE
  // The oracles on the kept cells at their moved positions: valid, conforming, no overlap.
  const ref::CheckReport r = ref::check_mesh(kept_mesh(k));
  EXPECT_TRUE(r.passed()) << ref::summary_text(r);
#endif

  // The same inputs give the same positions, bit for bit.
  const std::vector<geo::Point3> first = pts;
  const Extraction again = insert::extract_offset(*k.ctx, k.offset, options);
  EXPECT_EQ(k.ctx->target_points, first);
  EXPECT_EQ(again.moved_nodes, ex.moved_nodes);
  Shares s{s2_nodes.size(), ex.moves_full, ex.moves_shortened, ex.moves_dropped};
  s.detect_ms = detect_ms;
  s.extract_ms = extract_ms;
  double sum = 0;
  std::size_t n3 = 0;
  for (TargetCell c : ex.modified_cells) {
    if (dimension(t.cell_types[c.value]) != 3) continue;
    std::vector<geo::Vec3> corners;
    for (index_t v : t.cell(c.value)) corners.push_back(pts[v]);
    const double q = geo::scaled_jacobian_bound(t.cell_types[c.value], corners);
    s.min_quality = std::min(s.min_quality, q);
    sum += q;
    ++n3;
  }
  if (n3) s.mean_quality = sum / static_cast<double>(n3);
  return s;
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

std::string percent(std::size_t part, std::size_t all) {
  return fmt::format("{:.1f}%", all ? 100.0 * static_cast<double>(part) / static_cast<double>(all) : 0.0);
}

TEST(ExtractOffset, PaperCasesMoveOntoSPrimeAndKeepEveryCellValid) {
  // With the options' defaults, and with the paper's recipe alone (one projection pass, no
  // quality floor), where only the exact checks stand between a move and a broken cell.
  ExtractionOptions paper;
  paper.retry_passes = 0;
  paper.min_quality = 0;
  for (const char* kind : {"paper-fig11", "paper-fig8", "case-cone-tip", "case-coarser-tool"})
    for (const bool defaults : {true, false}) {
      auto k = volume::catalog_case(kind);
      const Shares s = expect_extraction_properties(*k, defaults ? ExtractionOptions{} : paper);
      EXPECT_GT(s.full, 0u);
      std::cout << fmt::format("{} ({}): {} S'' nodes, moved fully {}, shortened {}, dropped {}; modified cells' "
                               "scaled Jacobian min {:.3f} mean {:.3f}; removal {:.1f} ms, extraction {:.1f} ms\n",
                               kind, defaults ? "defaults" : "paper only", s.nodes, percent(s.full, s.nodes),
                               percent(s.shortened, s.nodes), percent(s.dropped, s.nodes), s.min_quality,
                               s.mean_quality, s.detect_ms, s.extract_ms);
    }
}

TEST(ExtractOffset, EveryTargetType) {
  std::vector<std::unique_ptr<Case>> cases;
  cases.push_back(std::make_unique<Case>("hex-jittered", gen::hex_box(box8(0.1, 7)), ball()));
  cases.push_back(std::make_unique<Case>("tet-5", gen::tet_box(box8(), 5), ball()));
  cases.push_back(std::make_unique<Case>("tet-6-jittered", gen::tet_box(box8(0.1, 3), 6), ball()));
  cases.push_back(std::make_unique<Case>("prism", gen::prism_box(box8(0.05, 5)), ball(0.28)));
  for (std::uint64_t seed : {1, 2, 3})
    cases.push_back(std::make_unique<Case>("hybrid seed " + std::to_string(seed), gen::hybrid_box(box8(0.05, seed)),
                                           ball(0.32)));
  for (auto& k : cases) {
    const Shares s = expect_extraction_properties(*k);
    EXPECT_GT(s.full + s.shortened, 0u) << k->name;
  }
}

TEST(ExtractOffset, GmshBoundaryCellsMoveWithTheirNodes) {
  Case k("gmsh-style", volume::gmsh_style(gen::hex_box(box8()), 0.5, 0.5), ball());
  expect_extraction_properties(k);
  // A kept 2D cell or line is still a face or edge of a kept 3D cell (same nodes, so it moved
  // with them); the modified cells include the embedded plane's faces at moved nodes.
  const MeshArrays& t = k.target;
  const insert::Detection& det = k.ctx->detection;
  std::size_t modified_2d = 0;
  const Extraction ex = insert::extract_offset(*k.ctx, k.offset);
  for (TargetCell c : ex.modified_cells) modified_2d += dimension(t.cell_types[c.value]) == 2;
  EXPECT_GT(modified_2d, 0u);
  for (std::size_t c = 0; c < t.num_cells(); ++c) {
    if (det.removed(TargetCell(c)) || dimension(t.cell_types[c]) == 3) continue;
    const auto n = t.cell(c);
    bool owned = false;
    for (std::size_t o = 0; o < t.num_cells() && !owned; ++o) {
      if (dimension(t.cell_types[o]) != 3 || det.removed(TargetCell(o))) continue;
      const auto on = t.cell(o);
      owned = std::all_of(n.begin(), n.end(), [&](index_t v) { return std::find(on.begin(), on.end(), v) != on.end(); });
    }
    EXPECT_TRUE(owned) << "kept cell " << c << " bounds no kept 3D cell";
  }
}

TEST(ExtractOffset, AFarOffsetIsShortenedOrDroppedWhereItWouldBreakCells) {
  // S' at 1.9 times the ball, with a long ray: full moves would invert kept cells or cross each
  // other; the guard shortens or drops them and every property still holds.
  Case k("far offset", gen::hex_box(box8()), ball(0.2), 1.9);
  ExtractionOptions o;
  o.max_ray = 6;
  o.min_quality = 0;  // the exact checks alone
  const Shares s = expect_extraction_properties(k, o);
  EXPECT_GT(s.shortened + s.dropped, 0u);
  EXPECT_GT(s.full + s.shortened, 0u);
}

TEST(ExtractOffset, LongRaysFromABigHoleConverge) {
  // Two extra layers make the hole wide around a small S'; with long rays the nodes of S''
  // converge onto it, and S'' faces would cross one another where nothing else stops them.
  for (const double factor : {1.1, 1.5}) {
    Case k("big hole", gen::hex_box(box8()), ball(0.15), factor);
    ExtractionOptions o;
    o.max_ray = 12;
    o.min_quality = 0;
    o.retry_passes = 0;
    const Shares s = expect_extraction_properties(k, o, 2);
    EXPECT_GT(s.full + s.shortened, 0u);
  }
}

TEST(ExtractOffset, NoMoveLeavesTheInputPositions) {
  auto k = volume::catalog_case("paper-fig11");
  insert::detect_undesired_volume(*k->ctx, k->offset, 0);
  ExtractionOptions o;
  o.move = false;
  const Extraction ex = insert::extract_offset(*k->ctx, k->offset, o);
  EXPECT_TRUE(ex.ok());
  EXPECT_EQ(k->ctx->target_points, k->target.points);
  EXPECT_TRUE(ex.moved_nodes.empty());
  EXPECT_TRUE(ex.modified_cells.empty());
  EXPECT_EQ(ex.faces.size(), k->ctx->detection.terminal_faces.size());
}

TEST(ExtractOffset, AnSDoublePrimeThatMeetsSIsAFailureAndNothingMoves) {
  // Keep a cell that meets S (as a wrong removal would): the extraction must refuse to build
  // on it, naming the place, and leave every node where it was.
  auto k = volume::catalog_case("paper-fig11");
  insert::detect_undesired_volume(*k->ctx, k->offset, 0);
  insert::Detection& d = k->ctx->detection;
  const OwnSurface s_own = own_tool_surface(k->tool);
  const volume::OwnGuard guard_s(s_own);
  std::size_t flipped = invalid_index;
  for (std::size_t c = 0; c < k->target.num_cells() && flipped == invalid_index; ++c)
    for (const auto& tri : volume::face_triangles(k->target, c, k->target.points))
      if (guard_s.meets(tri[0], tri[1], tri[2])) {
        flipped = c;
        break;
      }
  ASSERT_NE(flipped, invalid_index);
  d.cell_removal[flipped] = insert::Removal::kept;
  insert::mark_terminals(k->target, k->ctx->target_mesh, d);
  const Extraction ex = insert::extract_offset(*k->ctx, k->offset);
  EXPECT_FALSE(ex.ok());
  ASSERT_FALSE(ex.failures.empty());
  EXPECT_NE(ex.failures.front().find("before any move"), std::string::npos) << ex.failures.front();
  EXPECT_EQ(k->ctx->target_points, k->target.points);
  EXPECT_TRUE(ex.moved_nodes.empty());
}

TEST(ExtractOffset, EveryToolType) {
  std::vector<std::unique_ptr<Case>> cases;
  cases.push_back(std::make_unique<Case>("hex cube", gen::hex_box(box8()), hex_tool({0.3, 0.32, 0.34}, {0.7, 0.66, 0.69}, {3, 3, 3})));
  cases.push_back(std::make_unique<Case>("warped hex block", gen::hex_box(box8()),
                                         volume::jittered(hex_tool({0.3, 0.32, 0.34}, {0.7, 0.66, 0.69}, {2, 3, 2}), 0.01, 5)));
  cases.push_back(std::make_unique<Case>("triangle shell", gen::tet_box(box8(0.05, 9), 6), uv_sphere({0.52, 0.49, 0.5}, 0.27, 7, 11)));
  for (auto& k : cases) expect_extraction_properties(*k);
}

TEST(ExtractOffset, RotatedCases) {
  for (const char* kind : {"paper-fig11", "paper-fig8"}) {
    auto k = volume::catalog_case(kind, 1.1, "rotate", 2);
    expect_extraction_properties(*k);
  }
}

TEST(ExtractOffset, WithTheOffsetOfMakeOffset) {
  // S' as the pipeline makes it (offset.hpp: 0.5 d_m along the normals, halved where needed).
  for (const char* kind : {"paper-fig11", "paper-fig8", "case-cone-tip", "case-coarser-tool"}) {
    auto k = volume::catalog_case(kind, 0.0);
    ASSERT_TRUE(k->offset.ok()) << kind;
    const Shares s = expect_extraction_properties(*k);
    std::cout << fmt::format("{} (make_offset): {} S'' nodes, moved fully {}, shortened {}, dropped {}; modified "
                             "cells' scaled Jacobian min {:.3f} mean {:.3f}; removal {:.1f} ms, extraction {:.1f} ms\n",
                             kind, s.nodes, percent(s.full, s.nodes), percent(s.shortened, s.nodes),
                             percent(s.dropped, s.nodes), s.min_quality, s.mean_quality, s.detect_ms, s.extract_ms);
  }
}

TEST(ExtractOffset, SeededRandomCases) {
  // Explicit seeds (each case's name, printed on failure, starts with its seed); explore more
  // with NHMD_RANDOM_CASES=N and NHMD_RANDOM_FIRST_SEED=S in the environment.
  const auto [first, count] = volume::random_seeds(10);
  for (std::uint64_t seed = first; seed < first + count; ++seed) {
    auto k = volume::random_case(seed);
    expect_extraction_properties(*k);
  }
}

}  // namespace
}  // namespace nhmd::test
