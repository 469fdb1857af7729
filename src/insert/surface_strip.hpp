// The state of one surface connection (internal to connect_surface.cpp, the paper's strip and
// fans, and surface_repairs.cpp, what goes beyond the paper). Not a public interface.
//
// The strip triangles come in apex groups that share one apex: a terminal edge on its own, or
// all the edges anchored at one non-manifold node (the paper's "closest node of the
// non-manifold node"). Every triangle enters the result through the filler guard; with
// `paper_only` the guard does not steer any choice (the paper's closest nodes and plain
// shortest paths are taken as they come, and the self-check judges the result).
#pragma once
#include <array>
#include <map>
#include <vector>

#include "insert/connect_surface.hpp"
#include "insert/evidence.hpp"
#include "insert/filler_guard.hpp"

namespace nhmd::insert::detail {

using Tri = FillerGuard::Triangle;

// How many next-closest tool nodes are tried as a strip triangle's apex (beyond the paper).
inline constexpr std::size_t kApexCandidates = 24;
// How many times a fan's shortest path is recomputed with the tool edge of a conflicting fan
// triangle forbidden, before the conflict is reported (beyond the paper).
inline constexpr int kFanRetries = 64;

class StripBuilder {
 public:
  StripBuilder(const InsertionContext& ctx, bool paper_only, SurfaceConnection& out, Evidence& ev);
  /// Makes the strip and the fans; returns the filler triangles, duplicates merged.
  std::vector<Tri> run();

 private:
  struct Group {
    std::vector<std::size_t> edges;
    geo::Point3 reference;       // the apex is the tool node closest to it
    std::vector<index_t> nodes;  // terminal nodes of its edges, ascending
    index_t apex = invalid_index;  // a tool node
  };
  struct ApexChoice {
    index_t apex = invalid_index;
    bool split = false;  // no apex serves the whole (non-manifold) group: split it
  };

  // --- the paper (connect_surface.cpp) ---
  void make_groups();
  void choose_apexes();
  bool fan(index_t v, index_t from, index_t to, std::vector<FillerGuard::Handle>& made);
  bool fan_at(index_t v);
  [[nodiscard]] Tri strip(std::size_t i, index_t t) const;
  [[nodiscard]] bool non_manifold(index_t v) const { return at_.at(v).size() > 2; }
  [[nodiscard]] index_t apex_of(std::size_t i) const { return groups_[group_of_[i]].apex; }
  [[nodiscard]] WorkNode target_node(index_t v) const { return ctx_.work.target(v); }
  [[nodiscard]] WorkNode tool_node(index_t t) const { return ctx_.work.tool(t); }
  void set_apex(Group& g, index_t t);

  // --- beyond the paper (surface_repairs.cpp) ---
  [[nodiscard]] std::vector<index_t> candidates(const Group& g) const;
  [[nodiscard]] ApexChoice nearest_valid_apex(std::size_t gi, index_t closest);
  void split(std::size_t gi, std::size_t k, std::vector<std::size_t>& order);
  [[nodiscard]] bool strips_valid(const Group& g, index_t t) const;
  bool guarded_fan(index_t v, index_t from, index_t to, std::vector<FillerGuard::Handle>& made);
  template <class NodeOk>
  bool fan_along(index_t v, index_t from, index_t to, std::vector<FillerGuard::Handle>& made, NodeOk&& node_ok);
  void repair(index_t v);
  bool move_apex(std::size_t gi);

  const InsertionContext& ctx_;
  const bool paper_only_;
  const std::vector<TerminalEdge>& edges_;
  const PolygonSurface& graph_;  // S
  SurfaceConnection& out_;
  Evidence& ev_;
  FillerGuard guard_;
  std::map<index_t, std::vector<std::size_t>> at_;  // terminal node -> its terminal edges
  std::vector<Group> groups_;
  std::vector<std::size_t> group_of_;     // terminal edge -> its apex group
  std::map<index_t, std::size_t> hub_;    // non-manifold node -> the group anchored there
  std::vector<FillerGuard::Handle> strip_handle_;  // terminal edge -> its strip triangle
  std::vector<char> strip_ok_;            // terminal edge -> 0 if no candidate apex was valid
  std::map<index_t, std::vector<FillerGuard::Handle>> fan_handles_;
  std::map<index_t, std::pair<index_t, index_t>> failed_;  // node -> the fan ends (tool nodes) that found no path
};

}  // namespace nhmd::insert::detail
