// Beyond the paper (remedy_split; off with paper_only): a pocket that no single cell and no star
// from one point fills (a fine tool under a coarse S'' face: the pocket's kernel is empty) is
// split into cells one at a time by a local advancing front inside it. The front starts as the
// pocket's faces (outward from the void); each step puts one cell on a front face, a tet on a
// triangle and a pyramid on a quad (the face is its base, as in the star), its apex a node of
// the front or a new point in front of the face; the cell's other faces close the front faces
// they meet or join the front. Quads go first (only a pyramid on it closes a quad), then the
// smallest triangle. Every cell passes the filler guard as it is made (no crossing of
// kept cells, the tool, side faces or earlier fillers; whole-cell validity), and a new triangle
// may not lie on three nodes of a front quad (the quad would be met by triangles) nor fold onto a
// front face (coplanar across a shared edge: a void no cell can close). The pocket is
// filled when the front is empty; where it stalls (every open face failed since the last cell, a
// quad no pyramid fits, or a budget of cells, points and guard calls per face of the pocket),
// its cells are withdrawn and the pocket fails as before.
#include <algorithm>
#include <limits>
#include <map>
#include <utility>

#include "geometry/cell_quality.hpp"
#include "geometry/predicates.hpp"
#include "insert/front_internal.hpp"
#include "insert/pocket_cells.hpp"

