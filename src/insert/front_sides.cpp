// Step 1 of the volume front (front.hpp, paper 3.3): S''' as a surface of its own, each S''
// node mapped to its closest S''' node, and each S'' edge (p, q) joined to the shortest S'''
// path m(p) .. m(q) by a triangle (one node), a quad (one edge) or a fan of triangles. Each
// side face passes the filler guard as it is made. Beyond the paper (remedy_side, off with
// paper_only): where the fan's plain split gives a face the guard refuses, the other splits.
#include <algorithm>
#include <cmath>

#include "insert/front_internal.hpp"
#include "insert/pocket_cells.hpp"

namespace nhmd::insert::detail {

FrontBuilder::FrontBuilder(InsertionContext& ctx, const std::vector<FrontFace>& s2, const std::vector<FrontFace>& s3,
                           bool paper_only, bool split_pockets, bool merge_pockets, VolumeConnection& out)
    : ctx_(ctx),
      s2_(s2),
      s3_(s3),
      paper_only_(paper_only),
      split_(split_pockets && !paper_only),
      merge_(merge_pockets && !paper_only),
      out_(out),
      guard_(ctx) {
  for (const FrontFace& f : s3_)
    for (int i = 0; i < f.size; ++i) s3s_.local.emplace(f.nodes[i], 0);
  index_t next = 0;
  for (auto& [w, id] : s3s_.local) {  // ascending work node: deterministic
    id = next++;
    s3s_.work.push_back(w);
  }
  std::vector<geo::Point3> points;
  for (WorkNode w : s3s_.work) points.push_back(ctx_.point(w));
  std::vector<PolygonSurface::Face> faces;
  for (std::size_t k = 0; k < s3_.size(); ++k) {
    const FrontFace& f = s3_[k];
    PolygonSurface::Face pf;
    pf.size = f.size;
    for (int i = 0; i < f.size; ++i) pf.nodes[i] = s3s_.local.at(f.nodes[i]);
    for (int i = 0; i < f.size; ++i) s3s_.face_of_edge[{pf.nodes[i], pf.nodes[(i + 1) % f.size]}] = k;
    faces.push_back(pf);
  }
  s3s_.surface = PolygonSurface(std::move(points), std::move(faces));
  for (const FrontFace& f : s2_) guard_.add_kept_face(std::span<const WorkNode>(f.nodes.data(), f.size));
  s3_claimed_.assign(s3_.size(), 0);
}

void FrontBuilder::map_nodes() {
  for (const FrontFace& f : s2_)
    for (int i = 0; i < f.size; ++i) {
      const WorkNode p = f.nodes[i];
      if (m_.count(p)) continue;
      const index_t closest = s3s_.surface.closest_node(ctx_.point(p));
      m_[p] = closest;
      if (paper_only_) continue;
      // Beyond the paper (remedy_side): where the segment from p to its closest S''' node
      // crosses S'', the tool or a kept cell, the closest node that p sees instead.
      const auto sees = [&](index_t a) {
        const std::array<WorkNode, 2> seg = {p, s3s_.work[a]};
        return guard_.valid(CellType::line, seg);
      };
      if (sees(closest)) continue;
      for (index_t a : s3s_.surface.closest_nodes(ctx_.point(p), 16))
        if (sees(a)) {
          m_[p] = a;
          ++out_.remedy_side;
          break;
        }
    }
}

// The polygon p, q, n_L, .., n_0 as triangles: n_0 .. n_split on p, n_split .. n_L on q, and
// (p, q, n_split) between them.
std::vector<FrontFace> FrontBuilder::fan(WorkNode p, WorkNode q, const std::vector<index_t>& path,
                                         std::size_t split) const {
  std::vector<FrontFace> faces;
  auto tri = [&](WorkNode a, WorkNode b, WorkNode c) {
    FrontFace f;
    f.size = 3;
    f.nodes = {a, b, c, WorkNode{}};
    faces.push_back(f);
  };
  const auto n = [&](std::size_t i) { return s3s_.work[path[i]]; };
  tri(p, q, n(split));
  for (std::size_t i = split; i + 1 < path.size(); ++i) tri(q, n(i + 1), n(i));
  for (std::size_t i = 0; i < split; ++i) tri(p, n(i + 1), n(i));
  return faces;
}

bool FrontBuilder::try_sides(SideFaces& s, const std::vector<FrontFace>& faces) {
  for (const FrontFace& f : faces) {
    const CellType t = f.size == 3 ? CellType::triangle : CellType::quadrilateral;
    if (!guard_.valid(t, std::span<const WorkNode>(f.nodes.data(), f.size))) return false;
  }
  s.handles.clear();
  for (const FrontFace& f : faces)
    s.handles.push_back(guard_.accept(f.size == 3 ? CellType::triangle : CellType::quadrilateral,
                                      std::span<const WorkNode>(f.nodes.data(), f.size)));
  s.faces = faces;
  return true;
}

void FrontBuilder::make_sides() {
  // The shortest paths first, each edge once (as it runs in the first face that has it).
  for (const FrontFace& f : s2_)
    for (int i = 0; i < f.size; ++i) {
      const WorkNode p = f.nodes[i], q = f.nodes[(i + 1) % f.size];
      const auto key = std::minmax(p, q);
      if (sides_.count(key)) continue;
      SideFaces s;
      s.p = p;
      s.q = q;
      s.path = s3s_.surface.shortest_path(m_.at(p), m_.at(q));
      s.ok = !s.path.empty();
      sides_.emplace(key, s);
    }
  // At an S'' node p between edges r -> p and p -> q of one face, a walk that comes into m(p)
  // from y and goes back to y leaves m(p) with two faces of the pocket only (the side faces on
  // the S''' edge y-m(p), one each way) when either is a quad: no cell can fill that pocket.
  // Beyond the paper (remedy_side): such a quad becomes two triangles.
  std::set<std::pair<WorkNode, WorkNode>> split_quads;
  auto path_of = [&](WorkNode p, WorkNode q) {
    const SideFaces& s = sides_.at(std::minmax(p, q));
    std::vector<index_t> path = s.path;
    if (s.p != p) std::reverse(path.begin(), path.end());
    return path;
  };
  if (!paper_only_)
    for (const FrontFace& f : s2_)
      for (int i = 0; i < f.size; ++i) {
        const WorkNode r = f.nodes[(i + f.size - 1) % f.size], p = f.nodes[i], q = f.nodes[(i + 1) % f.size];
        const auto in = path_of(r, p), out = path_of(p, q);
        if (in.size() < 2 || out.size() < 2 || in[in.size() - 2] != out[1]) continue;
        if (in.size() == 2) split_quads.insert(std::minmax(r, p));
        if (out.size() == 2) split_quads.insert(std::minmax(p, q));
      }
  for (auto& [key, s] : sides_)
    if (s.ok) build_side(s, split_quads.count(key) > 0);
  if (!paper_only_) remap_nodes();
  for (const auto& [key, s] : sides_)
    for (const FrontFace& sf : s.faces) (sf.size == 3 ? out_.side_triangles : out_.side_quads) += 1;
}

// The side faces of s along s.path (not empty), each through the guard; s.ok says if they passed.
void FrontBuilder::build_side(SideFaces& s, bool split_quad) {
  const WorkNode p = s.p, q = s.q;
  const std::size_t L = s.path.size() - 1;
  if (L == 0 || (L == 1 && !split_quad)) {
    FrontFace one;
    if (L == 0) {
      one.size = 3;
      one.nodes = {p, q, s3s_.work[s.path[0]], WorkNode{}};
    } else {
      one.size = 4;
      one.nodes = {p, q, s3s_.work[s.path[1]], s3s_.work[s.path[0]]};
    }
    s.ok = try_sides(s, {one});
    if (!s.ok) s.faces = {one};
    // Beyond the paper (remedy_side): a quad the guard refuses as two triangles, either way.
    for (std::size_t k = 0; !s.ok && !paper_only_ && L == 1 && k < 2; ++k)
      if (try_sides(s, fan(p, q, s.path, k))) {
        s.ok = true;
        ++out_.remedy_side;
      }
  } else {
    out_.remedy_side += split_quad;
    // Each inner path node to the nearer of p and q (a split quad: its diagonal from the
    // S''' node nearer to the other S'' node's end).
    const geo::Point3 &pp = ctx_.point(p), &pq = ctx_.point(q);
    std::size_t split = 0;
    if (L == 1) {
      const geo::Point3 &a = ctx_.point(s3s_.work[s.path[0]]), &b = ctx_.point(s3s_.work[s.path[1]]);
      split = geo::distance2(pp, b) < geo::distance2(pq, a) ? 1 : 0;
    }
    for (std::size_t k = 1; k < L; ++k) {
      const geo::Point3& a = ctx_.point(s3s_.work[s.path[k]]);
      split += geo::distance2(a, pp) < geo::distance2(a, pq);
    }
    s.ok = try_sides(s, fan(p, q, s.path, split));
    if (!s.ok && !paper_only_) {
      // Remedy: the other splits, nearest to the plain one first.
      for (std::size_t d = 1; !s.ok && d <= L; ++d)
        for (const std::size_t k : {split + d, split - d})
          if (!s.ok && k <= L && try_sides(s, fan(p, q, s.path, k))) {
            s.ok = true;
            ++out_.remedy_side;
          }
    }
    if (!s.ok && !paper_only_) {
      // Remedy: another path, over the S''' edges that p or q sees by a valid triangle, and
      // on it the first split that the guard accepts.
      const auto seen = [&](index_t from, index_t to) {
        for (const WorkNode apex : {p, q}) {
          const std::array<WorkNode, 3> t = {apex, s3s_.work[to], s3s_.work[from]};
          if (guard_.valid(t)) return true;
        }
        return false;
      };
      const std::vector<index_t> other = s3s_.surface.shortest_path(m_.at(p), m_.at(q), seen);
      if (other.size() >= 2 && other != s.path)
        for (std::size_t k = 0; !s.ok && k < other.size(); ++k)
          if (try_sides(s, fan(p, q, other, k))) {
            s.ok = true;
            s.path = other;
            ++out_.remedy_side;
          }
    }
    if (!s.ok) s.faces = fan(p, q, s.path, split);
  }
}

// Beyond the paper (remedy_side): where the side faces of an edge cross (most often the side
// faces of a neighbouring edge, from S'' nodes far from S'''), one of its ends is mapped to
// another of its closest S''' nodes and every side face at that end is made again; kept if
// they all pass, else everything is put back.
void FrontBuilder::remap_nodes() {
  std::map<WorkNode, std::vector<std::pair<WorkNode, WorkNode>>> edges_at;
  for (const auto& [key, s] : sides_) {
    edges_at[key.first].push_back(key);
    edges_at[key.second].push_back(key);
  }
  for (auto& [key, bad] : sides_) {
    if (bad.ok) continue;
    for (const WorkNode p : {key.first, key.second}) {
      if (bad.ok) break;
      const index_t before = m_.at(p);
      for (const index_t a : s3s_.surface.closest_nodes(ctx_.point(p), 6)) {
        if (a == before) continue;
        std::vector<SideFaces> saved;
        for (const auto& k : edges_at.at(p)) {
          SideFaces& s = sides_.at(k);
          saved.push_back(s);
          if (s.ok)
            for (FillerGuard::Handle h : s.handles) guard_.set_active(h, false);
        }
        const std::size_t remedies = out_.remedy_side;
        m_[p] = a;
        bool all = true;
        for (const auto& k : edges_at.at(p)) {
          SideFaces& s = sides_.at(k);
          s.path = s3s_.surface.shortest_path(m_.at(s.p), m_.at(s.q));
          s.handles.clear();
          s.faces.clear();
          s.ok = !s.path.empty();
          if (s.ok) build_side(s, false);
          all = all && s.ok;
        }
        if (all) {
          out_.remedy_side = remedies + 1;
          break;
        }
        // Put everything back.
        for (const auto& k : edges_at.at(p)) {
          SideFaces& s = sides_.at(k);
          if (s.ok)
            for (FillerGuard::Handle h : s.handles) guard_.set_active(h, false);
        }
        std::size_t i = 0;
        for (const auto& k : edges_at.at(p)) {
          SideFaces& s = sides_.at(k);
          s = saved[i++];
          if (s.ok)
            for (FillerGuard::Handle h : s.handles) guard_.set_active(h, true);
        }
        m_[p] = before;
        out_.remedy_side = remedies;
      }
    }
  }
}

std::pair<std::vector<FrontFace>, std::vector<index_t>> FrontBuilder::side(WorkNode p, WorkNode q) const {
  const SideFaces& s = sides_.at(std::minmax(p, q));
  if (s.p == p) return {s.faces, s.path};
  std::vector<FrontFace> faces;
  for (const FrontFace& f : s.faces) faces.push_back(reversed(f));
  return {faces, std::vector<index_t>(s.path.rbegin(), s.path.rend())};
}

}  // namespace nhmd::insert::detail
