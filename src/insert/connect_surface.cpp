#include "insert/connect_surface.hpp"

#include <algorithm>
#include <fmt/format.h>
#include <map>
#include <set>
#include <span>

#include "geometry/box_tree.hpp"
#include "geometry/intersect.hpp"
#include "geometry/overlap.hpp"

namespace nhmd::insert {

namespace {

constexpr std::size_t kMaxEvidence = 40;

using Tri = std::array<index_t, 3>;

// The work numbering of the insertion context (ids.hpp) on raw values, as the exact overlap
// test (geo::IdSimplex) takes them: a filler's nodes are tool nodes and target nodes.
struct Work {
  const InsertionContext& ctx;
  const MeshArrays& target;
  [[nodiscard]] bool is_tool(index_t w) const { return ctx.work.is_tool(ctx.work.from_raw(w)); }
  /// The work value of target node v.
  [[nodiscard]] index_t of_target(index_t v) const { return ctx.work.target(v).value; }
  /// The target node of a target work value.
  [[nodiscard]] index_t target_id(index_t w) const { return ctx.work.target_id(ctx.work.from_raw(w)); }
  [[nodiscard]] const geo::Point3& point(index_t w) const { return ctx.point(ctx.work.from_raw(w)); }
  [[nodiscard]] std::string name(index_t w) const { return ctx.name(ctx.work.from_raw(w)); }
  [[nodiscard]] std::string tri(const Tri& t) const {
    return fmt::format("[{}; {}; {}]", name(t[0]), name(t[1]), name(t[2]));
  }
  /// The segment (size 2) or triangle (size 3) of work ids `ids`, with its points.
  [[nodiscard]] geo::IdSimplex simplex(int size, const std::array<index_t, 3>& ids) const {
    return ctx.simplex(size, ids);
  }
};

geo::Box3 box_of(const geo::IdSimplex& s) { return geo::bounding_box(std::span<const geo::Point3>(s.p.data(), s.size)); }

// Calls f(c, simplex) for every kept line and triangle of the target (quads as two triangles),
// whose box overlaps `box`, ascending (the context's target simplices, masked by the removal).
template <class F>
void for_each_kept_simplex_near(const Work& w, const geo::Box3& box, F&& f) {
  const Detection& det = w.ctx.detection;
  w.ctx.target_tree.for_each_overlap(box, [&](index_t i) {
    const TargetSimplex& s = w.ctx.target_simplices[i];
    if (!det.removed(s.cell)) f(s);
  });
}

class Evidence {
 public:
  explicit Evidence(std::vector<std::string>& out) : out_(out) {}
  template <class... A>
  void add(fmt::format_string<A...> f, A&&... a) {
    ++count_;
    if (out_.size() < kMaxEvidence) out_.push_back(fmt::format(f, std::forward<A>(a)...));
  }
  void close() {
    if (count_ > out_.size()) out_.push_back(fmt::format("... {} violations in all", count_));
  }
  /// Names a target node (a work id that is not a tool node is ignored) where the connection
  /// failed: SurfaceConnection::stuck_nodes.
  void blame(const Work& w, index_t id) {
    if (!w.is_tool(id)) stuck_.insert(w.target_id(id));
  }
  void blame(const Work& w, std::span<const index_t> ids) {
    for (index_t id : ids) blame(w, id);
  }
  [[nodiscard]] std::vector<index_t> stuck() const { return {stuck_.begin(), stuck_.end()}; }

 private:
  std::vector<std::string>& out_;
  std::size_t count_ = 0;
  std::set<index_t> stuck_;
};

// How many next-closest tool nodes are tried as a strip triangle's apex.
constexpr std::size_t kApexCandidates = 24;
// How many times a fan's shortest path is recomputed with the tool edge of a conflicting fan
// triangle forbidden, before the conflict is reported.
constexpr int kFanRetries = 64;

// Validity of a new filler triangle against everything already in the result: not
// degenerate, and no intersection beyond shared nodes with a kept target cell, a tool triangle
// or an active filler triangle accepted before it. Every strip and fan triangle enters the
// result through this guard, so the filler set stays free of folds and crossings as it grows;
// a filler can be withdrawn (made inactive) when its strip is repaired.
class FillerGuard {
 public:
  explicit FillerGuard(const Work& w) : w_(w) {}

