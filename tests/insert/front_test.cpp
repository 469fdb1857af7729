// The two-step advancing front (src/insert/front.hpp, paper 3.3) on its own, before the
// offset and the extraction exist: S'' is the terminal faces of the detection (unmoved, so the
// gap between the target's staircase and S is wider than after extraction, but real) and S'''
// is S. Every property is decided here, by the test's own code: each cell valid over its whole
// extent (whole_cell_validity, exact), the cells meet face to face (every interior face of the
// fillers twice with opposite orientations, every S'' and S''' face once, reversed, a quad by a
// quad), the fillers' volume is the gap's (face-fan volumes of tests/support/mesh_checks, to
// 1e-12 relative), and no filler reaches into the tool (every added point and every cell's
// centroid outside S by the tests' own exact inside test, tests/support/own_inside.hpp, and no
// cell face crossing S's triangles).
// Borrowed from the code under test, said here: whole_cell_validity and improper_intersection
// (src/geometry) decide validity and crossings, as the guard does; the reference oracles judge
// them independently in the pipeline's tests.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "generators/box.hpp"
#include "generators/shells.hpp"
#include "generators/rng.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"
#include "geometry/cell_validity.hpp"
#include "geometry/overlap.hpp"
#include "insert/context.hpp"
#include "insert/detect.hpp"
#include "insert/front.hpp"
#include "support/insert_cases.hpp"
#include "support/mesh_checks.hpp"
#include "support/own_inside.hpp"

