// The paper's surface connection (3.2): one strip triangle per terminal edge to its closest
// tool node (apex groups: surface_strip.hpp), then at each terminal node the fan along the
// shortest tool path between the apexes of its two edges. What goes beyond the paper (another
// apex where the closest one gives an invalid triangle, fans that avoid invalid triangles, the
// local repair, split groups) is in surface_repairs.cpp and is off with paper_only; the
// self-check of the result is in surface_check.cpp.
#include "insert/connect_surface.hpp"

#include <algorithm>
#include <set>

#include "insert/surface_check.hpp"
#include "insert/surface_strip.hpp"

namespace nhmd::insert {

namespace detail {

StripBuilder::StripBuilder(const InsertionContext& ctx, bool paper_only, SurfaceConnection& out, Evidence& ev)
    : ctx_(ctx),
      paper_only_(paper_only),
      edges_(ctx.detection.terminal_edges),
      graph_(ctx.S),
      out_(out),
      ev_(ev),
      guard_(ctx) {
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    at_[edges_[i].a].push_back(i);
    at_[edges_[i].b].push_back(i);
  }
  for (const auto& [v, list] : at_) out.non_manifold_nodes += list.size() > 2;
  make_groups();
}

std::vector<Tri> StripBuilder::run() {
  choose_apexes();
  for (const auto& [v, list] : at_) fan_at(v);
  if (!paper_only_)
    for (const auto& [v, list] : at_)
      if (failed_.count(v)) repair(v);
  for (const auto& [v, ends] : failed_) {
    ev_.add("no path along the tool surface from {} to {} whose fan at {} is free of crossings",
            ctx_.name(tool_node(ends.first)), ctx_.name(tool_node(ends.second)), ctx_.name(target_node(v)));
    ev_.blame(target_node(v));
  }
  for (std::size_t i = 0; i < edges_.size(); ++i)
    if (!strip_ok_[i]) {
      ev_.blame(target_node(edges_[i].a));
      ev_.blame(target_node(edges_[i].b));
    }
  std::vector<Tri> tris;
  for (FillerGuard::Handle h : strip_handle_) tris.push_back(guard_.triangle(h));
  out_.strip_triangles = tris.size();
  for (const auto& [v, handles] : fan_handles_)
    for (FillerGuard::Handle h : handles) tris.push_back(guard_.triangle(h));
  out_.path_triangles = tris.size() - out_.strip_triangles;
  std::vector<Tri> made;
  std::set<Tri> seen;
  for (const Tri& t : tris) {
    Tri key = t;
    std::sort(key.begin(), key.end());
    if (seen.insert(key).second)
      made.push_back(t);
    else
      ++out_.duplicates_merged;
  }
  return made;
}

// Terminal edge i (kept cell a -> b) and apex t as (b, a, t): the kept cell's orientation goes on.
Tri StripBuilder::strip(std::size_t i, index_t t) const {
  return {target_node(edges_[i].b), target_node(edges_[i].a), tool_node(t)};
}

void StripBuilder::make_groups() {
  const MeshArrays& target = ctx_.target;
  group_of_.assign(edges_.size(), 0);
  std::map<index_t, std::size_t> anchor;  // non-manifold node -> its group
  for (std::size_t i = 0; i < edges_.size(); ++i) {
    const TerminalEdge& e = edges_[i];
    const bool na = non_manifold(e.a), nb = non_manifold(e.b);
    std::size_t g;
    if (na || nb) {
      const index_t v = na && nb ? std::min(e.a, e.b) : na ? e.a : e.b;
      auto [it, fresh] = anchor.try_emplace(v, groups_.size());
      if (fresh) groups_.push_back({{}, target.points[v], {}, invalid_index});
      g = it->second;
    } else {
      g = groups_.size();
      groups_.push_back({{}, geo::midpoint(target.points[e.a], target.points[e.b]), {}, invalid_index});
    }
    group_of_[i] = g;
    groups_[g].edges.push_back(i);
    groups_[g].nodes.push_back(e.a);
    groups_[g].nodes.push_back(e.b);
  }
  for (Group& g : groups_) {
    std::sort(g.nodes.begin(), g.nodes.end());
    g.nodes.erase(std::unique(g.nodes.begin(), g.nodes.end()), g.nodes.end());
  }
  for (const auto& [v, g] : anchor) hub_[v] = g;
}

void StripBuilder::set_apex(Group& g, index_t t) {
  g.apex = t;
  for (std::size_t i : g.edges) strip_handle_[i] = guard_.accept(strip(i, t));
}

// The apex of each group: the paper's closest tool node (beyond the paper: the nearest one
// whose strip triangles are valid, nearest_valid_apex). Non-manifold groups first, as their
// apex is shared by the most triangles.
void StripBuilder::choose_apexes() {
  strip_handle_.assign(edges_.size(), 0);
  strip_ok_.assign(edges_.size(), 1);
  std::vector<std::size_t> order;
  std::vector<char> first(groups_.size(), 0);
  for (std::size_t g = 0; g < groups_.size(); ++g) {
    const TerminalEdge& e = edges_[groups_[g].edges[0]];
    first[g] = groups_[g].edges.size() > 1 || non_manifold(e.a) || non_manifold(e.b);
    if (first[g]) order.push_back(g);
  }
  for (std::size_t g = 0; g < groups_.size(); ++g)
    if (!first[g]) order.push_back(g);
  for (std::size_t k = 0; k < order.size(); ++k) {
    const std::size_t gi = order[k];
    index_t apex = graph_.closest_node(groups_[gi].reference);
    if (!paper_only_) {
      const ApexChoice c = nearest_valid_apex(gi, apex);
      if (c.split) {
        split(gi, k, order);
        --k;  // redo this group, now its first edge alone (wraps to 0 and back for k = 0)
        continue;
      }
      apex = c.apex;
    }
    set_apex(groups_[gi], apex);
  }
}

// The fan at terminal node v from tool node `from` to `to`: one triangle (v, path edge) per edge
// of the shortest tool path (beyond the paper: guarded_fan, a path whose triangles are valid).
bool StripBuilder::fan(index_t v, index_t from, index_t to, std::vector<FillerGuard::Handle>& made) {
  if (!paper_only_) return guarded_fan(v, from, to, made);
  const std::vector<index_t> path = graph_.shortest_path(from, to);
  if (path.empty()) return false;
  for (std::size_t s = 0; s + 1 < path.size(); ++s)
    made.push_back(guard_.accept({target_node(v), tool_node(path[s]), tool_node(path[s + 1])}));
  return true;
}

// (Re)builds the fans at v from the current apexes of its terminal edges.
bool StripBuilder::fan_at(index_t v) {
  for (FillerGuard::Handle h : fan_handles_[v]) guard_.set_active(h, false);
  std::vector<FillerGuard::Handle>& made = fan_handles_[v];
  made.clear();
  failed_.erase(v);
  const std::vector<std::size_t>& list = at_.at(v);
  std::set<index_t> distinct;
  for (std::size_t i : list) distinct.insert(apex_of(i));
  if (distinct.size() < 2) return true;
  bool ok = true;
  auto one = [&](index_t from, index_t to) {
    if (fan(v, from, to, made)) return;
    if (ok) failed_[v] = {from, to};
    ok = false;
  };
  if (list.size() == 2) {
    // The edge entering v (kept cell runs a -> v) first: the fan then continues both strip
    // triangles' orientation.
    std::size_t first = list[0], second = list[1];
    if (edges_[first].b != v && edges_[second].b == v) std::swap(first, second);
    one(apex_of(first), apex_of(second));
  } else {
    // A non-manifold node whose edges reach several tool nodes (some are anchored at another
    // non-manifold node): join every other tool node to the apex anchored here (or to v's
    // closest node).
    const auto hub = hub_.find(v);
    const index_t c = hub != hub_.end() ? groups_[hub->second].apex : graph_.closest_node(ctx_.target.points[v]);
    // Orientation: a fan from `from` to `to` traverses (v, from) away from v and (v, to)
    // towards v; a strip triangle whose kept cell enters v (runs a -> v) traverses (v, apex)
    // towards v, one that leaves v away from it. An edge (v, apex) used by two triangles only is
    // manifold, and there the two must go opposite ways (the rule of issue 17); with more
    // triangles on it either way is right. So a fan starts at an apex whose strip triangles
    // enter v rather than leave it (as at a manifold node: the entering edge's apex first), and
    // where that does not decide (as many of each), it goes the way that balances the
    // traversals of (v, c) counted so far.
    auto strips = [&](index_t apex, bool entering) {
      std::size_t n = 0;
      for (std::size_t i : list) n += apex_of(i) == apex && (edges_[i].b == v) == entering;
      return n;
    };
    std::size_t c_to_v = strips(c, true), v_to_c = strips(c, false);
    std::vector<std::pair<index_t, bool>> fans;  // (apex t, the fan runs from t to c)
    for (int pass = 0; pass < 2; ++pass)
      for (index_t t : distinct) {
        if (t == c) continue;
        const std::size_t t_in = strips(t, true), t_out = strips(t, false);
        if ((pass == 0) != (t_in != t_out)) continue;
        const bool from_t = pass == 0 ? t_in > t_out : c_to_v <= v_to_c;
        ++(from_t ? c_to_v : v_to_c);
        fans.push_back({t, from_t});
      }
    std::sort(fans.begin(), fans.end());  // made in apex order, as before
    for (const auto& [t, from_t] : fans) {
      if (from_t)
        one(t, c);
      else
        one(c, t);
    }
  }
  return ok;
}

}  // namespace detail

SurfaceConnection connect_surface(const InsertionContext& ctx, bool paper_only) {
  SurfaceConnection out;
  Evidence ev(ctx, out.failures);
  out.triangles = detail::StripBuilder(ctx, paper_only, out, ev).run();
  check_surface_connection(ctx, out.triangles, ev);
  ev.close();
  out.stuck_nodes = ev.stuck();
  return out;
}

}  // namespace nhmd::insert
