// S'', the extraction of S' by the target's cells (extract.hpp). Every direction and every ray
// hit is computed once at the input positions (the paper projects all terminal nodes at once);
// the moves are then tried node by node in id order, each against the current positions of
// all the others, so that a later move re-checks the cells and faces of the earlier ones.
#include "insert/extract.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <optional>

#include <fmt/format.h>

#include "geometry/box_tree.hpp"
#include "geometry/cell_star.hpp"
#include "geometry/cell_quality.hpp"
#include "geometry/cell_validity.hpp"
#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"
#include "insert/context.hpp"

namespace nhmd::insert {

namespace {
/// A cell's shape for the extraction's floors: the smaller of Gmsh's minJ/maxJ over the whole
/// cell (a hex folding inside) and Verdict's corner scaled Jacobian (a tet going flat, where
/// minJ/maxJ is always 1).
double shape(CellType type, std::span<const geo::Vec3> p) {
  return std::min(geo::scaled_jacobian_bound(type, p), geo::corner_scaled_jacobian(type, p));
}


using geo::Point3;
using geo::Vec3;

std::string at(const Point3& p) { return fmt::format("({}, {}, {})", p[0], p[1], p[2]); }

// The S'' faces, the nodes they use, and what each node touches.
struct SecondSurface {
  std::vector<index_t> nodes;                     // ascending: the nodes of the terminal faces
  std::vector<std::vector<index_t>> node_faces;   // per entry of nodes: indices into faces
  std::vector<std::vector<index_t>> node_cells;   // per entry of nodes: kept cells using it (TargetCell values)
  [[nodiscard]] index_t slot(index_t v) const {
    return static_cast<index_t>(std::lower_bound(nodes.begin(), nodes.end(), v) - nodes.begin());
  }
};

// The angle-weighted mean of the corner normals of node v's faces (Thurmer and Wuthrich): every
// face is oriented into the gap, so the mean points into it. Zero if the corners cancel.
Vec3 mean_normal(const std::vector<TerminalFace>& faces, const std::vector<index_t>& mine, index_t v,
                 const std::vector<Point3>& pts) {
  Vec3 n{0, 0, 0};
  for (index_t fi : mine) {
    const TerminalFace& f = faces[fi];
    const int k = f.size;
    int i = 0;
    while (i < k && f.nodes[i] != v) ++i;
    const Point3& p = pts[v];
    const Vec3 a = geo::sub(pts[f.nodes[(i + 1) % k]], p);
    const Vec3 b = geo::sub(pts[f.nodes[(i + k - 1) % k]], p);
    const Vec3 c = geo::cross(a, b);
    const double len = geo::norm(c);
    if (len == 0) continue;
    const double angle = std::atan2(len, geo::dot(a, b));
    n = geo::add(n, geo::scale(c, angle / len));
  }
  return n;
}

// Shortest side at v of its faces.
double shortest_side(const std::vector<TerminalFace>& faces, const std::vector<index_t>& mine, index_t v,
                     const std::vector<Point3>& pts) {
  double best = std::numeric_limits<double>::infinity();
  for (index_t fi : mine) {
    const TerminalFace& f = faces[fi];
    for (int i = 0; i < f.size; ++i) {
      const index_t a = f.nodes[i], b = f.nodes[(i + 1) % f.size];
      if (a == v || b == v) best = std::min(best, std::sqrt(geo::distance2(pts[a], pts[b])));
    }
  }
  return best;
}

// Nearest t in (0, tmax] where p + t d meets triangle abc (Moller-Trumbore, a measurement: the
// acceptance of the move is decided exactly afterwards). Edges count (barycentric slack 1e-12).
std::optional<double> ray_hit(const Point3& p, const Vec3& d, const Point3& a, const Point3& b, const Point3& c) {
  const Vec3 e1 = geo::sub(b, a), e2 = geo::sub(c, a);
  const Vec3 h = geo::cross(d, e2);
  const double det = geo::dot(e1, h);
  if (det == 0 || !std::isfinite(det)) return std::nullopt;
  const double inv = 1.0 / det;
  const Vec3 s = geo::sub(p, a);
  const double u = geo::dot(s, h) * inv;
  constexpr double slack = 1e-12;
  if (u < -slack || u > 1 + slack) return std::nullopt;
  const Vec3 q = geo::cross(s, e1);
  const double w = geo::dot(d, q) * inv;
  if (w < -slack || u + w > 1 + slack) return std::nullopt;
  const double t = geo::dot(e2, q) * inv;
  if (!(t > 0)) return std::nullopt;
  return t;
}

// The triangles of face f at pts: quads by the split rule (for S'' against S'') or by both
// splits (against S: a warped face's region is covered whichever way a reader splits it).
int face_triangles(const TerminalFace& f, bool both, std::array<std::array<index_t, 3>, 4>& out) {
  if (f.size == 3) {
    out[0] = {f.nodes[0], f.nodes[1], f.nodes[2]};
    return 1;
  }
  if (both) {
    for (int k = 0; k < 4; ++k)
      out[k] = {f.nodes[quad_both_splits[k][0]], f.nodes[quad_both_splits[k][1]], f.nodes[quad_both_splits[k][2]]};
    return 4;
  }
  const auto split = quad_split(std::span<const index_t, 4>(f.nodes.data(), 4));
  for (int k = 0; k < 2; ++k) out[k] = {f.nodes[split[k][0]], f.nodes[split[k][1]], f.nodes[split[k][2]]};
  return 2;
}

class Checker {
 public:
  Checker(InsertionContext& ctx, const std::vector<TerminalFace>& faces, const SecondSurface& s2,
          const geo::BoxTree& swept, double min_quality)
      : ctx_(ctx), faces_(faces), s2_(s2), swept_(swept), min_quality_(min_quality) {}

