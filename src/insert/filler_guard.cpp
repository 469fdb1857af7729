// The filler guard (filler_guard.hpp).
#include "insert/filler_guard.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/cell_star.hpp"
#include "geometry/cell_quality.hpp"
#include "geometry/cell_validity.hpp"
#include "geometry/intersect.hpp"
#include "geometry/predicates.hpp"

namespace nhmd::insert {

namespace {

geo::Box3 box_of(const geo::IdSimplex& s) {
  return geo::bounding_box(std::span<const geo::Point3>(s.p.data(), static_cast<std::size_t>(s.size)));
}

std::array<index_t, 3> sorted(std::array<index_t, 3> t, int size) {
  if (size == 2) t[2] = invalid_index;
  std::sort(t.begin(), t.end());
  return t;
}

// How many pieces may wait outside a box tree of n before it is rebuilt: every query scans
// them one by one, every rebuild costs n log n. 32 sqrt(n) (at least 256) instead of a third
// of n: the volume front between a 3456-quad S'' and a 1280-triangle S''' (12k cells) took
// 4.98 s instead of 5.88 s (paired runs, load 9). The verdicts do not depend on it.
std::size_t tail_limit(std::size_t n) {
  return std::max<std::size_t>(256, static_cast<std::size_t>(32 * std::sqrt(static_cast<double>(n))));
}

// Two triangles with the same node set: true if b is a rotation of a (the same orientation).
bool same_orientation(const std::array<index_t, 3>& a, const std::array<index_t, 3>& b) {
  return (b[0] == a[0] && b[1] == a[1]) || (b[0] == a[1] && b[1] == a[2]) || (b[0] == a[2] && b[1] == a[0]);
}

std::array<index_t, 4> face_key(std::span<const index_t> f) {
  std::array<index_t, 4> k{invalid_index, invalid_index, invalid_index, invalid_index};
  std::copy(f.begin(), f.end(), k.begin());
  std::sort(k.begin(), k.end());
  return k;
}

// 1 if p lies strictly inside the closed surface of outward triangles `faces` (the pieces of
// a 3D cell), 0 if strictly outside; p must not lie on a triangle. Decided exactly by the cone
// of the triangles from one apex (a node of the cell): the signed count of cone tets that hold
// p strictly inside is the winding number. An apex is given up where p lies on a cone tet's
// side or a cone tet is flat; if every apex is given up, p counts as inside.
bool strictly_inside(const std::vector<geo::IdSimplex>& faces, const geo::Point3& p) {
  std::vector<geo::Point3> apexes;
  for (const auto& f : faces)
    for (int i = 0; i < 3; ++i)
      if (std::find(apexes.begin(), apexes.end(), f.p[i]) == apexes.end()) apexes.push_back(f.p[i]);
  for (const geo::Point3& a : apexes) {
    int winding = 0;
    bool usable = true;
    for (const auto& f : faces) {
      if (f.p[0] == a || f.p[1] == a || f.p[2] == a) continue;
      // The cone tet (f0, f2, f1, a) is positive when a is on the inner side of f.
      const geo::Point3 &t0 = f.p[0], &t1 = f.p[2], &t2 = f.p[1];
      const int s = geo::orient3d(t0, t1, t2, a);
      if (s == 0) {
        usable = false;
        break;
      }
      const int o[4] = {geo::orient3d(p, t1, t2, a), geo::orient3d(t0, p, t2, a), geo::orient3d(t0, t1, p, a),
                        geo::orient3d(t0, t1, t2, p)};
      bool out = false, zero = false;
      for (int k : o) {
        out = out || k == -s;
        zero = zero || k == 0;
      }
      if (out) continue;
      if (zero) {
        usable = false;
        break;
      }
      winding += s;
    }
    if (usable) return winding != 0;
  }
  return true;
}

}  // namespace

void FillerGuard::add_kept_face(std::span<const WorkNode> face) {
  KeptFace k{};
  k.size = static_cast<std::uint8_t>(face.size());
  k.ids = {invalid_index, invalid_index, invalid_index, invalid_index};
  for (std::size_t i = 0; i < face.size(); ++i) k.ids[i] = face[i].value;
  k.key = face_key(std::span<const index_t>(k.ids.data(), face.size()));
  const std::size_t fi = kept_faces_.size();
  kept_faces_.push_back(k);
  std::vector<geo::IdSimplex> mine;
  pieces(face.size() == 3 ? CellType::triangle : CellType::quadrilateral, face, mine);
  for (const geo::IdSimplex& s : mine) {
    kept_pieces_.push_back(s);
    kept_piece_face_.push_back(fi);
    kept_boxes_.push_back(box_of(s));
  }
  if (kept_pieces_.size() - kept_in_tree_ > tail_limit(kept_in_tree_)) {
    kept_tree_ = geo::BoxTree(kept_boxes_);
    kept_in_tree_ = kept_pieces_.size();
  }
}

void FillerGuard::pieces(CellType type, std::span<const WorkNode> nodes, std::vector<geo::IdSimplex>& out) const {
  out.clear();
  auto tri = [&](WorkNode a, WorkNode b, WorkNode c) { out.push_back(ctx_.simplex(3, {a.value, b.value, c.value})); };
  auto polygon = [&](std::span<const WorkNode> f) {
    if (f.size() == 3) {
      tri(f[0], f[1], f[2]);
      return;
    }
    for (const auto& t : quad_split(std::span<const WorkNode, 4>(f.data(), 4))) tri(f[t[0]], f[t[1]], f[t[2]]);
  };
  const CellDescriptor& d = descriptor(type);
  if (d.dimension == 1) {
    out.push_back(ctx_.simplex(2, {nodes[0].value, nodes[1].value, 0}));
  } else if (d.dimension == 2) {
    polygon(nodes);
  } else {
    for (int f = 0; f < d.num_faces; ++f) {
      std::array<WorkNode, 4> fn{};
      for (int i = 0; i < d.faces[f].size; ++i) fn[i] = nodes[d.faces[f].nodes[i]];
      polygon(std::span<const WorkNode>(fn.data(), d.faces[f].size));
    }
  }
}

bool FillerGuard::degenerate(CellType type, std::span<const WorkNode> nodes,
                             const std::vector<geo::IdSimplex>& ps) const {
  for (std::size_t i = 0; i < nodes.size(); ++i)
    for (std::size_t j = i + 1; j < nodes.size(); ++j)
      if (nodes[i] == nodes[j]) return true;
  (void)type;
  return std::any_of(ps.begin(), ps.end(), [](const geo::IdSimplex& s) {
    return s.size == 3 ? geo::collinear(s.p[0], s.p[1], s.p[2]) : s.p[0] == s.p[1];
  });
}

bool FillerGuard::valid(CellType type, std::span<const WorkNode> nodes) const {
  thread_local std::vector<geo::IdSimplex> mine;
  pieces(type, nodes, mine);
  if (degenerate(type, nodes, mine)) return false;
  const bool solid = dimension(type) == 3;
  // The whole face each piece belongs to (3D cells; for the kept-face rule).
  thread_local std::vector<std::array<index_t, 4>> piece_face;
  piece_face.clear();
  if (solid) {
    const CellDescriptor& d = descriptor(type);
    for (int f = 0; f < d.num_faces; ++f) {
      std::array<index_t, 4> fn{};
      for (int i = 0; i < d.faces[f].size; ++i) fn[i] = nodes[d.faces[f].nodes[i]].value;
      const auto key = face_key(std::span<const index_t>(fn.data(), d.faces[f].size));
      for (int k = 0; k < (d.faces[f].size == 4 ? 2 : 1); ++k) piece_face.push_back(key);
    }
  }
  const Detection& det = ctx_.detection;
  for (std::size_t j = 0; j < mine.size(); ++j) {
    const geo::IdSimplex& f = mine[j];
    const geo::Box3 b = box_of(f);
    const auto key = sorted(f.ids, f.size);
    bool ok = true;
    ctx_.target_tree.for_each_overlap(b, [&](index_t i) {
      const TargetSimplex& k = ctx_.target_simplices[i];
      ok = ok && (det.removed(k.cell) || !geo::improper_intersection(f, k.simplex));
    });
    if (ok)
      ctx_.tool_tree.for_each_overlap(b, [&](index_t i) {
        const auto& t = ctx_.guard[i];  // the warped-quad rule: both triangulations of a warped quad
        const geo::IdSimplex ts =
            ctx_.simplex(3, {ctx_.work.tool(t[0]).value, ctx_.work.tool(t[1]).value, ctx_.work.tool(t[2]).value});
        // A 3D cell may stand on a tool face, on its outer side (the face reversed).
        if (solid && sorted(ts.ids, 3) == key) {
          ok = ok && !same_orientation(ts.ids, f.ids);
          return;
        }
        ok = ok && !geo::improper_intersection(f, ts);
      });
    auto kept = [&](index_t i) {
      const geo::IdSimplex& k = kept_pieces_[i];
      if (solid && sorted(k.ids, 3) == key) {  // the cell stands on a kept face: the whole face, reversed
        ok = ok && kept_faces_[kept_piece_face_[i]].key == piece_face[j] && !same_orientation(k.ids, f.ids);
        return;
      }
      ok = ok && !geo::improper_intersection(f, k);
    };
    if (ok) kept_tree_.for_each_overlap(b, kept);
    for (std::size_t i = kept_in_tree_; ok && i < kept_pieces_.size(); ++i)
      if (kept_boxes_[i].overlaps(b)) kept(static_cast<index_t>(i));
    auto check = [&](index_t i) {
      if (!active_[piece_cell_[i]]) return;
      if (sorted(pieces_[i].ids, pieces_[i].size) == key) {
        // The same triangle: merged for surfaces; two 3D cells share it only from opposite sides.
        ok = ok && !(solid && piece_solid_[i] && same_orientation(pieces_[i].ids, f.ids));
        return;
      }
      ok = ok && !geo::improper_intersection(f, pieces_[i]);
    };
    if (ok) piece_tree_.for_each_overlap(b, check);
    for (std::size_t i = in_tree_; ok && i < pieces_.size(); ++i)
      if (piece_boxes_[i].overlaps(b)) check(static_cast<index_t>(i));
    if (!ok) return false;
  }
  return !solid || valid_volume(type, nodes, mine);
}

bool FillerGuard::valid_volume(CellType type, std::span<const WorkNode> nodes,
                               const std::vector<geo::IdSimplex>& mine) const {
  std::array<geo::Vec3, 8> p{};
  for (std::size_t i = 0; i < nodes.size(); ++i) p[i] = ctx_.point(nodes[i]);
  if (geo::whole_cell_validity(type, std::span<const geo::Vec3>(p.data(), nodes.size())) != geo::CellValidity::valid)
    return false;
  // Valid by the exact signs but numerically flat (geometry/cell_quality.hpp): refused.
  if (geo::corner_scaled_jacobian(type, std::span<const geo::Vec3>(p.data(), nodes.size())) < geo::flat_cell_floor)
    return false;
  // The overlap oracle's view of the cell (geometry/cell_star.hpp): its cone from the centroid
  // must stay inside its faces (a thin cell on a warped quad can be valid and still fail it).
  std::array<index_t, 8> ids{};
  for (std::size_t i = 0; i < nodes.size(); ++i) ids[i] = nodes[i].value;
  if (geo::face_seen_from_behind(type, std::span<const index_t>(ids.data(), nodes.size()),
                                 std::span<const geo::Vec3>(p.data(), nodes.size()), /*strict=*/true) >= 0)
    return false;
  // Containment: no node of a kept item, tool triangle or active filler strictly inside. Every
  // such item meets the cell's faces at most in shared nodes (checked above), so a free node
  // of it that lies in the cell's box decides.
  geo::Box3 box;
  for (const geo::IdSimplex& f : mine) box.extend(box_of(f));
  bool ok = true;
  auto test = [&](const geo::IdSimplex& s) {
    for (int i = 0; ok && i < s.size; ++i) {
      if (!box.contains(s.p[i])) continue;
      if (std::any_of(nodes.begin(), nodes.end(), [&](WorkNode w) { return w.value == s.ids[i]; })) continue;
      ok = !strictly_inside(mine, s.p[i]);
    }
  };
  const Detection& det = ctx_.detection;
  ctx_.target_tree.for_each_overlap(box, [&](index_t i) {
    if (ok && !det.removed(ctx_.target_simplices[i].cell)) test(ctx_.target_simplices[i].simplex);
  });
  ctx_.tool_tree.for_each_overlap(box, [&](index_t i) {
    const auto& t = ctx_.guard[i];
    if (ok)
      test(ctx_.simplex(3, {ctx_.work.tool(t[0]).value, ctx_.work.tool(t[1]).value, ctx_.work.tool(t[2]).value}));
  });
  kept_tree_.for_each_overlap(box, [&](index_t i) {
    if (ok) test(kept_pieces_[i]);
  });
  for (std::size_t i = kept_in_tree_; ok && i < kept_pieces_.size(); ++i)
    if (kept_boxes_[i].overlaps(box)) test(kept_pieces_[i]);
  piece_tree_.for_each_overlap(box, [&](index_t i) {
    if (ok && active_[piece_cell_[i]]) test(pieces_[i]);
  });
  for (std::size_t i = in_tree_; ok && i < pieces_.size(); ++i)
    if (active_[piece_cell_[i]] && piece_boxes_[i].overlaps(box)) test(pieces_[i]);
  return ok;
}

FillerGuard::Handle FillerGuard::accept(CellType type, std::span<const WorkNode> nodes) {
  std::vector<geo::IdSimplex> mine;
  pieces(type, nodes, mine);
  Cell c{type, {}, pieces_.size(), mine.size()};
  std::copy(nodes.begin(), nodes.end(), c.nodes.begin());
  const Handle h = cells_.size();
  cells_.push_back(c);
  active_.push_back(1);
  for (const geo::IdSimplex& s : mine) {
    pieces_.push_back(s);
    piece_cell_.push_back(h);
    piece_boxes_.push_back(box_of(s));
    piece_solid_.push_back(dimension(type) == 3 ? 1 : 0);
  }
  // The pieces accepted last are scanned one by one; the others are in a box tree, rebuilt
  // when that tail outgrows tail_limit.
  if (pieces_.size() - in_tree_ > tail_limit(in_tree_)) {
    piece_tree_ = geo::BoxTree(piece_boxes_);
    in_tree_ = pieces_.size();
  }
  return h;
}

FillerGuard::Triangle FillerGuard::triangle(Handle h) const {
  const Cell& c = cells_[h];
  return {c.nodes[0], c.nodes[1], c.nodes[2]};
}

}  // namespace nhmd::insert
