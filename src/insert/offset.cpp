// S', the offset copy of the tool's surface (offset.hpp; paper 3.3).
//
// The moves: per node of S, the angle-weighted normal of its faces (Thurmer and Wuthrich 1998;
// the normal of a face at a corner is that of the corner's two sides, so a warped quad gives
// each corner its own) and d_m, the shortest side of its faces. The node moves
// fraction * d_m along the normal. Then rounds of exact checks (every S' triangle against S and
// against the other S' triangles, every moved node strictly outside S); each node of a
// violation has its move halved, or (inside S, first time) is placed by the sharp-corner repair
// (offset_repair.hpp). A round re-checks only the triangles whose nodes moved in the previous
// round: a pair of unmoved triangles was already found disjoint.
#include "insert/offset.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"
#include "geometry/predicates.hpp"
#include "insert/context.hpp"
#include "insert/offset_repair.hpp"
#include "mesh/cell_type.hpp"

namespace nhmd::insert {

namespace {

using Tri = std::array<index_t, 3>;

// A face of S without repeated consecutive nodes (a collapsed quad is the triangle it is).
struct Polygon {
  int size = 0;
  std::array<index_t, 4> nodes{};
};

Polygon polygon_of(const PolygonSurface::Face& f) {
  Polygon g;
  for (int k = 0; k < f.size; ++k) {
    const index_t v = f.nodes[k];
    if (g.size > 0 && g.nodes[g.size - 1] == v) continue;
    g.nodes[g.size++] = v;
  }
  if (g.size > 1 && g.nodes[g.size - 1] == g.nodes[0]) --g.size;
  return g;
}

std::string point_text(const geo::Point3& p) { return fmt::format("({}, {}, {})", p[0], p[1], p[2]); }

// The normal and d_m of every node of S (zero normal where the faces' normals cancel).
struct NodeFrame {
  geo::Vec3 normal{0, 0, 0};  // unit, outward; zero if undefined
  double dm = 0;
};

std::vector<NodeFrame> node_frames(const PolygonSurface& S, std::span<const geo::Point3> pts, double outward) {
  std::vector<NodeFrame> frames(pts.size());
  std::vector<geo::Vec3> sum(pts.size(), geo::Vec3{0, 0, 0});
  std::vector<double> weight(pts.size(), 0.0);
  std::vector<double> dm(pts.size(), std::numeric_limits<double>::infinity());
  for (const PolygonSurface::Face& f : S.faces()) {
    const Polygon g = polygon_of(f);
    if (g.size < 3) continue;
    double shortest = std::numeric_limits<double>::infinity();
    for (int k = 0; k < g.size; ++k)
      shortest = std::min(shortest, std::sqrt(geo::distance2(pts[g.nodes[k]], pts[g.nodes[(k + 1) % g.size]])));
    for (int k = 0; k < g.size; ++k) {
      const index_t v = g.nodes[k];
      const geo::Point3& p = pts[v];
      const geo::Vec3 next = geo::sub(pts[g.nodes[(k + 1) % g.size]], p);
      const geo::Vec3 prev = geo::sub(pts[g.nodes[(k + g.size - 1) % g.size]], p);
      const geo::Vec3 c = geo::cross(next, prev);
      const double len = geo::norm(c);
      dm[v] = std::min(dm[v], shortest);
      if (!(len > 0)) continue;  // a straight corner: no normal of its own
      const double angle = std::atan2(len, geo::dot(next, prev));
      sum[v] = geo::add(sum[v], geo::scale(c, angle / len));
      weight[v] += angle;
    }
  }
  for (std::size_t v = 0; v < pts.size(); ++v) {
    if (!std::isfinite(dm[v])) continue;  // not a node of S
    frames[v].dm = dm[v];
    const double len = geo::norm(sum[v]);
    if (len > 1e-9 * weight[v]) frames[v].normal = geo::scale(sum[v], outward / len);
  }
  return frames;
}

// The triangles of S' by the warped-quad rule over `pts` (what guard_triangles(
// PolygonSurface(pts, S.faces()).triangles()) gives, without building the graph and the
// nearest-node tree each round): S's triangles, then the other triangulation of each quad that
// is warped in S'.
std::vector<Tri> offset_guard(const PolygonSurface& S, const std::vector<Tri>& triangles,
                              std::span<const geo::Point3> pts) {
  std::vector<Tri> g = triangles;
  for (const PolygonSurface::Face& f : S.faces()) {
    if (f.size != 4) continue;
    const auto split = quad_split(std::span<const index_t, 4>(f.nodes.data(), 4));
    std::array<index_t, 4> m{};
    for (int k = 0; k < 4; ++k) m[k] = f.nodes[(split[0][0] + k) % 4];
    const bool distinct = m[0] != m[1] && m[0] != m[2] && m[0] != m[3] && m[1] != m[2] && m[1] != m[3] && m[2] != m[3];
    if (distinct && geo::orient3d(pts[m[0]], pts[m[1]], pts[m[2]], pts[m[3]]) != 0) {
      g.push_back({m[1], m[2], m[3]});
      g.push_back({m[1], m[3], m[0]});
    }
  }
  return g;
}

geo::Box3 box_of(std::span<const geo::Point3> pts, const Tri& t) {
  return geo::bounding_box(pts[t[0]], pts[t[1]], pts[t[2]]);
}

geo::IdSimplex id_simplex(std::span<const geo::Point3> pts, const Tri& t) {
  return {3, t, {pts[t[0]], pts[t[1]], pts[t[2]]}};
}

struct Move {
  geo::Vec3 base{0, 0, 0};  // the full move; the node is at p + base / 2^halved
  int halved = 0;
  bool repaired = false;
  bool ever_halved = false;
  std::string why;  // the last violation, for a failure message
};

}  // namespace

OffsetSurface make_offset(const InsertionContext& ctx, const OffsetOptions& options) {
  const PolygonSurface& S = ctx.S;
  const std::vector<geo::Point3>& p0 = ctx.surface.points;
  const std::size_t n = p0.size();
  OffsetSurface out;
  out.distance.assign(n, 0.0);
  // S is outward for a volume tool; a closed shell is taken as given, so its enclosed volume
  // says which side is out.
  const double outward = S.from_volume() || signed_volume6(ctx.surface) >= 0 ? 1.0 : -1.0;
  const std::vector<NodeFrame> frames = node_frames(S, p0, outward);

  std::vector<Move> moves(n);
  std::vector<char> on_s(n, 0);
  for (index_t v : S.surface_nodes()) {
    on_s[v] = 1;
    if (frames[v].normal == geo::Vec3{0, 0, 0})
      out.failures.push_back(fmt::format("tool node {} {}: no normal (the normals of its faces cancel)", v,
                                         point_text(p0[v])));
    moves[v].base = geo::scale(frames[v].normal, options.fraction * frames[v].dm);
  }
  std::vector<geo::Point3> pts = p0;
  auto place = [&](index_t v) {
    pts[v] = geo::add(p0[v], geo::scale(moves[v].base, std::ldexp(1.0, -moves[v].halved)));
  };
  if (out.failures.empty()) {
    for (index_t v : S.surface_nodes()) place(v);

    const std::vector<Tri>& tris = ctx.surface.triangles;
    std::vector<char> dirty(n, 0), bad(n, 0);
    for (index_t v : S.surface_nodes()) dirty[v] = 1;
    auto touches = [&](const std::vector<char>& flag, const Tri& t) { return flag[t[0]] || flag[t[1]] || flag[t[2]]; };
    auto blame = [&](const Tri& t, const std::string& why) {
      for (index_t v : t) {
        if (!bad[v]) moves[v].why = why;  // the first reason of the round names it
        bad[v] = 1;
      }
    };
    for (;;) {
      std::fill(bad.begin(), bad.end(), 0);
      for (index_t v : S.surface_nodes()) {
        if (!dirty[v]) continue;
        const Side side = ctx.inside.classify(pts[v]);
        if (side != Side::outside) {
          bad[v] = 1;
          moves[v].why = fmt::format("its S' position {} is {} S", point_text(pts[v]),
                                     side == Side::inside ? "inside" : "on");
        }
      }
      const std::vector<Tri> guard = offset_guard(S, tris, pts);
      std::vector<geo::Box3> boxes;
      boxes.reserve(guard.size());
      for (const Tri& t : guard) boxes.push_back(box_of(pts, t));
      const geo::BoxTree tree(boxes);
      std::vector<char> degenerate(guard.size(), 0);
      for (std::size_t i = 0; i < guard.size(); ++i)
        degenerate[i] = geo::collinear(pts[guard[i][0]], pts[guard[i][1]], pts[guard[i][2]]);
      for (std::size_t i = 0; i < guard.size(); ++i) {
        const Tri& a = guard[i];
        if (!touches(dirty, a)) continue;
        if (degenerate[i]) {
          blame(a, fmt::format("S' triangle ({} {} {}) is degenerate", a[0], a[1], a[2]));
          continue;
        }
        bool crossed = false;
        ctx.tool_tree.for_each_overlap(boxes[i], [&](index_t j) {
          if (crossed) return;
          const Tri& b = ctx.guard[j];
          if (geo::triangles_intersect(pts[a[0]], pts[a[1]], pts[a[2]], p0[b[0]], p0[b[1]], p0[b[2]])) {
            crossed = true;
            blame(a, fmt::format("S' triangle ({} {} {}) meets S triangle ({} {} {})", a[0], a[1], a[2], b[0], b[1],
                                 b[2]));
          }
        });
        const geo::IdSimplex sa = id_simplex(pts, a);
        tree.for_each_overlap(boxes[i], [&](index_t j) {
          if (j == i || degenerate[j]) return;
          const Tri& b = guard[j];
          if (touches(dirty, b) && j < i) return;  // checked from j's side
          if (geo::improper_intersection(sa, id_simplex(pts, b))) {
            const std::string why = fmt::format("S' triangle ({} {} {}) meets S' triangle ({} {} {})", a[0], a[1],
                                                a[2], b[0], b[1], b[2]);
            blame(a, why);
            blame(b, why);
          }
        });
      }
      std::fill(dirty.begin(), dirty.end(), 0);
      bool any = false;
      for (index_t v : S.surface_nodes()) {
        if (!bad[v]) continue;
        any = true;
        dirty[v] = 1;
        Move& m = moves[v];
        const geo::Vec3 d = geo::sub(pts[v], p0[v]);
        if (options.sharp_corner_repair && !m.repaired && ctx.inside.classify(pts[v]) != Side::outside) {
          if (const auto r = sharp_corner_move(p0, ctx.guard, ctx.tool_tree, v, d)) {
            m.base = *r;
            m.halved = 0;
            m.repaired = true;
            ++out.sharp_repairs;
            place(v);
            continue;
          }
        }
        m.ever_halved = true;
        ++m.halved;
        ++out.halvings;
        if (m.halved > options.max_halvings) {
          out.failures.push_back(fmt::format("tool node {} {}: S' still invalid after {} halvings of its move: {}", v,
                                             point_text(p0[v]), options.max_halvings, m.why));
          continue;
        }
        place(v);
      }
      if (!any || !out.failures.empty()) break;
    }
  }
  for (index_t v : S.surface_nodes())
    if (moves[v].ever_halved) ++out.halved_nodes;
  for (index_t v : S.surface_nodes())
    if (on_s[v]) out.distance[v] = std::sqrt(geo::distance2(pts[v], p0[v]));
  out.points = pts;
  out.surface = PolygonSurface(pts, S.faces());
  out.triangles = out.surface.triangles();
  out.guard = guard_triangles(out.triangles);
  return out;
}

}  // namespace nhmd::insert
