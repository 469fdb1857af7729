// Volume-target cases for the tests of the removal by S' (detect_volume_test.cpp) and of S''
// (extract_test.cpp): a target and a tool, their insertion context, and an S' made here (the
// tool's S scaled about the centre of its box: a valid offset for the convex tools used), so
// that these tests do not wait for make_offset. The tests judge with their own geometry: the
// tool's surface from own_tool_surface (reference/cell_tables.hpp, not src/insert), S' the same
// polygons over the scaled points, and exact intersection tests of src/geometry.
#pragma once
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <map>
#include <memory>
#include <set>
#include <string>
#include <vector>

#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "generators/rng.hpp"
#include "generators/shells.hpp"
#include "generators/tet_ball.hpp"
#include "generators/transform.hpp"
#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"
#include "insert/context.hpp"
#include "insert/offset.hpp"
#include "support/insert_cases.hpp"
#include "support/own_inside.hpp"

namespace nhmd::test::volume {

/// p scaled by `factor` about c.
inline geo::Point3 scaled(const geo::Point3& p, const geo::Point3& c, double factor) {
  return {c[0] + factor * (p[0] - c[0]), c[1] + factor * (p[1] - c[1]), c[2] + factor * (p[2] - c[2])};
}

/// The centre of the box of the tool's surface nodes.
inline geo::Point3 surface_centre(const insert::PolygonSurface& s) {
  geo::Box3 b;
  for (index_t v : s.surface_nodes()) b.extend(s.points()[v]);
  return b.center();
}

/// S' = S scaled by `factor` about the centre of its box, with exactly the fields of
/// offset.hpp (nodes off S keep their positions).
inline insert::OffsetSurface scaled_offset(const insert::InsertionContext& ctx, double factor) {
  insert::OffsetSurface o;
  const geo::Point3 c = surface_centre(ctx.S);
  o.points = ctx.S.points();
  o.distance.assign(o.points.size(), 0.0);
  for (index_t v : ctx.S.surface_nodes()) {
    o.points[v] = scaled(ctx.S.points()[v], c, factor);
    o.distance[v] = std::sqrt(geo::distance2(o.points[v], ctx.S.points()[v]));
  }
  o.surface = insert::PolygonSurface(o.points, ctx.S.faces());
  o.triangles = o.surface.triangles();
  o.guard = insert::guard_triangles(o.triangles);
  return o;
}

struct Case {
  std::string name;
  MeshArrays target, tool;
  double factor = 1.1;
  std::unique_ptr<insert::InsertionContext> ctx;
  insert::OffsetSurface offset;
  /// factor > 0: S' is S scaled by it (scaled_offset); 0: S' is make_offset's (offset.hpp).
  Case(std::string n, MeshArrays t, MeshArrays s, double f = 1.1)
      : name(std::move(n)), target(std::move(t)), tool(std::move(s)), factor(f),
        ctx(std::make_unique<insert::InsertionContext>(target, tool, "tool")),
        offset(f > 0 ? scaled_offset(*ctx, f) : insert::make_offset(*ctx)) {}
};

/// A catalogue case (generators/catalog.hpp) with its default parameters, `seed`, and
/// `transform` ("none", "rotate": the seeded exact rotation of both meshes).
inline std::unique_ptr<Case> catalog_case(const std::string& kind, double factor = 1.1,
                                          const std::string& transform = "none", std::uint64_t seed = 1) {
  const gen::Kind* k = gen::find_kind(kind);
  if (!k) throw std::invalid_argument("no kind " + kind);
  gen::Params p;
  p.seed = seed;
  p.transform = transform;
  gen::Generated g = gen::generate(*k, p);
  const std::string name = transform == "none" ? kind : kind + " " + transform + " seed " + std::to_string(seed);
  return std::make_unique<Case>(name, std::move(g.mesh), std::move(*g.tool), factor);
}

/// `m` with every node moved by a seeded offset of up to `amount` per coordinate (a hex
/// block's boundary quads become warped: the warped-quad rule applies to S and S').
inline MeshArrays jittered(MeshArrays m, double amount, std::uint64_t seed) {
  std::uint64_t x = seed * 0x9E3779B97F4A7C15ull + 1;
  auto next = [&] {  // splitmix64, uniform in [-1, 1)
    x += 0x9E3779B97F4A7C15ull;
    std::uint64_t z = x;
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    z ^= z >> 31;
    return static_cast<double>(z >> 11) * 0x1p-52 - 1.0;
  };
  for (auto& p : m.points)
    for (double& c : p) c += amount * next();
  return m;
}

/// The seeds a random-case test runs: (first, count), 1 and `count` unless NHMD_RANDOM_FIRST_SEED
/// or NHMD_RANDOM_CASES say otherwise.
inline std::pair<std::uint64_t, std::uint64_t> random_seeds(std::uint64_t count) {
  const char* f = std::getenv("NHMD_RANDOM_FIRST_SEED");
  const char* n = std::getenv("NHMD_RANDOM_CASES");
  return {f ? std::strtoull(f, nullptr, 10) : 1, n ? std::strtoull(n, nullptr, 10) : count};
}

/// A seeded random case: an 8^3 box of one target type (hex jittered, tet 5- or 6-split, prism,
/// hybrid), a tool of one type (tet ball, rotated hex block, UV-sphere triangle shell) of random
/// size and position, at least 1.5 target cells (and its S') away from the box's boundary, and
/// S' scaled by a random factor in [1.05, 1.25]. The name says all of it, seed first.
inline std::unique_ptr<Case> random_case(std::uint64_t seed) {
  gen::Rng rng(gen::mix64(seed));
  // The hybrid box stands less jitter (gen::max_hybrid_jitter): the same draw, lowered to it.
  auto hybrid_jitter = [](gen::BoxSpec b) {
    b.jitter = std::min(b.jitter, gen::max_hybrid_jitter);
    return b;
  };
  gen::BoxSpec box;
  box.cells = {8, 8, 8};
  box.jitter = rng.uniform(0.0, 0.1);
  box.seed = seed;
  const char* target_names[] = {"hex", "tet-5", "tet-6", "prism", "hybrid"};
  const int target_type = static_cast<int>(rng.below(5));
  MeshArrays target = target_type == 0   ? gen::hex_box(box)
                      : target_type == 1 ? gen::tet_box(box, 5)
                      : target_type == 2 ? gen::tet_box(box, 6)
                      : target_type == 3 ? gen::prism_box(box)
                                         : gen::hybrid_box(hybrid_jitter(box));
  const char* tool_names[] = {"tet ball", "rotated hex block", "triangle shell"};
  const int tool_type = static_cast<int>(rng.below(3));
  const double factor = rng.uniform(1.05, 1.25);
  const double size = rng.uniform(0.12, 0.28);                       // radius or half side
  const double reach = (tool_type == 1 ? size * std::sqrt(3.0) : size) * factor;
  const double room = std::max(0.0, 0.5 - 1.5 * 0.125 - reach);
  const std::array<double, 3> c{0.5 + rng.uniform(-room, room), 0.5 + rng.uniform(-room, room),
                                0.5 + rng.uniform(-room, room)};
  MeshArrays tool;
  if (tool_type == 0) {
    gen::BallSpec b;
    b.center = c;
    b.radius = size;
    b.subdivisions = 1;
    tool = gen::tet_ball(b);
  } else if (tool_type == 1) {
    const int n = 2 + static_cast<int>(rng.below(2));
    tool = hex_tool({c[0] - size, c[1] - size, c[2] - size}, {c[0] + size, c[1] + size, c[2] + size}, {n, n, n});
    gen::rotate(tool, gen::seeded_rotation(seed), c);
  } else {
    tool = uv_sphere(c, size, 5 + static_cast<int>(rng.below(4)), 6 + static_cast<int>(rng.below(7)));
  }
  const std::string name = "random seed " + std::to_string(seed) + ": " + target_names[target_type] + " box (jitter " +
                           std::to_string(box.jitter) + "), " + tool_names[tool_type] + " size " + std::to_string(size) +
                           " at (" + std::to_string(c[0]) + ", " + std::to_string(c[1]) + ", " + std::to_string(c[2]) +
                           "), S' factor " + std::to_string(factor);
  return std::make_unique<Case>(name, std::move(target), std::move(tool), factor);
}

/// The tests' own view of S and of S' (same polygons, scaled points), as triangles that a kept
/// cell must not meet: every triangle, and both triangulations of every quad (the warped-quad
/// rule: the region between them is tool).
struct OwnGuard {
  std::vector<std::array<geo::Point3, 3>> tris;
  geo::BoxTree tree;
  explicit OwnGuard(const OwnSurface& s) {
    for (const auto& f : s.faces) {
      auto p = [&](int i) { return s.points[f[i]]; };
      if (f.size() == 3) tris.push_back({p(0), p(1), p(2)});
      if (f.size() == 4)
        for (const auto& t : std::array<std::array<int, 3>, 4>{{{0, 1, 2}, {0, 2, 3}, {1, 2, 3}, {1, 3, 0}}})
          tris.push_back({p(t[0]), p(t[1]), p(t[2])});
    }
    std::vector<geo::Box3> boxes;
    for (const auto& t : tris) boxes.push_back(geo::bounding_box(t[0], t[1], t[2]));
    tree = geo::BoxTree(boxes);
  }
  /// True if the closed triangle abc meets one of the closed guard triangles.
  [[nodiscard]] bool meets(const geo::Point3& a, const geo::Point3& b, const geo::Point3& c) const {
    bool hit = false;
    tree.for_each_overlap(geo::bounding_box(a, b, c), [&](index_t i) {
      hit = hit || geo::triangles_intersect(a, b, c, tris[i][0], tris[i][1], tris[i][2]);
    });
    return hit;
  }
};

/// The tool's own surface (its polygons from the oracles' tables) over the case's S' points.
inline OwnSurface own_offset_surface(const Case& c) {
  OwnSurface s = own_tool_surface(c.tool);
  std::vector<bool> on(s.points.size(), false);
  for (const auto& f : s.faces)
    for (index_t v : f) on[v] = true;
  for (std::size_t v = 0; v < s.points.size(); ++v)
    if (on[v]) s.points[v] = c.offset.points[v];
  return s;
}

/// The face triangles of 3D cell c (quads by both triangulations) at `pts`.
inline std::vector<std::array<geo::Point3, 3>> face_triangles(const MeshArrays& m, std::size_t c,
                                                              const std::vector<geo::Point3>& pts) {
  std::vector<std::array<geo::Point3, 3>> out;
  const auto n = m.cell(c);
  const CellDescriptor& d = descriptor(m.cell_types[c]);
  for (int f = 0; f < d.num_faces; ++f) {
    const LocalFace& lf = d.faces[f];
    auto p = [&](int i) { return pts[n[lf.nodes[i]]]; };
    if (lf.size == 3) out.push_back({p(0), p(1), p(2)});
    else
      for (const auto& t : quad_both_splits) out.push_back({p(t[0]), p(t[1]), p(t[2])});
  }
  return out;
}

/// A Gmsh-style target: `m` (3D cells) with its boundary faces as 2D cells (physical tag 1),
/// the faces of the grid plane z == plane_z inside it as 2D cells (an embedded surface, tag 2),
/// the edges of those plane faces on the line y == line_y as lines (tag 3), and the physical
/// tag of every 3D cell 10, in "gmsh:physical" as Gmsh writes them.
inline MeshArrays gmsh_style(const MeshArrays& m, double plane_z, double line_y) {
  MeshArrays out = m;
  std::vector<std::int64_t> tags(m.num_cells(), 10);
  std::map<std::array<index_t, 4>, std::pair<int, std::array<index_t, 4>>> faces;  // sorted -> (uses, nodes)
  std::vector<std::array<index_t, 4>> order;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const CellDescriptor& d = descriptor(m.cell_types[c]);
    if (d.dimension != 3) continue;
    const auto n = m.cell(c);
    for (int f = 0; f < d.num_faces; ++f) {
      std::array<index_t, 4> nodes{invalid_index, invalid_index, invalid_index, invalid_index};
      for (int i = 0; i < d.faces[f].size; ++i) nodes[i] = n[d.faces[f].nodes[i]];
      std::array<index_t, 4> key = nodes;
      std::sort(key.begin(), key.end());
      auto [it, fresh] = faces.try_emplace(key, 0, nodes);
      if (fresh) order.push_back(key);
      ++it->second.first;
    }
  }
  auto add_face = [&](const std::array<index_t, 4>& nodes, std::int64_t tag) {
    const bool quad = nodes[3] != invalid_index;
    out.add_cell(quad ? CellType::quadrilateral : CellType::triangle,
                 std::span<const index_t>(nodes.data(), quad ? 4 : 3));
    tags.push_back(tag);
  };
  std::set<std::pair<index_t, index_t>> lines;
  for (const auto& key : order) {
    const auto& [uses, nodes] = faces.at(key);
    const int k = nodes[3] == invalid_index ? 3 : 4;
    if (uses == 1) {
      add_face(nodes, 1);
      continue;
    }
    bool flat = true;
    for (int i = 0; i < k; ++i) flat = flat && m.points[nodes[i]][2] == plane_z;
    if (!flat) continue;
    add_face(nodes, 2);
    for (int i = 0; i < k; ++i) {
      const index_t a = nodes[i], b = nodes[(i + 1) % k];
      if (m.points[a][1] == line_y && m.points[b][1] == line_y) lines.insert(std::minmax(a, b));
    }
  }
  for (const auto& [a, b] : lines) {
    out.add_cell(CellType::line, {a, b});
    tags.push_back(3);
  }
  out.cell_data["gmsh:physical"] = tags;
  return out;
}

}  // namespace nhmd::test::volume