  // Empty if node v (at its current position in ctx.target_points) keeps every invariant of
  // extract.hpp, else why not (naming the first offender).
  [[nodiscard]] std::string violation(index_t v) const {
    const auto& pts = ctx_.target_points;
    const MeshArrays& t = ctx_.target;
    if (ctx_.inside.classify(pts[v]) != Side::outside)
      return fmt::format("target node {} at {} is not outside the tool", v, at(pts[v]));
    const index_t slot = s2_.slot(v);
    for (index_t c : s2_.node_cells[slot]) {
      const CellType type = t.cell_types[c];
      const auto nodes = t.cell(c);
      corners_.clear();
      for (index_t u : nodes) corners_.push_back(pts[u]);
      const int dim = dimension(type);
      if (dim == 3) {
        if (geo::whole_cell_validity(type, corners_) != geo::CellValidity::valid)
          return fmt::format("kept cell {} ({}) at target node {} is not valid over its whole extent", c, nhmd::name(type), v);
        if (geo::face_seen_from_behind(type, nodes, corners_, /*strict=*/true) >= 0)
          return fmt::format("kept cell {} ({}) at target node {} is not star-shaped from its centroid", c, nhmd::name(type), v);
        const double q = shape(type, corners_);
        if (q < geo::flat_cell_floor)
          return fmt::format("kept cell {} ({}) at target node {} is flat (scaled Jacobian {} < {})", c, nhmd::name(type),
                             v, q, geo::flat_cell_floor);
        if (min_quality_ > 0) {
          if (q < min_quality_ && q < input_quality(c))
            return fmt::format("kept cell {} ({}) at target node {} has scaled Jacobian {} < {}", c, nhmd::name(type), v,
                               q, min_quality_);
        }
      } else if (dim == 2) {
        const std::size_t k = corners_.size();
        for (std::size_t i = 0; i < k; ++i)
          if (geo::collinear(corners_[(i + k - 1) % k], corners_[i], corners_[(i + 1) % k]))
            return fmt::format("kept cell {} ({}) at target node {} is degenerate", c, nhmd::name(type), v);
      } else if (corners_[0] == corners_[1]) {
        return fmt::format("kept line {} at target node {} has zero length", c, v);
      }
    }
    std::array<std::array<index_t, 3>, 4> mine{}, other{};
    for (index_t fi : s2_.node_faces[slot]) {
      const TerminalFace& f = faces_[fi];
      const int nb = face_triangles(f, true, mine);
      for (int i = 0; i < nb; ++i) {
        const Point3 &a = pts[mine[i][0]], &b = pts[mine[i][1]], &c = pts[mine[i][2]];
        bool hit = false;
        ctx_.tool_tree.for_each_overlap(geo::bounding_box(a, b, c), [&](index_t g) {
          if (hit) return;
          const auto& s = ctx_.guard[g];
          const auto& sp = ctx_.surface.points;
          hit = geo::triangles_intersect(a, b, c, sp[s[0]], sp[s[1]], sp[s[2]]);
        });
        if (hit) return fmt::format("S'' face {} at target node {} meets the tool's surface", fi, v);
      }
      const int ns = face_triangles(f, false, mine);
      for (int i = 0; i < ns; ++i) {
        const geo::IdSimplex s = simplex(mine[i]);
        if (geo::collinear(s.p[0], s.p[1], s.p[2]))
          return fmt::format("S'' face {} at target node {} is degenerate", fi, v);
        std::string why;
        const geo::Box3 box = geo::bounding_box(s.p[0], s.p[1], s.p[2]);
        swept_.for_each_overlap(box, [&](index_t gi) {
          if (!why.empty() || gi == fi) return;
          const int no = face_triangles(faces_[gi], false, other);
          for (int j = 0; j < no && why.empty(); ++j) {
            // Every other face is non-degenerate: checked before any move and whenever one of
            // its nodes moved (the precondition of improper_intersection).
            const geo::IdSimplex o = simplex(other[j]);
            if (!box.overlaps(geo::bounding_box(o.p[0], o.p[1], o.p[2]))) continue;
            if (geo::improper_intersection(s, o))
              why = fmt::format("S'' face {} at target node {} meets S'' face {}", fi, v, gi);
          }
        });
        if (!why.empty()) return why;
      }
    }
    return {};
  }