  /// Not degenerate, and meets no kept cell, tool triangle or active filler beyond shared nodes
  /// (an active filler with the same three nodes is not a conflict: duplicates are merged).
  [[nodiscard]] bool valid(const Tri& t) const {
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2]) return false;
    const geo::IdSimplex f = w_.simplex(3, t);
    if (geo::collinear(f.p[0], f.p[1], f.p[2])) return false;
    const geo::Box3 b = box_of(f);
    bool ok = true;
    for_each_kept_simplex_near(w_, b, [&](const TargetSimplex& k) { ok = ok && !geo::improper_intersection(f, k.simplex); });
    if (ok)
      w_.ctx.tool_tree.for_each_overlap(
          b, [&](index_t i) { ok = ok && !geo::improper_intersection(f, w_.simplex(3, w_.ctx.surface.triangles[i])); });
    const Tri mine = sorted(t);
    auto check = [&](index_t i) {
      ok = ok && (!active_[i] || sorted(fillers_[i].ids) == mine || !geo::improper_intersection(f, fillers_[i]));
    };
    if (ok) filler_tree_.for_each_overlap(b, check);
    for (std::size_t i = in_tree_; ok && i < fillers_.size(); ++i)
      if (filler_boxes_[i].overlaps(b)) check(static_cast<index_t>(i));
    return ok;
  }
  /// Adds t (active) and returns its handle.
  std::size_t accept(const Tri& t) {
    fillers_.push_back(w_.simplex(3, t));
    filler_boxes_.push_back(box_of(fillers_.back()));
    active_.push_back(1);
    // The fillers accepted last are scanned one by one; the others are in a box tree, rebuilt
    // when that tail outgrows a third of it.
    if (fillers_.size() - in_tree_ > std::max<std::size_t>(64, in_tree_ / 3)) {
      filler_tree_ = geo::BoxTree(filler_boxes_);
      in_tree_ = fillers_.size();
    }
    return fillers_.size() - 1;
  }
  void set_active(std::size_t h, bool on) { active_[h] = on ? 1 : 0; }
  [[nodiscard]] Tri triangle(std::size_t h) const { return fillers_[h].ids; }

 private:
  [[nodiscard]] static Tri sorted(Tri t) {
    std::sort(t.begin(), t.end());
    return t;
  }
  const Work& w_;
  std::vector<geo::IdSimplex> fillers_;
  std::vector<geo::Box3> filler_boxes_;
  std::vector<char> active_;
  geo::BoxTree filler_tree_;
  std::size_t in_tree_ = 0;  // fillers [0, in_tree_) are in filler_tree_
};