namespace nhmd::insert::detail {

namespace {

using Key = std::array<WorkNode, 4>;
constexpr std::size_t kCandidates = 16;  // front nodes tried as the apex of one face, best first

bool has_node(const FrontFace& f, WorkNode v) {
  return std::find(f.nodes.begin(), f.nodes.begin() + f.size, v) != f.nodes.begin() + f.size;
}

// True if a and b are the same oriented polygon (the same cycle, from any node).
bool same_cycle(const FrontFace& a, const FrontFace& b) {
  if (a.size != b.size) return false;
  for (int s = 0; s < a.size; ++s) {
    bool same = true;
    for (int i = 0; i < a.size && same; ++i) same = a.nodes[(i + s) % a.size] == b.nodes[i];
    if (same) return true;
  }
  return false;
}

// The faces of a cell other than its base (local face 0 of the tet and pyramid built by
// star_cells is the front face itself), oriented out of the cell.
std::vector<FrontFace> other_faces(const FillerCell& c, const FrontFace& base) {
  std::vector<FrontFace> out;
  const CellDescriptor& d = descriptor(c.type);
  const Key kb = face_key(base);
  for (int f = 0; f < d.num_faces; ++f) {
    FrontFace g;
    g.size = d.faces[f].size;
    for (int i = 0; i < g.size; ++i) g.nodes[i] = c.nodes[d.faces[f].nodes[i]];
    if (face_key(g) != kb) out.push_back(g);
  }
  return out;
}

}  // namespace

bool FrontBuilder::fill_by_front(const std::vector<FrontFace>& pocket) {
  std::vector<FrontFace> front = pocket;
  std::vector<char> alive(front.size(), 1);
  std::map<Key, std::size_t> at;  // node set -> alive front face
  for (std::size_t i = 0; i < front.size(); ++i) at[face_key(front[i])] = i;
  std::size_t open = front.size();
  std::map<std::pair<WorkNode, WorkNode>, std::vector<std::size_t>> edge_faces;  // edge -> front faces (alive or not)
  const auto add_edges = [&](std::size_t i) {
    for (int k = 0; k < front[i].size; ++k)
      edge_faces[std::minmax(front[i].nodes[k], front[i].nodes[(k + 1) % front[i].size])].push_back(i);
  };
  for (std::size_t i = 0; i < front.size(); ++i) add_edges(i);
  std::vector<std::size_t> quads;  // the front's quads (they never join later: new faces are triangles)
  for (std::size_t i = 0; i < front.size(); ++i)
    if (front[i].size == 4) quads.push_back(i);
  const std::size_t points_before = ctx_.added_points.size();
  std::vector<FillerGuard::Handle> made;

  const auto point = [&](WorkNode v) { return ctx_.point(v); };
  const auto quality = [&](const FillerCell& c) {
    std::vector<geo::Vec3> p;
    for (int i = 0; i < num_nodes(c.type); ++i) p.push_back(point(c.nodes[i]));
    return geo::corner_scaled_jacobian(c.type, p);
  };
  // How many alive front faces the cell's other faces close, or -1 where one of them cannot be
  // (a face met the wrong way round, folded onto a front face, or on three nodes of a front quad).
  const auto closes = [&](const FillerCell& c, const FrontFace& base) {
    int n = 0;
    for (const FrontFace& g : other_faces(c, base)) {
      if (auto it = at.find(face_key(g)); it != at.end()) {
        // The cell lies in the void: its face and the void's (both outward) agree.
        if (!same_cycle(front[it->second], g)) return -1;
        ++n;
        continue;
      }
      // A new face folded onto a front face across a shared edge (coplanar, on the same side
      // of the edge: a void of zero thickness, which no cell closes).
      for (int e = 0; e < 3; ++e) {
        const WorkNode u = g.nodes[e], v = g.nodes[(e + 1) % 3], w = g.nodes[(e + 2) % 3];
        const geo::Point3 pu = point(u), pv = point(v), pw = point(w);
        const auto e_at = edge_faces.find(std::minmax(u, v));
        if (e_at == edge_faces.end()) continue;
        for (std::size_t i : e_at->second) {
          if (!alive[i]) continue;
          for (int k = 0; k < front[i].size; ++k) {
            const WorkNode x = front[i].nodes[k];
            if (x == u || x == v) continue;
            const geo::Point3 px = point(x);
            if (geo::orient3d(pu, pv, pw, px) != 0) continue;
            const geo::Vec3 d = geo::sub(pv, pu);
            if (geo::dot(geo::cross(d, geo::sub(pw, pu)), geo::cross(d, geo::sub(px, pu))) > 0) return -1;
          }
        }
      }
      for (std::size_t i : quads) {
        const FrontFace& q = front[i];
        if (alive[i] && has_node(q, g.nodes[0]) && has_node(q, g.nodes[1]) && has_node(q, g.nodes[2])) return -1;
      }
    }
    return n;
  };
  const auto place = [&](const FillerCell& c, std::size_t base) {
    made.push_back(guard_.accept(c.type, std::span<const WorkNode>(c.nodes.data(), num_nodes(c.type))));
    alive[base] = 0;
    at.erase(face_key(front[base]));
    --open;
    for (const FrontFace& g : other_faces(c, front[base])) {
      if (auto it = at.find(face_key(g)); it != at.end()) {
        alive[it->second] = 0;
        at.erase(it);
        --open;
        continue;
      }
      front.push_back(reversed(g));  // outward from the void: into the new cell
      alive.push_back(1);
      at[face_key(front.back())] = front.size() - 1;
      add_edges(front.size() - 1);
      ++open;
    }
  };
  std::size_t checks = 0;  // guard calls, bounded: a pocket that stalls is cut short
  const std::size_t max_checks = 64 * pocket.size() + 256;
  const auto valid = [&](const FillerCell& c) {
    ++checks;
    return guard_.valid(c.type, std::span<const WorkNode>(c.nodes.data(), num_nodes(c.type)));
  };
  // One cell on face `i`. Candidates: the front's nodes first (a pocket is closed with as few
  // new points as can be), those near the ideal apex (a regular cell's height in front of the
  // face; each face the cell closes counts as 0.5 nearer) before the others, at most
  // kCandidates of the others; then the ideal point itself, unless a front node is within 0.4
  // of the height of it; then points at a half, a quarter, ... of the ideal height (a thin
  // gap).
  const auto advance = [&](std::size_t i) {
    const FrontFace f = front[i];
    geo::Point3 c{0, 0, 0};
    double edge = 0;
    for (int k = 0; k < f.size; ++k) {
      c = geo::add(c, point(f.nodes[k]));
      edge += geo::norm(geo::sub(point(f.nodes[(k + 1) % f.size]), point(f.nodes[k])));
    }
    c = geo::scale(c, 1.0 / f.size);
    edge /= f.size;
    geo::Vec3 n = geo::cross(geo::sub(point(f.nodes[1]), point(f.nodes[0])), geo::sub(point(f.nodes[2]), point(f.nodes[0])));
    if (f.size == 4)
      n = geo::add(n, geo::cross(geo::sub(point(f.nodes[3]), point(f.nodes[2])), geo::sub(point(f.nodes[0]), point(f.nodes[2]))));
    const double len = geo::norm(n);
    if (!(len > 0)) return false;
    n = geo::scale(n, -1.0 / len);  // inward: into the void
    const double h = (f.size == 4 ? 0.7 : 0.8) * edge;
    const auto ideal = [&](double s) { return geo::add(c, geo::scale(n, s * h)); };

    std::vector<WorkNode> nodes;
    for (std::size_t j = 0; j < front.size(); ++j)
      if (alive[j])
        for (int k = 0; k < front[j].size; ++k)
          if (!has_node(f, front[j].nodes[k])) nodes.push_back(front[j].nodes[k]);
    std::sort(nodes.begin(), nodes.end());
    nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
    struct Candidate {
      double score;
      FillerCell cell;
    };
    std::vector<Candidate> near, far;
    const geo::Point3 p1 = ideal(1);
    double closest = std::numeric_limits<double>::infinity();
    for (WorkNode v : nodes) {
      const double d = geo::norm(geo::sub(point(v), p1)) / h;
      closest = std::min(closest, d);
      const FillerCell cell = star_cells(std::span<const FrontFace>(&f, 1), v)[0];
      if (!(quality(cell) > 0)) continue;
      const int m = closes(cell, f);
      if (m < 0) continue;
      const double score = d - 0.5 * m;
      (score < 0.7 ? near : far).push_back({score, cell});
    }
    const auto by_score = [](const Candidate& a, const Candidate& b) { return a.score < b.score; };
    std::stable_sort(near.begin(), near.end(), by_score);
    std::stable_sort(far.begin(), far.end(), by_score);
    if (far.size() > kCandidates) far.resize(kCandidates);
    for (const Candidate& k : near)
      if (valid(k.cell)) return place(k.cell, i), true;
    const auto try_point = [&](const geo::Point3& p) {
      ctx_.added_points.push_back(p);
      const WorkNode apex = ctx_.work.added(static_cast<index_t>(ctx_.added_points.size() - 1));
      const FillerCell cell = star_cells(std::span<const FrontFace>(&f, 1), apex)[0];
      if (closes(cell, f) >= 0 && valid(cell)) return place(cell, i), true;
      ctx_.added_points.pop_back();
      return false;
    };
    for (const Candidate& k : far)
      if (valid(k.cell)) return place(k.cell, i), true;
    if (closest > 0.4 && try_point(p1)) return true;
    for (const double sh : {0.5, 0.25, 0.12, 0.06, 0.03})
      if (try_point(ideal(sh))) return true;
    return false;
  };
  const auto area = [&](const FrontFace& f) {
    geo::Vec3 a{0, 0, 0};
    for (int k = 1; k + 1 < f.size; ++k)
      a = geo::add(a, geo::cross(geo::sub(point(f.nodes[k]), point(f.nodes[0])), geo::sub(point(f.nodes[k + 1]), point(f.nodes[0]))));
    return geo::norm(a);
  };

  // A face that failed is tried again once the front has changed; the front stalls when every
  // open face failed since the last cell, or after a budget of steps.
  // A pocket the front closes takes a few cells per face of it; one that grows beyond that
  // is stalling (every new point opens three faces), so the budget cuts it short.
  const std::size_t max_cells = 4 * pocket.size() + 24, max_points = pocket.size() + 8;
  const std::size_t budget = 8 * pocket.size() + 48;
  std::size_t version = 0;
  std::vector<std::size_t> failed_at(front.size(), std::numeric_limits<std::size_t>::max());
  std::vector<double> areas;
  for (const FrontFace& f : front) areas.push_back(area(f));
  for (std::size_t step = 0; open > 0 && step < budget && made.size() < max_cells &&
                            ctx_.added_points.size() - points_before <= max_points;
       ++step) {
    failed_at.resize(front.size(), std::numeric_limits<std::size_t>::max());
    for (std::size_t j = areas.size(); j < front.size(); ++j) areas.push_back(area(front[j]));
    std::size_t best = front.size();
    // Quads first (a quad is closed only by a pyramid on it: every triangle on one of its
    // edges would make another), the largest first; then triangles, the smallest first.
    const auto before = [&](std::size_t a, std::size_t b) {
      if (front[a].size != front[b].size) return front[a].size > front[b].size;
      return front[a].size == 4 ? areas[a] > areas[b] : areas[a] < areas[b];
    };
    for (std::size_t j = 0; j < front.size(); ++j)
      if (alive[j] && failed_at[j] != version && (best == front.size() || before(j, best))) best = j;
    if (best == front.size() || checks > max_checks) break;  // every open face failed since the last change
    if (advance(best)) {
      ++version;
    } else {
      // A quad no pyramid fits (from a front node or a new point) stays so as cells fill the
      // space around it: the pocket stalls at once.
      if (front[best].size == 4) break;
      failed_at[best] = version;
    }
  }
  if (open == 0) {
    cells_.insert(cells_.end(), made.begin(), made.end());
    return true;
  }
  for (FillerGuard::Handle h : made) guard_.set_active(h, false);
  ctx_.added_points.resize(points_before);
  return false;
}

}  // namespace nhmd::insert::detail
