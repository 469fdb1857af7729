// The surface connection beyond the paper (off with `nhmd insert --paper-only`): where the
// paper's choice makes a filler triangle that the guard rejects (degenerate, or crossing a kept
// cell, the tool or an earlier filler),
// - a strip apex moves to the next closest tool node that gives valid triangles, nodes in front
//   of the kept cell first (counted in apex_not_closest);
// - a non-manifold node whose sheets see different parts of the tool gets one apex per edge
//   (the group is split: groups_split);
// - a fan follows the shortest tool path whose triangles are all valid, first on the apexes'
//   side of the kept cell, retrying with the clashing edge forbidden where its own triangles meet;
// - a terminal node left without a valid fan gets a local repair: the apex of one neighbouring
//   group moves to a candidate that gives valid strips and fans at all its nodes.
// What the connection still cannot make goes to make_room (detect.hpp) through the evidence.
#include <algorithm>
#include <set>

#include "geometry/overlap.hpp"
#include "geometry/predicates.hpp"
#include "insert/surface_strip.hpp"

namespace nhmd::insert::detail {

// Apex candidates of a group, nearest first. For a single edge, the tool nodes strictly on the
// front side of its kept cell (exact orientation against the cell's first three nodes) come
// first: with every strip apex on one side of a consistently oriented target, the fans between
// neighbouring apexes need not cross the target (where a fan crosses it, the crossing runs from
// the terminal node to the tool and can cut kept cells of a fine target).
std::vector<index_t> StripBuilder::candidates(const Group& g) const {
  std::vector<index_t> c = graph_.closest_nodes(g.reference, kApexCandidates);
  if (g.edges.size() != 1) return c;
  const MeshArrays& target = ctx_.target;
  const auto n = target.cell(edges_[g.edges[0]].kept_cell.value);
  if (n.size() < 3) return c;
  const geo::Point3 &p0 = target.points[n[0]], &p1 = target.points[n[1]], &p2 = target.points[n[2]];
  std::stable_partition(c.begin(), c.end(),
                        [&](index_t t) { return geo::orient3d(p0, p1, p2, ctx_.surface.points[t]) > 0; });
  return c;
}

bool StripBuilder::strips_valid(const Group& g, index_t t) const {
  return std::all_of(g.edges.begin(), g.edges.end(), [&](std::size_t i) { return guard_.valid(strip(i, t)); });
}

// The nearest candidate whose strip triangles are all valid. None: a single edge keeps the
// closest node (and is blamed, so the hole grows there); a non-manifold group is split.
StripBuilder::ApexChoice StripBuilder::nearest_valid_apex(std::size_t gi, index_t closest) {
  for (index_t t : candidates(groups_[gi]))
    if (strips_valid(groups_[gi], t)) {
      if (t != closest) out_.apex_not_closest += groups_[gi].edges.size();
      return {t, false};
    }
  if (groups_[gi].edges.size() == 1) {
    strip_ok_[groups_[gi].edges[0]] = 0;
    return {closest, false};
  }
  return {closest, true};
}

// No tool node makes valid strip triangles for every edge anchored at this non-manifold node
// (its sheets see different parts of the tool): group gi keeps its first edge, every other edge
// gets a group of its own (reference: the edge centre, as for a manifold edge), queued right
// after position k of `order`; the fans at the node join them. The node loses its hub.
void StripBuilder::split(std::size_t gi, std::size_t k, std::vector<std::size_t>& order) {
  const std::size_t first_new = groups_.size();
  const std::vector<std::size_t> edges = groups_[gi].edges;
  for (auto it = hub_.begin(); it != hub_.end();) it = it->second == gi ? hub_.erase(it) : std::next(it);
  auto single = [&](std::size_t i) {
    const TerminalEdge& e = edges_[i];
    return Group{{i}, geo::midpoint(ctx_.target.points[e.a], ctx_.target.points[e.b]),
                 {std::min(e.a, e.b), std::max(e.a, e.b)}, invalid_index};
  };
  groups_[gi] = single(edges[0]);
  for (std::size_t j = 1; j < edges.size(); ++j) {
    group_of_[edges[j]] = groups_.size();
    groups_.push_back(single(edges[j]));
  }
  ++out_.groups_split;
  std::vector<std::size_t> fresh;
  for (std::size_t g = first_new; g < groups_.size(); ++g) fresh.push_back(g);
  order.insert(order.begin() + static_cast<std::ptrdiff_t>(k) + 1, fresh.begin(), fresh.end());
}

// The fan at v from `from` to `to` along the shortest tool path whose every triangle
// (v, path edge) is valid: first along tool nodes not behind v's kept cell (a fan that stays on
// the apexes' side does not cross the target), then along any.
bool StripBuilder::guarded_fan(index_t v, index_t from, index_t to, std::vector<FillerGuard::Handle>& made) {
  const MeshArrays& target = ctx_.target;
  const auto n = target.cell(edges_[at_.at(v)[0]].kept_cell.value);
  if (at_.at(v).size() == 2 && n.size() >= 3) {
    const geo::Point3 &p0 = target.points[n[0]], &p1 = target.points[n[1]], &p2 = target.points[n[2]];
    if (fan_along(v, from, to, made,
                  [&](index_t t) { return geo::orient3d(p0, p1, p2, ctx_.surface.points[t]) >= 0; }))
      return true;
  }
  return fan_along(v, from, to, made, [](index_t) { return true; });
}

// An edge whose triangle is invalid is not walked; a path whose own triangles meet each other
// is recomputed with the clashing edge forbidden (up to kFanRetries times).
template <class NodeOk>
bool StripBuilder::fan_along(index_t v, index_t from, index_t to, std::vector<FillerGuard::Handle>& made,
                             NodeOk&& node_ok) {
  const WorkNode apex = target_node(v);
  std::set<std::pair<index_t, index_t>> forbidden;
  for (int attempt = 0; attempt <= kFanRetries; ++attempt) {
    const std::vector<index_t> path = graph_.shortest_path(from, to, [&](index_t p, index_t q) {
      return node_ok(q) && !forbidden.count(std::minmax(p, q)) && guard_.valid({apex, tool_node(p), tool_node(q)});
    });
    if (path.empty()) return false;
    std::vector<geo::IdSimplex> mine;
    std::vector<Tri> tris;
    std::size_t clash = path.size();
    for (std::size_t s = 0; s + 1 < path.size() && clash == path.size(); ++s) {
      const Tri t{apex, tool_node(path[s]), tool_node(path[s + 1])};
      const geo::IdSimplex st = ctx_.simplex(3, {t[0].value, t[1].value, t[2].value});
      for (const geo::IdSimplex& o : mine)
        if (geo::improper_intersection(st, o)) clash = s;
      mine.push_back(st);
      tris.push_back(t);
    }
    if (clash != path.size()) {
      forbidden.insert(std::minmax(path[clash], path[clash + 1]));
      continue;
    }
    for (const Tri& t : tris) made.push_back(guard_.accept(t));
    return true;
  }
  return false;
}

// Moves the apex of one group meeting v so that the fans at all the group's nodes succeed;
// restores everything if no candidate does. (Moving two groups' apexes together, 8 x 8
// candidates, fixed none of the remaining failures of 1000 random crossing-plane cases and
// 84 coarse real-surface planes, so it is not done.)
void StripBuilder::repair(index_t v) {
  std::vector<std::size_t> touching;
  for (std::size_t i : at_.at(v)) touching.push_back(group_of_[i]);
  std::sort(touching.begin(), touching.end());
  touching.erase(std::unique(touching.begin(), touching.end()), touching.end());
  for (std::size_t gi : touching)
    if (move_apex(gi)) return;
}

// Tries the kApexCandidates closest tool nodes (to the group's reference) other than its
// current apex; keeps the first that gives valid strips and valid fans at all the group's
// nodes, and restores the previous strips and fans after each one that does not.
bool StripBuilder::move_apex(std::size_t gi) {
  Group& g = groups_[gi];
  std::map<index_t, std::vector<FillerGuard::Handle>> old_fans;
  for (index_t u : g.nodes) old_fans[u] = fan_handles_[u];
  std::vector<FillerGuard::Handle> old_strips;
  for (std::size_t i : g.edges) old_strips.push_back(strip_handle_[i]);
  const index_t old_apex = g.apex;
  const auto old_failed = failed_;
  auto set_old = [&](bool on) {
    for (FillerGuard::Handle h : old_strips) guard_.set_active(h, on);
    for (const auto& [u, hs] : old_fans)
      for (FillerGuard::Handle h : hs) guard_.set_active(h, on);
  };
  for (index_t c : graph_.closest_nodes(g.reference, kApexCandidates)) {
    if (c == old_apex) continue;
    set_old(false);
    if (strips_valid(g, c)) {
      set_apex(g, c);
      bool ok = true;
      for (auto it = g.nodes.begin(); ok && it != g.nodes.end(); ++it) ok = fan_at(*it);
      if (ok) {
        out_.apex_not_closest += g.edges.size();
        return true;
      }
      for (std::size_t i : g.edges) guard_.set_active(strip_handle_[i], false);
      for (index_t u : g.nodes)
        for (FillerGuard::Handle h : fan_handles_[u]) guard_.set_active(h, false);
    }
    g.apex = old_apex;
    for (std::size_t k = 0; k < g.edges.size(); ++k) strip_handle_[g.edges[k]] = old_strips[k];
    for (const auto& [u, hs] : old_fans) fan_handles_[u] = hs;
    failed_ = old_failed;
    set_old(true);
  }
  return false;
}

}  // namespace nhmd::insert::detail