// Steps 1 and 2 of the paper: strip triangles, then the fans along shortest tool paths, each
// triangle checked by the guard as it is made. The strip triangles come in apex groups that
// share one apex: a terminal edge on its own, or all the edges anchored at one non-manifold
// node (the paper's "closest node of the non-manifold node"). Where no valid fan exists at a
// terminal node, the apex of one of the groups meeting there is moved to the next closest tool
// node that gives valid strip triangles and valid fans at every node of that group (a local
// repair, undone if no candidate works).
class StripBuilder {
 public:
  StripBuilder(const Work& w, SurfaceConnection& out, Evidence& ev)
      : w_(w), edges_(w.ctx.detection.terminal_edges), graph_(w.ctx.graph), out_(out), ev_(ev), guard_(w) {
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      at_[edges_[i].a].push_back(i);
      at_[edges_[i].b].push_back(i);
    }
    for (const auto& [v, list] : at_) out.non_manifold_nodes += list.size() > 2;
    make_groups();
  }

  /// Makes the strip and the fans; returns the filler triangles (raw work values).
  std::vector<Tri> run() {
    choose_apexes();
    for (const auto& [v, list] : at_) fan_at(v);
    for (const auto& [v, list] : at_)
      if (failed_.count(v)) repair(v);
    for (const auto& [v, ends] : failed_) {
      ev_.add("no path along the tool surface from {} to {} whose fan at {} is free of crossings", w_.name(ends.first),
              w_.name(ends.second), w_.name(w_.of_target(v)));
      ev_.blame(w_, w_.of_target(v));
    }
    for (std::size_t i = 0; i < edges_.size(); ++i)
      if (!strip_ok_[i]) {
        ev_.blame(w_, w_.of_target(edges_[i].a));
        ev_.blame(w_, w_.of_target(edges_[i].b));
      }
    std::vector<Tri> tris;
    for (std::size_t h : strip_handle_) tris.push_back(guard_.triangle(h));
    out_.strip_triangles = tris.size();
    for (const auto& [v, handles] : fan_handles_)
      for (std::size_t h : handles) tris.push_back(guard_.triangle(h));
    out_.path_triangles = tris.size() - out_.strip_triangles;
    std::set<Tri> seen;
    for (const Tri& t : tris) {
      Tri key = t;
      std::sort(key.begin(), key.end());
      if (seen.insert(key).second)
        made_.push_back(t);
      else
        ++out_.duplicates_merged;
    }
    return std::move(made_);
  }

 private:
  struct Group {
    std::vector<std::size_t> edges;
    geo::Point3 reference;  // the apex is the tool node closest to it
    std::vector<index_t> nodes;  // terminal nodes of its edges, ascending
    index_t apex = invalid_index;
  };

  [[nodiscard]] Tri strip(std::size_t i, index_t t) const { return {w_.of_target(edges_[i].b), w_.of_target(edges_[i].a), t}; }
  [[nodiscard]] bool non_manifold(index_t v) const { return at_.at(v).size() > 2; }
  [[nodiscard]] index_t apex_of(std::size_t i) const { return groups_[group_of_[i]].apex; }

  void make_groups() {
    group_of_.assign(edges_.size(), 0);
    std::map<index_t, std::size_t> anchor;  // non-manifold node -> its group
    for (std::size_t i = 0; i < edges_.size(); ++i) {
      const TerminalEdge& e = edges_[i];
      const bool na = non_manifold(e.a), nb = non_manifold(e.b);
      std::size_t g;
      if (na || nb) {
        const index_t v = na && nb ? std::min(e.a, e.b) : na ? e.a : e.b;
        auto [it, fresh] = anchor.try_emplace(v, groups_.size());
        if (fresh) groups_.push_back({{}, w_.target.points[v], {}, invalid_index});
        g = it->second;
      } else {
        g = groups_.size();
        groups_.push_back({{}, geo::midpoint(w_.target.points[e.a], w_.target.points[e.b]), {}, invalid_index});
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

  // Apex candidates of a group, nearest first. For a single edge, the tool nodes strictly on
  // the front side of its kept cell (exact orientation against the cell's first three nodes)
  // come first: with every strip apex on one side of a consistently oriented target, the fans
  // between neighbouring apexes need not cross the target (where a fan crosses it, the
  // crossing runs from the terminal node to the tool and can cut kept cells of a fine target).
  [[nodiscard]] std::vector<index_t> candidates(const Group& g) const {
    std::vector<index_t> c = graph_.closest_nodes(g.reference, kApexCandidates);
    if (g.edges.size() != 1) return c;
    const auto n = w_.target.cell(edges_[g.edges[0]].kept_cell.value);
    if (n.size() < 3) return c;
    const geo::Point3 &p0 = w_.target.points[n[0]], &p1 = w_.target.points[n[1]], &p2 = w_.target.points[n[2]];
    std::stable_partition(c.begin(), c.end(), [&](index_t t) { return geo::orient3d(p0, p1, p2, w_.point(t)) > 0; });
    return c;
  }

  // Group gi keeps its first edge; every other edge gets a group of its own (reference: the
  // edge centre, as for a manifold edge). The node it was anchored at loses its hub.
  void split(std::size_t gi) {
    const std::vector<std::size_t> edges = groups_[gi].edges;
    for (auto it = hub_.begin(); it != hub_.end();) it = it->second == gi ? hub_.erase(it) : std::next(it);
    auto single = [&](std::size_t i) {
      const TerminalEdge& e = edges_[i];
      return Group{{i}, geo::midpoint(w_.target.points[e.a], w_.target.points[e.b]),
                   {std::min(e.a, e.b), std::max(e.a, e.b)}, invalid_index};
    };
    groups_[gi] = single(edges[0]);
    for (std::size_t k = 1; k < edges.size(); ++k) {
      group_of_[edges[k]] = groups_.size();
      groups_.push_back(single(edges[k]));
    }
    ++out_.groups_split;
  }

  [[nodiscard]] bool strips_valid(const Group& g, index_t t) const {
    return std::all_of(g.edges.begin(), g.edges.end(), [&](std::size_t i) { return guard_.valid(strip(i, t)); });
  }
  void set_apex(Group& g, index_t t) {
    g.apex = t;
    for (std::size_t i : g.edges) strip_handle_[i] = guard_.accept(strip(i, t));
  }

  // The apex of each group: the paper's closest tool node, unless a strip triangle it makes is
  // invalid; then the next closest node that makes valid ones (counted in apex_not_closest).
  // Non-manifold groups first, as their apex is shared by the most triangles.
  void choose_apexes() {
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
      const index_t closest = graph_.closest_node(groups_[gi].reference);
      index_t apex = closest;
      bool found = false;
      for (index_t t : candidates(groups_[gi]))
        if (strips_valid(groups_[gi], t)) {
          apex = t;
          found = true;
          if (t != closest) out_.apex_not_closest += groups_[gi].edges.size();
          break;
        }
      if (!found && groups_[gi].edges.size() == 1) strip_ok_[groups_[gi].edges[0]] = 0;
      if (!found && groups_[gi].edges.size() > 1) {
        // No tool node makes valid strip triangles for every edge anchored at this
        // non-manifold node (its sheets see different parts of the tool): each edge gets its
        // own apex, and the fans at the node join them.
        const std::size_t first_new = groups_.size();
        split(gi);
        std::vector<std::size_t> fresh;
        for (std::size_t g = first_new; g < groups_.size(); ++g) fresh.push_back(g);
        order.insert(order.begin() + static_cast<std::ptrdiff_t>(k) + 1, fresh.begin(), fresh.end());
        --k;  // redo this group, now its first edge alone (wraps to 0 and back for k = 0)
        continue;
      }
      set_apex(groups_[gi], apex);
    }
  }

  // The fan at terminal node v from tool node `from` to `to`: the shortest tool path whose
  // every triangle (v, path edge) is valid. An edge whose triangle is invalid is not walked; a
  // path whose own triangles meet each other is recomputed with the clashing edge forbidden.
  bool fan(index_t v, index_t from, index_t to, std::vector<std::size_t>& made) {
    // First along tool nodes not behind v's kept cell (a fan that stays on the apexes' side
    // does not cross the target), then along any.
    const auto n = w_.target.cell(edges_[at_.at(v)[0]].kept_cell.value);
    if (at_.at(v).size() == 2 && n.size() >= 3) {
      const geo::Point3 &p0 = w_.target.points[n[0]], &p1 = w_.target.points[n[1]], &p2 = w_.target.points[n[2]];
      if (fan_along(v, from, to, made, [&](index_t t) { return geo::orient3d(p0, p1, p2, w_.point(t)) >= 0; }))
        return true;
    }
    return fan_along(v, from, to, made, [](index_t) { return true; });
  }

  template <class NodeOk>
  bool fan_along(index_t v, index_t from, index_t to, std::vector<std::size_t>& made, NodeOk&& node_ok) {
    const index_t apex = w_.of_target(v);
    std::set<std::pair<index_t, index_t>> forbidden;
    for (int attempt = 0; attempt <= kFanRetries; ++attempt) {
      const std::vector<index_t> path = graph_.shortest_path(from, to, [&](index_t p, index_t q) {
        return node_ok(q) && !forbidden.count(std::minmax(p, q)) && guard_.valid({apex, p, q});
      });
      if (path.empty()) return false;
      std::vector<geo::IdSimplex> mine;
      std::size_t clash = path.size();
      for (std::size_t s = 0; s + 1 < path.size() && clash == path.size(); ++s) {
        const geo::IdSimplex t = w_.simplex(3, {apex, path[s], path[s + 1]});
        for (const geo::IdSimplex& o : mine)
          if (geo::improper_intersection(t, o)) clash = s;
        mine.push_back(t);
      }
      if (clash != path.size()) {
        forbidden.insert(std::minmax(path[clash], path[clash + 1]));
        continue;
      }
      for (const geo::IdSimplex& t : mine) made.push_back(guard_.accept(t.ids));
      return true;
    }
    return false;
  }

  // (Re)builds the fans at v from the current apexes of its terminal edges.
  bool fan_at(index_t v) {
    for (std::size_t h : fan_handles_[v]) guard_.set_active(h, false);
    std::vector<std::size_t>& made = fan_handles_[v];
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
      const index_t c = hub != hub_.end() ? groups_[hub->second].apex : graph_.closest_node(w_.target.points[v]);
      for (index_t t : distinct)
        if (t != c) one(t, c);
    }
    return ok;
  }

  // Moves the apex of one group meeting v so that the fans at all the group's nodes succeed;
  // restores everything if no candidate does. (Moving two groups' apexes together, 8 x 8
  // candidates, fixed none of the remaining failures of 1000 random crossing-plane cases and
  // 84 coarse real-surface planes, so it is not done.)
  void repair(index_t v) {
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
  bool move_apex(std::size_t gi) {
    Group& g = groups_[gi];
    std::map<index_t, std::vector<std::size_t>> old_fans;
    for (index_t u : g.nodes) old_fans[u] = fan_handles_[u];
    std::vector<std::size_t> old_strips;
    for (std::size_t i : g.edges) old_strips.push_back(strip_handle_[i]);
    const index_t old_apex = g.apex;
    const auto old_failed = failed_;
    auto set_old = [&](bool on) {
      for (std::size_t h : old_strips) guard_.set_active(h, on);
      for (const auto& [u, hs] : old_fans)
        for (std::size_t h : hs) guard_.set_active(h, on);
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
          for (std::size_t h : fan_handles_[u]) guard_.set_active(h, false);
      }
      g.apex = old_apex;
      for (std::size_t k = 0; k < g.edges.size(); ++k) strip_handle_[g.edges[k]] = old_strips[k];
      for (const auto& [u, hs] : old_fans) fan_handles_[u] = hs;
      failed_ = old_failed;
      set_old(true);
    }
    return false;
  }

  const Work& w_;
  const std::vector<TerminalEdge>& edges_;
  const ToolGraph& graph_;
  SurfaceConnection& out_;
  Evidence& ev_;
  FillerGuard guard_;
  std::vector<Tri> made_;
  std::map<index_t, std::vector<std::size_t>> at_;  // terminal node -> its terminal edges
  std::vector<Group> groups_;
  std::vector<std::size_t> group_of_;            // terminal edge -> its apex group
  std::map<index_t, std::size_t> hub_;           // non-manifold node -> the group anchored there
  std::vector<std::size_t> strip_handle_;        // terminal edge -> its strip triangle's handle
  std::vector<char> strip_ok_;                   // terminal edge -> 0 if no candidate apex was valid
  std::map<index_t, std::vector<std::size_t>> fan_handles_;
  std::map<index_t, std::pair<index_t, index_t>> failed_;  // node -> the fan ends that found no path
};

