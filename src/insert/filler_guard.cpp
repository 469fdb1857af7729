// The filler guard (filler_guard.hpp).
#include "insert/filler_guard.hpp"

#include <algorithm>

#include "geometry/intersect.hpp"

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

}  // namespace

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
  const Detection& det = ctx_.detection;
  for (const geo::IdSimplex& f : mine) {
    const geo::Box3 b = box_of(f);
    bool ok = true;
    ctx_.target_tree.for_each_overlap(b, [&](index_t i) {
      const TargetSimplex& k = ctx_.target_simplices[i];
      ok = ok && (det.removed(k.cell) || !geo::improper_intersection(f, k.simplex));
    });
    if (ok)
      ctx_.tool_tree.for_each_overlap(b, [&](index_t i) {
        const auto& t = ctx_.guard[i];  // the warped-quad rule: both triangulations of a warped quad
        ok = ok && !geo::improper_intersection(f, ctx_.simplex(3, {ctx_.work.tool(t[0]).value, ctx_.work.tool(t[1]).value,
                                                                   ctx_.work.tool(t[2]).value}));
      });
    const auto key = sorted(f.ids, f.size);
    auto check = [&](index_t i) {
      ok = ok && (!active_[piece_cell_[i]] || sorted(pieces_[i].ids, pieces_[i].size) == key ||
                  !geo::improper_intersection(f, pieces_[i]));
    };
    if (ok) piece_tree_.for_each_overlap(b, check);
    for (std::size_t i = in_tree_; ok && i < pieces_.size(); ++i)
      if (piece_boxes_[i].overlaps(b)) check(static_cast<index_t>(i));
    if (!ok) return false;
  }
  return true;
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
  }
  // The pieces accepted last are scanned one by one; the others are in a box tree, rebuilt
  // when that tail outgrows a third of it.
  if (pieces_.size() - in_tree_ > std::max<std::size_t>(64, in_tree_ / 3)) {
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