 private:
  [[nodiscard]] geo::IdSimplex simplex(const std::array<index_t, 3>& ids) const {
    geo::IdSimplex s{3, ids, {}};
    for (int i = 0; i < 3; ++i) s.p[i] = ctx_.target_points[ids[i]];
    return s;
  }
  // The cell's scaled Jacobian bound at the input positions (computed once, on demand).
  [[nodiscard]] double input_quality(index_t c) const {
    auto [it, fresh] = input_quality_.try_emplace(c, 0.0);
    if (fresh) {
      std::vector<Vec3> p;
      for (index_t u : ctx_.target.cell(c)) p.push_back(ctx_.target.points[u]);
      it->second = shape(ctx_.target.cell_types[c], p);
    }
    return it->second;
  }
  InsertionContext& ctx_;
  const std::vector<TerminalFace>& faces_;
  const SecondSurface& s2_;
  const geo::BoxTree& swept_;
  double min_quality_ = 0;
  mutable std::vector<Vec3> corners_;
  mutable std::map<index_t, double> input_quality_;
};

}  // namespace

Extraction extract_offset(InsertionContext& ctx, const OffsetSurface& offset, const ExtractionOptions& options) {
  ctx.target_points = ctx.target.points;
  Extraction ex;
  ex.faces = ctx.detection.terminal_faces;
  const std::vector<TerminalFace>& faces = ex.faces;
  const std::vector<Point3> input = ctx.target.points;
  const Nhmd& mesh = ctx.target_mesh;

  SecondSurface s2;
  for (const TerminalFace& f : faces)
    for (int i = 0; i < f.size; ++i) s2.nodes.push_back(f.nodes[i]);
  std::sort(s2.nodes.begin(), s2.nodes.end());
  s2.nodes.erase(std::unique(s2.nodes.begin(), s2.nodes.end()), s2.nodes.end());
  s2.node_faces.resize(s2.nodes.size());
  s2.node_cells.resize(s2.nodes.size());
  for (index_t fi = 0; fi < faces.size(); ++fi)
    for (int i = 0; i < faces[fi].size; ++i) s2.node_faces[s2.slot(faces[fi].nodes[i])].push_back(fi);
  std::vector<CellId> around;
  for (std::size_t k = 0; k < s2.nodes.size(); ++k) {
    mesh.cells_around_node(NodeId(s2.nodes[k]), around);
    for (CellId c : around)
      if (!ctx.detection.removed(TargetCell(mesh.input_cell(c)))) s2.node_cells[k].push_back(mesh.input_cell(c));
    std::sort(s2.node_cells[k].begin(), s2.node_cells[k].end());
  }

  // Directions and hits, at the input positions.
  const ToolSurface& sp = offset.triangles;
  std::vector<geo::Box3> boxes;
  boxes.reserve(sp.triangles.size());
  for (const auto& t : sp.triangles) boxes.push_back(geo::bounding_box(sp.points[t[0]], sp.points[t[1]], sp.points[t[2]]));
  const geo::BoxTree offset_tree(boxes);
  std::vector<Vec3> dir(s2.nodes.size(), Vec3{0, 0, 0});
  std::vector<double> reach(s2.nodes.size(), 0.0);  // 0: no hit within the bound
  for (std::size_t k = 0; k < s2.nodes.size() && options.move; ++k) {
    const index_t v = s2.nodes[k];
    const Vec3 n = mean_normal(faces, s2.node_faces[k], v, input);
    const double len = geo::norm(n);
    if (!(len > 0) || !std::isfinite(len)) continue;
    dir[k] = geo::scale(n, 1.0 / len);
    const double bound = options.max_ray * shortest_side(faces, s2.node_faces[k], v, input);
    const Point3& p = input[v];
    geo::Box3 ray;
    ray.extend(p);
    ray.extend(geo::add(p, geo::scale(dir[k], bound)));
    double best = std::numeric_limits<double>::infinity();
    offset_tree.for_each_overlap(ray, [&](index_t i) {
      const auto& t = sp.triangles[i];
      if (const auto h = ray_hit(p, dir[k], sp.points[t[0]], sp.points[t[1]], sp.points[t[2]]); h && *h <= bound)
        best = std::min(best, *h);
    });
    if (std::isfinite(best)) reach[k] = best;
    // A remedy (beyond the paper, insert_volume.cpp): a node near a pocket the front could not
    // fill moves only part of the way (0: it stays); where the hole cannot grow there, it moves
    // back, away from S' (a negative share, of its shortest side: "move back").
    if (!options.move_scale.empty()) {
      const double s = options.move_scale[v];
      reach[k] = s >= 0 ? reach[k] * s : s * shortest_side(faces, s2.node_faces[k], v, input);
    }
  }

  // The faces' swept boxes: every position a node can take lies on [p, p + reach * dir].
  boxes.clear();
  for (const TerminalFace& f : faces) {
    geo::Box3 b;
    for (int i = 0; i < f.size; ++i) {
      const index_t v = f.nodes[i];
      const std::size_t k = s2.slot(v);
      b.extend(input[v]);
      b.extend(geo::add(input[v], geo::scale(dir[k], reach[k])));
    }
    boxes.push_back(b);
  }
  const geo::BoxTree swept(boxes);
  const Checker check(ctx, faces, s2, swept, options.min_quality);

  // S'' where it is found must already hold the invariants: otherwise nothing moves.
  for (index_t v : s2.nodes)
    if (std::string why = check.violation(v); !why.empty()) ex.failures.push_back("before any move: " + why);
  if (!ex.ok()) return ex;

  // level[k]: the halvings of node k's accepted move (0: onto S'), or -1: not moved. Pass 0
  // tries every node from the full move down; a retry pass tries the nodes not yet on S' again,
  // only farther than where they are, now that their neighbours have moved.
  std::vector<int> level(s2.nodes.size(), -1);
  const int passes = options.move ? 1 + std::max(0, options.retry_passes) : 0;
  for (int pass = 0; pass < passes; ++pass) {
    bool changed = false;
    for (std::size_t k = 0; k < s2.nodes.size(); ++k) {
      if (reach[k] == 0 || level[k] == 0) continue;
      const index_t v = s2.nodes[k];
      const Point3 before = ctx.target_points[v];
      const int last = level[k] < 0 ? options.max_shortenings : level[k] - 1;
      double t = reach[k];
      bool accepted = false;
      for (int h = 0; h <= last && !accepted; ++h, t *= 0.5) {
        ctx.target_points[v] = geo::add(input[v], geo::scale(dir[k], t));
        if (ctx.target_points[v] == input[v]) break;
        accepted = check.violation(v).empty();
        if (accepted) level[k] = h;
      }
      if (accepted) changed = true;
      else ctx.target_points[v] = before;
    }
    if (!changed) break;
  }
  std::vector<bool> moved_cell(ctx.target.num_cells(), false);
  for (std::size_t k = 0; k < s2.nodes.size(); ++k) {
    if (level[k] < 0) {
      ex.moves_dropped += options.move;
      continue;
    }
    ++(level[k] == 0 ? ex.moves_full : ex.moves_shortened);
    ex.moved_nodes.push_back(s2.nodes[k]);
    for (index_t c : s2.node_cells[k]) moved_cell[c] = true;
  }
  for (index_t c = 0; c < moved_cell.size(); ++c)
    if (moved_cell[c]) ex.modified_cells.push_back(TargetCell(c));
  return ex;
}

}  // namespace nhmd::insert