void check_degenerate(const Work& w, const std::vector<Tri>& made, Evidence& ev) {
  for (const Tri& t : made)
    if (t[0] == t[1] || t[1] == t[2] || t[0] == t[2] ||
        geo::collinear(w.point(t[0]), w.point(t[1]), w.point(t[2]))) {
      ev.add("degenerate filler triangle (collinear corners) {}", w.tri(t));
      ev.blame(w, t);
    }
}

// Every filler edge is shared by two faces (filler or kept target cells), or is a tool edge,
// or is the side edge from a terminal node on the target's own boundary to the tool.
void check_watertight(const Work& w, const std::vector<Tri>& made, Evidence& ev) {
  const InsertionContext& ctx = w.ctx;
  const Detection& det = ctx.detection;
  std::map<std::pair<index_t, index_t>, int> uses;
  for (const Tri& t : made)
    for (int i = 0; i < 3; ++i) ++uses[std::minmax(t[i], t[(i + 1) % 3])];
  // Kept 2D target cells that have a filler edge between two target nodes as a side.
  std::vector<CellId> around;
  for (auto& [e, n] : uses) {
    if (w.is_tool(e.first) || w.is_tool(e.second)) continue;
    const index_t a = w.target_id(e.first), b = w.target_id(e.second);
    ctx.target_mesh.cells_around_node(NodeId(a), around);
    for (CellId c : around) {
      const TargetCell tc(ctx.target_mesh.input_cell(c));
      if (det.removed(tc) || dimension(ctx.target_mesh.type(c)) != 2) continue;
      const auto nodes = ctx.target.cell(tc.value);
      for (std::size_t i = 0; i < nodes.size(); ++i)
        n += std::minmax(nodes[i], nodes[(i + 1) % nodes.size()]) == std::minmax(a, b);
    }
  }
  std::map<index_t, int> terminal_degree;
  for (const TerminalEdge& e : det.terminal_edges) {
    ++terminal_degree[e.a];
    ++terminal_degree[e.b];
  }
  for (const auto& [e, n] : uses) {
    if (n >= 2) continue;
    const auto [a, b] = e;  // a < b: a tool node comes first
    if (w.is_tool(a) && w.is_tool(b) && ctx.graph.is_edge(a, b)) continue;
    if (w.is_tool(a) && !w.is_tool(b)) {
      const index_t v = w.target_id(b);
      if (ctx.on_target_boundary[v] && terminal_degree[v] == 1) continue;
    }
    ev.add("open filler edge (one face) off the target boundary and the tool: {} - {}", w.name(a), w.name(b));
    ev.blame(w, a);
    ev.blame(w, b);
  }
}