namespace nhmd::test {
namespace {

using insert::FrontFace;
using insert::WorkNode;

struct FrontCase {
  MeshArrays target, tool;
};

struct FrontRun {
  std::unique_ptr<insert::InsertionContext> ctx;
  std::vector<FrontFace> s2, s3;
  insert::VolumeConnection result;
  int rooms = 0;  // room rounds run
};

// S'' from the detection's terminal faces, S''' = S, and the front; where it fails, the room
// rounds the pipeline runs (make_room around the stuck nodes, at most `rooms` times).
FrontRun run_front(const FrontCase& c, bool paper_only = false, int rooms = 0) {
  FrontRun r;
  r.ctx = std::make_unique<insert::InsertionContext>(c.target, c.tool, "tool");
  insert::InsertionContext& ctx = *r.ctx;
  insert::detect_undesired(ctx, 0);
  for (int round = 0;; ++round) {
    (void)ctx.index_work_region();
    r.s2.clear();
    r.s3.clear();
    for (const insert::TerminalFace& f : ctx.detection.terminal_faces) {
      FrontFace ff;
      ff.size = f.size;
      for (int i = 0; i < f.size; ++i) ff.nodes[i] = ctx.work.target(f.nodes[i]);
      r.s2.push_back(ff);
    }
    for (const auto& f : ctx.S.faces()) {
      FrontFace ff;
      ff.size = f.size;
      for (int i = 0; i < f.size; ++i) ff.nodes[i] = ctx.work.tool(f.nodes[i]);
      r.s3.push_back(ff);
    }
    r.result = insert::connect_volume(ctx, r.s2, r.s3, paper_only);
    r.rooms = round;
    if (r.result.ok() || round == rooms || insert::make_room(ctx, r.result.stuck_nodes) == 0) break;
  }
  return r;
}

// The work nodes of all cells and faces as one MeshArrays numbering (raw work ids).
std::vector<std::array<double, 3>> work_points(const insert::InsertionContext& ctx) {
  std::vector<std::array<double, 3>> p;
  const index_t n = ctx.work.tool_nodes() + ctx.work.target_nodes() + static_cast<index_t>(ctx.added_points.size());
  for (index_t i = 0; i < n; ++i) p.push_back(ctx.point(ctx.work.from_raw(i)));
  return p;
}

std::vector<index_t> reversed_ids(const FrontFace& f) {
  std::vector<index_t> v = {f.nodes[0].value};
  for (int i = f.size - 1; i >= 1; --i) v.push_back(f.nodes[i].value);
  return v;
}

// The face table of the cells is the oracles' (reference/cell_tables.hpp) through
// check_conforming_volume; here the face matching against S'' and S''' is written out.
std::vector<std::string> front_problems(const FrontRun& r, const MeshArrays& tool) {
  const insert::InsertionContext& ctx = *r.ctx;
  std::vector<std::string> bad;
  if (!r.result.ok()) {
    std::map<std::string, int> why;  // failures by reason (the text after the face)
    for (const auto& f : r.result.failures) ++why[f.substr(f.rfind(")): ") + 4)];
    for (const auto& [w, n] : why) bad.push_back(fmt::format("{} failure(s): {}", n, w));
    bad.push_back("first: " + r.result.failures.front());
    if (std::getenv("NHMD_FRONT_DEBUG") != nullptr)  // the failing pockets, face by face
      for (const auto& fp : r.result.failed_pockets) {
        std::string s = fp.why + ":";
        for (const auto& f : fp.faces) {
          s += " [";
          for (int i = 0; i < f.size; ++i) s += fmt::format("{}{}", i ? " " : "", f.nodes[i].value);
          s += "]";
        }
        std::printf("%s\n", s.c_str());
      }
  }
  MeshArrays cells;
  cells.points = work_points(ctx);
  for (const auto& c : r.result.cells) {
    std::vector<index_t> n;
    std::vector<geo::Vec3> p;
    for (int i = 0; i < num_nodes(c.type); ++i) {
      n.push_back(c.nodes[i].value);
      p.push_back(ctx.point(c.nodes[i]));
    }
    cells.add_cell(c.type, n);
    if (geo::whole_cell_validity(c.type, p) != geo::CellValidity::valid)
      bad.push_back(fmt::format("{} {} not valid", name(c.type), fmt::join(n, " ")));
  }

  // Every face of a 3D cell: in two cells, opposite; or once, and then equal (as an oriented
  // polygon) to a reversed S'' / S''' face; and every such face used once.
  std::map<std::vector<index_t>, std::vector<std::vector<index_t>>> faces;
  static constexpr int tet[4][3] = {{0, 2, 1}, {0, 1, 3}, {1, 2, 3}, {2, 0, 3}};
  static constexpr int pyr[5][4] = {{0, 3, 2, 1}, {0, 1, 4, -1}, {1, 2, 4, -1}, {2, 3, 4, -1}, {3, 0, 4, -1}};
  static constexpr int pri[5][4] = {{0, 2, 1, -1}, {3, 4, 5, -1}, {0, 1, 4, 3}, {1, 2, 5, 4}, {2, 0, 3, 5}};
  static constexpr int hex[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  auto canon = [](std::vector<index_t> f) {  // rotation starting at the smallest id
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
    return f;
  };
  auto sorted = [](std::vector<index_t> f) {
    std::sort(f.begin(), f.end());
    return f;
  };
  for (const auto& c : r.result.cells) {
    auto add = [&](const int* local, int size) {
      std::vector<index_t> f;
      for (int i = 0; i < size && local[i] >= 0; ++i) f.push_back(c.nodes[local[i]].value);
      faces[sorted(f)].push_back(canon(f));
    };
    if (c.type == CellType::tetrahedron)
      for (const auto& f : tet) add(f, 3);
    if (c.type == CellType::pyramid)
      for (const auto& f : pyr) add(f, 4);
    if (c.type == CellType::prism)
      for (const auto& f : pri) add(f, 4);
    if (c.type == CellType::hexahedron)
      for (const auto& f : hex) add(f, 4);
  }
  std::map<std::vector<index_t>, std::vector<index_t>> boundary;  // sorted -> the face the cell must have
  for (const auto* side : {&r.s2, &r.s3})
    for (const auto& f : *side) {
      std::vector<index_t> g = reversed_ids(f);
      if (!boundary.emplace(sorted(g), canon(g)).second) bad.push_back("an S''/S''' face twice");
    }
  for (const auto& [key, uses] : faces) {
    auto b = boundary.find(key);
    if (b != boundary.end()) {
      if (uses.size() != 1 || uses[0] != b->second)
        bad.push_back(fmt::format("boundary face {} met by {} cell face(s) or the wrong way", fmt::join(key, " "), uses.size()));
      boundary.erase(b);
      continue;
    }
    if (uses.size() != 2) {
      bad.push_back(fmt::format("interior face {} in {} cell(s)", fmt::join(key, " "), uses.size()));
      continue;
    }
    std::vector<index_t> rev = {uses[1][0]};
    rev.insert(rev.end(), uses[1].rbegin(), uses[1].rend() - 1);
    if (canon(rev) != uses[0]) bad.push_back(fmt::format("interior face {} twice in one direction", fmt::join(key, " ")));
  }
  for (const auto& [key, f] : boundary) bad.push_back(fmt::format("S''/S''' face {} met by no cell", fmt::join(key, " ")));
  // Volume: the fillers' against the gap's (the same face-fan formula on both).
  MeshArrays gap;
  gap.points = cells.points;
  for (const auto* side : {&r.s2, &r.s3})
    for (const auto& f : *side) gap.add_cell(f.size == 3 ? CellType::triangle : CellType::quadrilateral, reversed_ids(f));
  const double vc = gen_test::volume_3d(cells), vg = gen_test::enclosed_volume(gap);
  if (!(std::abs(vc - vg) <= 1e-12 * std::abs(vg)) || !(vg > 0))
    bad.push_back(fmt::format("volume of the fillers {} != volume of the gap {}", vc, vg));
  // Nothing inside the tool.
  const OwnSurface surf = own_tool_surface(tool);
  const OwnInside inside(surf);
  for (std::size_t k = 0; k < ctx.added_points.size(); ++k)
    if (inside.side(ctx.added_points[k]) != OwnSide::outside) bad.push_back(fmt::format("added point {} not outside the tool", k));
  // No cell face crosses S (both triangulations of a quad face; exact, geo::improper_intersection,
  // borrowed from src/geometry as tests/support/insert_cases.hpp says for its own checks).
  std::vector<geo::IdSimplex> tool_tris;
  for (const auto& t : surf.triangles) {
    geo::IdSimplex s{3, {ctx.work.tool(t[0]).value, ctx.work.tool(t[1]).value, ctx.work.tool(t[2]).value}, {}};
    for (int i = 0; i < 3; ++i) s.p[i] = surf.points[t[i]];
    tool_tris.push_back(s);
  }
  std::size_t crossing = 0;
  for (const auto& [key, uses] : faces) {
    const std::vector<index_t>& f = uses[0];
    std::vector<std::array<int, 3>> tris = {{0, 1, 2}};
    if (f.size() == 4) tris = {{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}};
    for (const auto& t : tris) {
      geo::IdSimplex s{3, {f[t[0]], f[t[1]], f[t[2]]}, {}};
      for (int i = 0; i < 3; ++i) s.p[i] = cells.points[s.ids[i]];
      geo::Box3 b = geo::bounding_box(s.p[0], s.p[1], s.p[2]);
      for (const auto& u : tool_tris) {
        if (!b.overlaps(geo::bounding_box(u.p[0], u.p[1], u.p[2]))) continue;
        // A cell standing on a tool face (the face matching above decides how it meets it).
        if (std::all_of(u.ids.begin(), u.ids.end(), [&](index_t v) { return std::find(f.begin(), f.end(), v) != f.end(); }))
          continue;
        crossing += geo::improper_intersection(s, u);
      }
    }
  }
  if (crossing > 0) bad.push_back(fmt::format("{} cell face triangle(s) cross the tool's surface", crossing));
  for (const auto& c : r.result.cells) {
    std::array<double, 3> g{0, 0, 0};
    for (int i = 0; i < num_nodes(c.type); ++i)
      for (int k = 0; k < 3; ++k) g[k] += ctx.point(c.nodes[i])[k] / num_nodes(c.type);
    if (inside.side(g) != OwnSide::outside) bad.push_back(fmt::format("a {} has its centroid in the tool", name(c.type)));
  }
  return bad;
}

// S'' edges in one face only (0: S'' is closed, as part 2 needs).
std::size_t s2_open_edges(const std::vector<FrontFace>& s2) {
  std::map<std::pair<index_t, index_t>, int> uses;
  for (const auto& f : s2)
    for (int i = 0; i < f.size; ++i) ++uses[std::minmax(f.nodes[i].value, f.nodes[(i + 1) % f.size].value)];
  return static_cast<std::size_t>(std::count_if(uses.begin(), uses.end(), [](const auto& u) { return u.second == 1; }));
}

// One line per case: counts, remedies, and the quality of the cells made (min and mean of
// the whole-cell scaled Jacobian per type, a measure in floating point).
void print_summary(const FrontRun& r, const char* what) {
  const auto& v = r.result;
  std::map<CellType, int> per;
  std::map<CellType, std::pair<double, double>> quality;  // min, sum
  for (const auto& cell : v.cells) {
    std::vector<geo::Vec3> p;
    for (int i = 0; i < num_nodes(cell.type); ++i) p.push_back(r.ctx->point(cell.nodes[i]));
    const double q = geo::scaled_jacobian_bound(cell.type, p);
    auto [it, fresh] = quality.emplace(cell.type, std::pair<double, double>{q, 0});
    it->second.first = std::min(it->second.first, q);
    it->second.second += q;
    ++per[cell.type];
  }
  std::string qs;
  for (const auto& [t, mq] : quality) qs += fmt::format(" {} {:.3f}/{:.3f}", name(t), mq.first, mq.second / per[t]);
  std::printf("%s: S'' %zu faces, S''' %zu; sides %zu tri %zu quad; pockets %zu cell %zu star %zu s3; remedies point %zu side %zu; "
              "cells hex %d prism %d pyr %d tet %d; failures %zu; room rounds %d; min/mean scaled J:%s\n",
              what, r.s2.size(), r.s3.size(), v.side_triangles, v.side_quads, v.pockets_primitive, v.pockets_star,
              v.pockets_s3, v.remedy_point, v.remedy_side, per[CellType::hexahedron], per[CellType::prism],
              per[CellType::pyramid], per[CellType::tetrahedron], v.failures.size(), r.rooms, qs.c_str());
}

void expect_fills(const FrontCase& c, const char* what, int rooms = 0) {
  const FrontRun r = run_front(c, false, rooms);
  const auto bad = front_problems(r, c.tool);
  EXPECT_TRUE(bad.empty()) << what << ": " << joined(bad, 12);
  print_summary(r, what);
}

gen::BoxSpec box(int n) {
  gen::BoxSpec b;
  b.cells = {n, n, n};
  return b;
}

TEST(VolumeFront, TetSphereInHexBox) {  // the paper's Fig. 11
  gen::BallSpec ball;
  ball.subdivisions = 2;
  expect_fills({gen::hex_box(box(8)), gen::tet_ball(ball)}, "hex box, tet sphere");
}

TEST(VolumeFront, HexCubeInHexBox) {
  expect_fills({gen::hex_box(box(6)), hex_tool({0.3, 0.3, 0.3}, {0.7, 0.7, 0.7}, {2, 2, 2})}, "hex box, hex cube");
}

TEST(VolumeFront, TriangleShellInTetBox) {
  expect_fills({gen::tet_box(box(6), 6), gen::tri_sphere({0.5, 0.5, 0.5}, 0.3, 2)}, "tet box, triangle sphere");
}

TEST(VolumeFront, HexCubeInPrismBox) {
  expect_fills({gen::prism_box(box(6)), hex_tool({0.3, 0.3, 0.3}, {0.7, 0.7, 0.7}, {3, 3, 3})}, "prism box, hex cube");
}

// The hybrid box's staircase (pyramids and tets split from cell centres) is jagged where the
// offset and the extraction would smooth it: side faces there cross S'', the front reports
// the stuck nodes, and one room round (make_room, as the pipeline runs it) gets past them.
TEST(VolumeFront, TetSphereInHybridBox) {
  gen::BoxSpec b = box(9);
  b.seed = 7;
  gen::BallSpec ball;
  ball.subdivisions = 2;
  expect_fills({gen::hybrid_box(b), gen::tet_ball(ball)}, "hybrid box, tet sphere", 2);
}

TEST(VolumeFront, HexCubeInHybridBox) {
  gen::BoxSpec b = box(9);
  b.seed = 7;
  expect_fills({gen::hybrid_box(b), hex_tool({0.3, 0.3, 0.3}, {0.7, 0.7, 0.7}, {2, 2, 2})}, "hybrid box, hex cube");
}

TEST(VolumeFront, TriangleShellInHybridBox) {
  gen::BoxSpec b = box(9);
  b.seed = 3;
  expect_fills({gen::hybrid_box(b), gen::tri_sphere({0.5, 0.5, 0.5}, 0.3, 2)}, "hybrid box, triangle sphere", 2);
}

TEST(VolumeFront, TetSphereInPrismBox) {
  gen::BallSpec ball;
  ball.subdivisions = 2;
  expect_fills({gen::prism_box(box(7)), gen::tet_ball(ball)}, "prism box, tet sphere");
}

// A hex shell between two spheres around c (a cubed sphere: each face of a cube in n x n
// quads, projected onto radii r_in and r_out), and its inner faces, oriented towards c: the
// S'' that the offset and the extraction make, a layer parallel to the tool's surface.
struct Shell {
  MeshArrays hexes;
  std::vector<std::array<index_t, 4>> inner;  // target node ids, oriented towards c
};
Shell cubed_sphere_shell(const std::array<double, 3>& c, double r_in, double r_out, int n) {
  Shell s;
  std::map<std::array<int, 4>, index_t> id;  // (i, j, k, layer) on the cube [-n, n]^3
  auto node = [&](std::array<int, 3> g, int layer) {
    auto [it, fresh] = id.emplace(std::array<int, 4>{g[0], g[1], g[2], layer}, static_cast<index_t>(s.hexes.points.size()));
    if (fresh) {
      const double len = std::sqrt(double(g[0]) * g[0] + double(g[1]) * g[1] + double(g[2]) * g[2]);
      const double r = layer == 0 ? r_in : r_out;
      s.hexes.points.push_back({c[0] + r * g[0] / len, c[1] + r * g[1] / len, c[2] + r * g[2] / len});
    }
    return it->second;
  };
  for (int axis = 0; axis < 3; ++axis)
    for (int side : {-n, n})
      for (int a = -n; a < n; a += 2)
        for (int b = -n; b < n; b += 2) {
          auto g = [&](int u, int v) {
            std::array<int, 3> p{};
            p[axis] = side;
            p[(axis + 1) % 3] = u;
            p[(axis + 2) % 3] = v;
            return p;
          };
          const std::array<std::array<int, 3>, 4> q = {g(a, b), g(a + 2, b), g(a + 2, b + 2), g(a, b + 2)};
          std::array<index_t, 4> in{}, out{};
          for (int k = 0; k < 4; ++k) {
            in[k] = node(q[k], 0);
            out[k] = node(q[k], 1);
          }
          // Towards c: (p1 - p0) x (p2 - p0) . (p0 - c) < 0, else reversed.
          const auto& p = s.hexes.points;
          const geo::Vec3 nrm = geo::cross(geo::sub(p[in[1]], p[in[0]]), geo::sub(p[in[2]], p[in[0]]));
          if (geo::dot(nrm, geo::sub(p[in[0]], c)) > 0) {
            std::swap(in[1], in[3]);
            std::swap(out[1], out[3]);
          }
          s.inner.push_back(in);
          // The hex on the inner quad: face (0 3 2 1) outward = towards c = the inner quad.
          s.hexes.add_cell(CellType::hexahedron, {in[0], in[3], in[2], in[1], out[0], out[3], out[2], out[1]});
        }
  return s;
}

// The front between a cubed-sphere shell (its inner faces are S'') and a tet ball of radius
// 0.3 (S''' = S): nearly parallel surfaces at a distance of a fraction of the cells, as the
// extraction leaves them.
TEST(VolumeFront, ParallelLayersAsAfterTheExtraction) {
  // (n, gap): the gap exceeds the sagitta of the shell's quads, so that S'' does not cut S.
  for (const auto& [n, gap] : {std::pair{4, 0.05}, {8, 0.02}, {12, 0.01}}) {
    {
      gen::BallSpec ball;
      ball.subdivisions = 2;
      Shell shell = cubed_sphere_shell({0.5, 0.5, 0.5}, 0.3 + gap, 0.45, n);
      FrontRun r;
      const MeshArrays tool = gen::tet_ball(ball);
      r.ctx = std::make_unique<insert::InsertionContext>(shell.hexes, tool, "tool");
      insert::detect_undesired(*r.ctx, 0);
      ASSERT_TRUE(r.ctx->detection.terminal_faces.empty());
      (void)r.ctx->index_work_region();
      for (const auto& q : shell.inner) {
        FrontFace f;
        f.size = 4;
        for (int k = 0; k < 4; ++k) f.nodes[k] = r.ctx->work.target(q[k]);
        r.s2.push_back(f);
      }
      for (const auto& f : r.ctx->S.faces()) {
        FrontFace ff;
        ff.size = f.size;
        for (int i = 0; i < f.size; ++i) ff.nodes[i] = r.ctx->work.tool(f.nodes[i]);
        r.s3.push_back(ff);
      }
      r.result = insert::connect_volume(*r.ctx, r.s2, r.s3, false);
      const std::string what = fmt::format("cubed shell n={} gap={}, tet sphere", n, gap);
      EXPECT_TRUE(front_problems(r, tool).empty()) << what << ": " << joined(front_problems(r, tool), 12);
      print_summary(r, what.c_str());
    }
  }
}

// Seeded random cases (target types hex, tet (5 and 6 per hex), prism, hybrid x tools tet
// ball, hex cube, triangle sphere; box of 9-12 cells per axis, tool radius, centre and
// rotation random, three cells of room to the box's boundary): each either fills exactly with
// every property above, after at most one room round, or fails with its failures reported and
// stuck nodes named. The seed is printed with each case (NHMD_FRONT_SEED=N runs one). With S''
// unmoved (no offset, no extraction), the gap is one to two cells wide and side faces from
// far S'' nodes can cross one another: 13 of these 15 fill today (the two others, tet boxes:
// side faces that cross, reported); the floor below keeps that from getting worse. The figure the
// issue asks for (1000 cases per type through the pipeline, after the extraction) is the
// pipeline's.
TEST(VolumeFront, SeededRandomCases) {
  const char* targets[] = {"hex", "tet5", "tet6", "prism", "hybrid"};
  const char* tools[] = {"tet ball", "hex cube", "triangle sphere"};
  int filled = 0, cases = 0;
  const char* only = std::getenv("NHMD_FRONT_SEED");  // one case, to look at it
  for (std::uint64_t seed = 1; seed <= 15; ++seed) {
    if (only != nullptr && std::to_string(seed) != only) continue;
    gen::Rng rng(gen::mix64(seed));
    const int t = static_cast<int>(rng.below(5)), k = static_cast<int>(rng.below(3));
    gen::BoxSpec b = box(9 + static_cast<int>(rng.below(4)));
    b.seed = seed;
    MeshArrays target = t == 0   ? gen::hex_box(b)
                        : t == 1 ? gen::tet_box(b, 5)
                        : t == 2 ? gen::tet_box(b, 6)
                        : t == 3 ? gen::prism_box(b)
                                 : gen::hybrid_box(b);
    const double h = 1.0 / b.cells[0];
    // Three cells and the offset of the centre between the tool and the box's boundary, so that
    // the hole (cells touching the tool, one room round) stays inside: S'' closed, part 2.
    const double r = rng.uniform(1.5 * h, 0.5 - 3.3 * h);
    const std::array<double, 3> c = {rng.uniform(0.5 - 0.3 * h, 0.5 + 0.3 * h), rng.uniform(0.5 - 0.3 * h, 0.5 + 0.3 * h),
                                     rng.uniform(0.5 - 0.3 * h, 0.5 + 0.3 * h)};
    MeshArrays tool;
    if (k == 0) {
      gen::BallSpec ball;
      ball.center = c;
      ball.radius = r;
      tool = gen::tet_ball(ball);
    } else if (k == 1) {
      const double a = r / std::sqrt(3.0);
      tool = hex_tool({c[0] - a, c[1] - a, c[2] - a}, {c[0] + a, c[1] + a, c[2] + a}, {2, 2, 2});
    } else {
      tool = gen::tri_sphere(c, r, 2);
    }
    gen::rotate(tool, gen::seeded_rotation(seed), c);
    const std::string what = fmt::format("seed {}: {} box {}^3, {} r={:.3f}", seed, targets[t], b.cells[0], tools[k], r);
    const FrontRun run = run_front({target, tool}, false, 1);
    ASSERT_EQ(s2_open_edges(run.s2), 0u) << what << ": S'' is not closed (the case belongs to part 3)";
    ++cases;
    if (run.result.ok()) {
      ++filled;
      const auto bad = front_problems(run, tool);
      EXPECT_TRUE(bad.empty()) << what << ": " << joined(bad, 12);
    } else {
      EXPECT_EQ(run.result.failed_pockets.size(), run.result.failures.size()) << what;
      EXPECT_FALSE(run.result.stuck_nodes.empty()) << what;
      std::printf("%s: not filled: %s\n", what.c_str(), run.result.failures.front().c_str());
      if (std::getenv("NHMD_FRONT_DEBUG") != nullptr) (void)front_problems(run, tool);
    }
    print_summary(run, what.c_str());
  }
  std::printf("seeded random cases: %d of %d filled\n", filled, cases);
  EXPECT_GE(filled, 13) << "fewer of the seeded cases fill than when this test was written (13 of 15)";
}

// The paper's recipe alone (paper_only): no remedy is counted, and what it cannot fill is
// reported face by face (the S'' face's nodes with their coordinates), with the failing
// pockets for --violations and the stuck nodes for a room round.
TEST(VolumeFront, PaperOnlyRunsNoRemedyAndReportsWhatItCannotFill) {
  const FrontRun cube = run_front({gen::hex_box(box(6)), hex_tool({0.3, 0.3, 0.3}, {0.7, 0.7, 0.7}, {2, 2, 2})}, true);
  EXPECT_TRUE(front_problems(cube, hex_tool({0.3, 0.3, 0.3}, {0.7, 0.7, 0.7}, {2, 2, 2})).empty());
  gen::BallSpec ball;
  ball.subdivisions = 2;
  const FrontCase sphere{gen::hex_box(box(8)), gen::tet_ball(ball)};
  const FrontRun r = run_front(sphere, true);
  for (const FrontRun* run : {&cube, &r}) {
    EXPECT_EQ(run->result.remedy_point, 0u);
    EXPECT_EQ(run->result.remedy_split, 0u);
    EXPECT_EQ(run->result.remedy_side, 0u);
  }
  const auto& v = r.result;
  ASSERT_FALSE(v.ok()) << "the plain recipe filled the unextracted Fig. 11 gap: pick a harder case for this test";
  EXPECT_EQ(v.failed_pockets.size(), v.failures.size());
  std::set<index_t> named;
  for (std::size_t i = 0; i < v.failures.size(); ++i) {
    EXPECT_NE(v.failures[i].find("target node "), std::string::npos) << v.failures[i];
    EXPECT_NE(v.failures[i].find(" ("), std::string::npos) << v.failures[i];  // coordinates
    EXPECT_FALSE(v.failed_pockets[i].why.empty());
    EXPECT_GE(v.failed_pockets[i].faces.size(), 4u);
    // The pocket's first face is its S'' face, reversed; its nodes are the stuck ones.
    const FrontFace& f = v.failed_pockets[i].faces.front();
    for (int k = 0; k < f.size; ++k) {
      ASSERT_TRUE(r.ctx->work.is_target(f.nodes[k]));
      named.insert(r.ctx->work.target_id(f.nodes[k]));
    }
  }
  EXPECT_EQ(std::vector<index_t>(named.begin(), named.end()), v.stuck_nodes);
  // The remedies fill the same case.
  EXPECT_TRUE(run_front(sphere).result.ok());
}

// The same inputs give the same cells and the same added points, bit for bit.
TEST(VolumeFront, Deterministic) {
  gen::BoxSpec b = box(9);
  b.seed = 7;
  gen::BallSpec ball;
  ball.subdivisions = 2;
  const FrontCase c{gen::hybrid_box(b), gen::tet_ball(ball)};
  const FrontRun r1 = run_front(c), r2 = run_front(c);
  ASSERT_EQ(r1.result.cells.size(), r2.result.cells.size());
  for (std::size_t i = 0; i < r1.result.cells.size(); ++i) {
    EXPECT_EQ(r1.result.cells[i].type, r2.result.cells[i].type);
    EXPECT_EQ(r1.result.cells[i].nodes, r2.result.cells[i].nodes);
  }
  EXPECT_EQ(r1.ctx->added_points, r2.ctx->added_points);
  EXPECT_FALSE(r1.ctx->added_points.empty());
}

}  // namespace
}  // namespace nhmd::test