// No filler triangle intersects a tool triangle, a kept target cell or another filler
// triangle anywhere else than in their shared nodes. Only the structures near each filler are
// visited: the fillers' own box tree and the context's trees of the tool and the target.
void check_overlaps(const Work& w, const std::vector<Tri>& made, Evidence& ev) {
  const InsertionContext& ctx = w.ctx;
  std::vector<geo::IdSimplex> fillers;
  std::vector<geo::Box3> boxes;
  for (const Tri& t : made) {
    fillers.push_back(w.simplex(3, t));
    boxes.push_back(box_of(fillers.back()));
  }
  const geo::BoxTree tree(boxes);
  std::vector<index_t> near;
  const char* kinds[] = {"filler triangle", "tool triangle", "kept target cell"};
  for (std::size_t i = 0; i < fillers.size(); ++i) {
    const geo::IdSimplex& f = fillers[i];
    if (geo::collinear(f.p[0], f.p[1], f.p[2])) continue;  // reported already
    auto report = [&](int kind, index_t source, const geo::IdSimplex& o) {
      if (o.size == 3 && geo::collinear(o.p[0], o.p[1], o.p[2])) return;  // degenerate: reported or input
      if (!geo::improper_intersection(f, o)) return;
      ev.add("filler triangle {} {} intersects {} {} {} beyond their shared nodes", i, w.tri(made[i]),
             kinds[kind], source, o.size == 3 ? w.tri(o.ids) : w.name(o.ids[0]) + " - " + w.name(o.ids[1]));
      ev.blame(w, made[i]);
      if (kind != 1) ev.blame(w, std::span<const index_t>(o.ids.data(), static_cast<std::size_t>(o.size)));
    };
    tree.overlapping(boxes[i], near);  // each filler pair once, the later one from the earlier
    for (index_t j : near)
      if (j > i) report(0, j, fillers[j]);
    ctx.tool_tree.overlapping(boxes[i], near);
    for (index_t j : near) report(1, j, w.simplex(3, ctx.surface.triangles[j]));
    ctx.target_tree.overlapping(boxes[i], near);
    for (index_t j : near) {
      const TargetSimplex& k = ctx.target_simplices[j];
      if (!ctx.detection.removed(k.cell)) report(2, k.cell.value, k.simplex);
    }
  }
}

}  // namespace

SurfaceConnection connect_surface(const InsertionContext& ctx) {
  SurfaceConnection out;
  const Work w{ctx, ctx.target};
  Evidence ev(out.failures);
  const std::vector<Tri> made = StripBuilder(w, out, ev).run();
  check_degenerate(w, made, ev);
  check_watertight(w, made, ev);
  check_overlaps(w, made, ev);
  ev.close();
  out.triangles.reserve(made.size());
  for (const Tri& t : made)
    out.triangles.push_back({ctx.work.from_raw(t[0]), ctx.work.from_raw(t[1]), ctx.work.from_raw(t[2])});
  out.stuck_nodes = ev.stuck();
  return out;
}

}  // namespace nhmd::insert
