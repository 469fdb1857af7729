// Steps 2 and 3 of the volume front (front.hpp, paper 3.3). Step 2: per S'' face, its pocket:
// the face (reversed, outward from the pocket), the side faces of its edges, and the S'''
// faces its walk m(p) .. m(q) .. encloses (the region on the inner side of the walk, found by
// a flood fill that crosses no walk edge; a walk edge used both ways encloses nothing). A
// closed 2-manifold pocket is one cell when its faces form one (pocket_cells.hpp), else a
// star from an added point of its kernel (kernel.hpp). Step 3: what is still unfilled,
// bounded by S''' faces no pocket took and faces made before, filled the same way.
// Beyond the paper (off with paper_only): the star from a node of the pocket or from other
// points than the kernel's (remedy_point); where a pocket fails, its side quads split into
// triangles and the pockets next to them filled again (remedy_side, a few rounds); a pocket no
// star fills, cell by cell by a local front (front_fill.cpp, remedy_split); failed pockets
// filled as one with the faces across their failed edges, or with all their neighbours
// (remedy_merge).
#include <algorithm>
#include <deque>

#include <fmt/format.h>

#include "insert/front_internal.hpp"
#include "insert/kernel.hpp"
#include "insert/pocket_cells.hpp"

namespace nhmd::insert {

namespace detail {

std::string FrontBuilder::describe(const FrontFace& f) const {
  std::string s;
  for (int i = 0; i < f.size; ++i) s += (i ? ", " : "") + ctx_.name(f.nodes[i]);
  return s;
}

void FrontBuilder::fail(const FrontFace& where, const std::vector<FrontFace>& pocket, const std::string& why,
                        bool whole_pocket) {
  out_.failures.push_back(fmt::format("pocket over the face ({}): {}", describe(where), why));
  out_.failed_pockets.push_back({pocket, why});
  const auto blame = [&](const FrontFace& f) {
    for (int i = 0; i < f.size; ++i)
      if (ctx_.work.is_target(f.nodes[i])) out_.stuck_nodes.push_back(ctx_.work.target_id(f.nodes[i]));
  };
  blame(where);
  if (whole_pocket)
    for (const FrontFace& f : pocket) blame(f);
}

bool FrontBuilder::accept_all(const std::vector<FillerCell>& cells) {
  std::vector<FillerGuard::Handle> made;
  for (const FillerCell& c : cells) {
    const std::span<const WorkNode> n(c.nodes.data(), static_cast<std::size_t>(num_nodes(c.type)));
    if (!guard_.valid(c.type, n)) {
      for (FillerGuard::Handle h : made) guard_.set_active(h, false);
      return false;
    }
    made.push_back(guard_.accept(c.type, n));
  }
  cells_.insert(cells_.end(), made.begin(), made.end());
  return true;
}

FrontBuilder::Filled FrontBuilder::fill(const std::vector<FrontFace>& pocket, std::string& why) {
  if (const auto cell = primitive_cell(pocket)) {
    if (accept_all({*cell})) return Filled::cell;
  }
  // The star: candidate points, the kernel's centre first.
  std::vector<std::array<geo::Point3, 3>> tris;
  geo::Point3 centroid{0, 0, 0};
  std::size_t count = 0;
  for (const FrontFace& f : pocket) {
    for (int i = 0; i < f.size; ++i) centroid = geo::add(centroid, ctx_.point(f.nodes[i]));
    count += f.size;
    const auto p = [&](int i) { return ctx_.point(f.nodes[i]); };
    tris.push_back({p(0), p(1), p(2)});
    if (f.size == 4) {  // both triangulations: the kernel of a pyramid's base must see both
      tris.push_back({p(0), p(2), p(3)});
      tris.push_back({p(1), p(2), p(3)});
      tris.push_back({p(1), p(3), p(0)});
    }
  }
  centroid = geo::scale(centroid, 1.0 / static_cast<double>(count));
  const KernelPoint k = kernel_point(tris);
  std::vector<geo::Point3> candidates = {k.point};
  if (!paper_only_) {
    candidates.push_back(centroid);
    candidates.push_back(geo::midpoint(k.point, centroid));
    for (const double t : {0.25, 0.75}) candidates.push_back(geo::add(geo::scale(k.point, 1 - t), geo::scale(centroid, t)));
  }
  for (std::size_t i = 0; i < candidates.size(); ++i) {
    if (i == 1) {
      // Beyond the paper (a remedy_point): the star from a node of the pocket, no point added.
      std::vector<WorkNode> nodes;
      for (const FrontFace& f : pocket) nodes.insert(nodes.end(), f.nodes.begin(), f.nodes.begin() + f.size);
      std::sort(nodes.begin(), nodes.end());
      nodes.erase(std::unique(nodes.begin(), nodes.end()), nodes.end());
      for (WorkNode v : nodes) {
        const auto cells = node_star_cells(pocket, v);
        if (!cells.empty() && accept_all(cells)) return Filled::node_star;
      }
    }
    ctx_.added_points.push_back(candidates[i]);
    const WorkNode apex = ctx_.work.added(static_cast<index_t>(ctx_.added_points.size() - 1));
    if (accept_all(star_cells(pocket, apex))) return i == 0 ? Filled::star : Filled::other_point;
    ctx_.added_points.pop_back();
  }
  if (split_ && fill_by_front(pocket)) return Filled::split;
  why = fmt::format("no valid cell, no valid star from {} point(s) (kernel depth {:.3g}){}", candidates.size(),
                    k.depth, split_ ? ", and the local front stalls" : "");
  return Filled::no;
}

void FrontBuilder::count(Filled how) {
  (how == Filled::cell ? out_.pockets_primitive : out_.pockets_star) += 1;
  out_.remedy_point += how == Filled::node_star || how == Filled::other_point;
  out_.remedy_split += how == Filled::split;
}

bool FrontBuilder::split_side_quad(SideFaces& s) {
  const FillerGuard::Handle quad = s.handles.at(0);
  guard_.set_active(quad, false);
  for (std::size_t k = 0; k < 2; ++k)
    if (try_sides(s, fan(s.p, s.q, s.path, k))) {
      ++out_.remedy_side;
      --out_.side_quads;
      out_.side_triangles += 2;
      return true;
    }
  guard_.set_active(quad, true);
  return false;
}

bool FrontBuilder::fill_s2_pocket(const std::vector<std::size_t>& group) {
  Pocket& st = pockets_[group.front()];
  st = Pocket{};
  std::vector<FrontFace>& pocket = st.faces;
  // An edge two faces of the group share is inside the pocket: no side faces, no walk.
  std::map<std::pair<WorkNode, WorkNode>, int> uses;
  for (const std::size_t index : group) {
    const FrontFace& F = s2_[index];
    pocket.push_back(reversed(F));
    for (int i = 0; i < F.size; ++i) ++uses[std::minmax(F.nodes[i], F.nodes[(i + 1) % F.size])];
  }
  std::map<std::pair<index_t, index_t>, int> walk;  // directed S''' edges, opposite pairs cancelled
  bool sides_ok = true;
  for (const std::size_t index : group) {
    const FrontFace& F = s2_[index];
    for (int i = 0; i < F.size; ++i) {
      const WorkNode p = F.nodes[i], q = F.nodes[(i + 1) % F.size];
      if (uses.at(std::minmax(p, q)) == 2) continue;
      sides_ok = sides_ok && sides_.at(std::minmax(p, q)).ok;
      auto [faces, path] = side(p, q);
      pocket.insert(pocket.end(), faces.begin(), faces.end());
      for (std::size_t j = 0; j + 1 < path.size(); ++j) {
        auto back = walk.find({path[j + 1], path[j]});
        if (back != walk.end() && back->second > 0) {
          if (--back->second == 0) walk.erase(back);
        } else {
          ++walk[{path[j], path[j + 1]}];
        }
      }
    }
  }
  if (!sides_ok) {
    st.why = "a side face of its edges crosses a kept cell, the tool or another filler";
    return false;
  }
  // The enclosed S''' faces: across each walk edge a -> b, the face with b -> a, and what a
  // flood fill reaches from there without crossing a walk edge.
  std::set<std::size_t> in_region;
  std::deque<std::size_t> todo;
  std::string why;
  for (const auto& [e, n] : walk) {
    if (n != 1) why = "its walk on S''' runs along one edge twice";
    auto it = s3s_.face_of_edge.find({e.second, e.first});
    if (it == s3s_.face_of_edge.end()) {
      why = "its walk on S''' runs along a border of S'''";
      continue;
    }
    if (in_region.insert(it->second).second) todo.push_back(it->second);
  }
  auto walk_edge = [&](index_t a, index_t b) { return walk.count({a, b}) || walk.count({b, a}); };
  std::vector<std::size_t> region;
  while (why.empty() && !todo.empty()) {
    const std::size_t k = todo.front();
    todo.pop_front();
    region.push_back(k);
    if (s3_claimed_[k]) why = "an S''' face it encloses is in another pocket";
    const FrontFace& f = s3_[k];
    for (int i = 0; i < f.size; ++i) {
      const index_t a = s3s_.local.at(f.nodes[i]), b = s3s_.local.at(f.nodes[(i + 1) % f.size]);
      if (walk.count({a, b})) why = "its walk on S''' does not bound a region on its inner side";
      if (walk_edge(a, b)) continue;
      auto it = s3s_.face_of_edge.find({b, a});
      if (it != s3s_.face_of_edge.end() && in_region.insert(it->second).second) todo.push_back(it->second);
    }
  }
  std::sort(region.begin(), region.end());
  for (std::size_t k : region) pocket.push_back(reversed(s3_[k]));
  cancel_opposite(pocket);
  if (why.empty()) why = closed_manifold(pocket);
  if (!why.empty()) {
    st.why = why.rfind("edge", 0) == 0 ? "not closed: " + why : why;
    return false;
  }
  const std::size_t before = cells_.size();
  const Filled how = fill(pocket, st.why);
  if (how == Filled::no) return false;
  st.how = how;
  st.cells.assign(cells_.begin() + static_cast<std::ptrdiff_t>(before), cells_.end());
  st.region = region;
  for (std::size_t k : region) s3_claimed_[k] = 1;
  if (group.size() > 1) {
    st.group = group;
    for (std::size_t j = 1; j < group.size(); ++j) {
      pockets_[group[j]] = Pocket{};
      pockets_[group[j]].how = how;
      pockets_[group[j]].lead = group.front();
    }
  }
  return true;
}

void FrontBuilder::withdraw(std::size_t index) {
  Pocket& st = pockets_[index];
  for (FillerGuard::Handle h : st.cells) guard_.set_active(h, false);
  for (std::size_t k : st.region) s3_claimed_[k] = 0;
  st = Pocket{};
}

// Beyond the paper (remedy_merge). A pocket fails where a side face of one of its edges crosses
// something (a kept cell, the tool, another side face: the S'' edge is too far from, or
// sideways to, its S''' path) or where no cell fills it. The faces on both sides of a failed
// edge are then one pocket without that edge's side faces: the union's walk on S''' is the walk
// of its outer edges, and the union is filled as any pocket (one cell, a star, the local
// front). Where that fails too, the group takes its neighbours across every edge (their pockets
// withdrawn; put back where the larger one fails as well), once.
void FrontBuilder::merge_failed_pockets(
    const std::map<std::pair<WorkNode, WorkNode>, std::vector<std::size_t>>& faces_at) {
  const std::size_t n = s2_.size();
  std::vector<std::size_t> parent(n);
  for (std::size_t i = 0; i < n; ++i) parent[i] = i;
  const auto find = [&](std::size_t i) {
    while (parent[i] != i) i = parent[i] = parent[parent[i]];
    return i;
  };
  for (const auto& [key, faces] : faces_at) {
    if (faces.size() != 2 || sides_.at(key).ok) continue;
    const std::size_t a = find(faces[0]), b = find(faces[1]);
    if (pockets_[faces[0]].how == Filled::no && pockets_[faces[1]].how == Filled::no && a != b)
      parent[std::max(a, b)] = std::min(a, b);
  }
  std::map<std::size_t, std::vector<std::size_t>> groups;  // by smallest face: deterministic
  for (std::size_t i = 0; i < n; ++i)
    if (pockets_[i].how == Filled::no) groups[find(i)].push_back(i);
  const auto attempt = [&](const std::vector<std::size_t>& group) {
    std::vector<Pocket> saved;
    for (std::size_t j : group) saved.push_back(pockets_[j]);
    if (fill_s2_pocket(group)) {
      ++out_.remedy_merge;
      return true;
    }
    for (std::size_t k = 0; k < group.size(); ++k) pockets_[group[k]] = saved[k];
    return false;
  };
  for (auto& [root, whole] : groups) {
    std::vector<std::size_t> group;  // less the faces a larger group took
    for (std::size_t j : whole)
      if (pockets_[j].how == Filled::no) group.push_back(j);
    if (group.empty()) continue;
    if (group.size() > 1 && attempt(group)) continue;
    // The group and its neighbours across every edge (filled ones withdrawn first).
    std::set<std::size_t> grown(group.begin(), group.end());
    for (std::size_t i : group)
      for (int k = 0; k < s2_[i].size; ++k)
        for (std::size_t j : faces_at.at(std::minmax(s2_[i].nodes[k], s2_[i].nodes[(k + 1) % s2_[i].size])))
          grown.insert(j);
    if (grown.size() == group.size()) continue;
    std::vector<std::size_t> leads;  // the filled pockets in the way, by their leads
    bool movable = true;
    for (std::size_t j : grown) {
      const Pocket& pj = pockets_[j];
      if (pj.how == Filled::no) continue;
      const std::size_t lead = pj.lead == static_cast<std::size_t>(-1) ? j : pj.lead;
      if (!pockets_[lead].group.empty()) movable = false;  // a merged pocket stays as it is
      leads.push_back(lead);
    }
    if (!movable) continue;
    std::sort(leads.begin(), leads.end());
    leads.erase(std::unique(leads.begin(), leads.end()), leads.end());
    std::vector<Pocket> kept;
    for (std::size_t j : leads) {
      kept.push_back(pockets_[j]);
      withdraw(j);
    }
    const std::vector<std::size_t> all(grown.begin(), grown.end());
    if (attempt(all)) continue;
    for (std::size_t k = 0; k < leads.size(); ++k) {  // put the neighbours back
      pockets_[leads[k]] = kept[k];
      for (FillerGuard::Handle h : kept[k].cells) guard_.set_active(h, true);
      for (std::size_t r : kept[k].region) s3_claimed_[r] = 1;
    }
  }
}

void FrontBuilder::fill_s2_pockets() {
  pockets_.assign(s2_.size(), Pocket{});
  std::map<std::pair<WorkNode, WorkNode>, std::vector<std::size_t>> faces_at;  // S'' edge -> its faces
  for (std::size_t i = 0; i < s2_.size(); ++i)
    for (int k = 0; k < s2_[i].size; ++k)
      faces_at[std::minmax(s2_[i].nodes[k], s2_[i].nodes[(k + 1) % s2_[i].size])].push_back(i);
  for (std::size_t i = 0; i < s2_.size(); ++i) (void)fill_s2_pocket({i});
  // Beyond the paper (remedy_side): a pocket that could not be filled has its side quads split
  // into two triangles (an inner face need not be a quad), the pockets on their other side
  // are withdrawn, and all of them are filled again; a few rounds.
  for (int round = 0; !paper_only_ && round < 3; ++round) {
    std::set<std::size_t> again;
    for (std::size_t i = 0; i < s2_.size(); ++i) {
      if (pockets_[i].how != Filled::no) continue;
      const FrontFace& F = s2_[i];
      for (int k = 0; k < F.size; ++k) {
        const auto key = std::minmax(F.nodes[k], F.nodes[(k + 1) % F.size]);
        SideFaces& s = sides_.at(key);
        if (!s.ok || s.faces.size() != 1 || s.faces[0].size != 4 || !split_side_quad(s)) continue;
        for (std::size_t j : faces_at.at(key)) again.insert(j);
      }
    }
    if (again.empty()) break;
    for (std::size_t j : again)
      if (pockets_[j].how != Filled::no) withdraw(j);
    for (std::size_t j : again) (void)fill_s2_pocket({j});
  }
  if (merge_ && split_) merge_failed_pockets(faces_at);  // with the local front: once "move less" is done
  for (std::size_t i = 0; i < s2_.size(); ++i) {
    const Pocket& st = pockets_[i];
    if (st.how == Filled::no) {
      fail(s2_[i], st.faces, st.why);
      continue;
    }
    if (st.lead == static_cast<std::size_t>(-1)) count(st.how);
  }
}

void FrontBuilder::fill_s3_pockets() {
  // What bounds the unfilled rest: every face of the cells made, the S'' faces and the S'''
  // faces, as oriented faces (into the gap for S'' and S'''); a face whose node set appears
  // once is unmatched. The void lies on its other side (reversed: outward from the void).
  std::map<std::array<WorkNode, 4>, std::vector<FrontFace>> by_key;
  std::set<std::array<WorkNode, 4>> s2_keys;
  for (const FrontFace& f : s2_) {
    by_key[face_key(f)].push_back(f);
    s2_keys.insert(face_key(f));
  }
  for (const FrontFace& f : s3_) by_key[face_key(f)].push_back(f);
  for (FillerGuard::Handle h : cells_) {
    if (!guard_.active(h)) continue;
    const CellDescriptor& d = descriptor(guard_.type(h));
    const auto n = guard_.nodes(h);
    for (int f = 0; f < d.num_faces; ++f) {
      FrontFace ff;
      ff.size = d.faces[f].size;
      for (int i = 0; i < ff.size; ++i) ff.nodes[i] = n[d.faces[f].nodes[i]];
      by_key[face_key(ff)].push_back(ff);
    }
  }
  std::vector<FrontFace> open;
  for (const auto& [key, faces] : by_key)
    if (faces.size() == 1 && !s2_keys.count(key)) open.push_back(reversed(faces[0]));
  // Components by shared edges.
  std::map<std::pair<WorkNode, WorkNode>, std::vector<std::size_t>> at_edge;
  for (std::size_t k = 0; k < open.size(); ++k)
    for (int i = 0; i < open[k].size; ++i)
      at_edge[std::minmax(open[k].nodes[i], open[k].nodes[(i + 1) % open[k].size])].push_back(k);
  std::vector<char> seen(open.size(), 0);
  std::set<std::array<WorkNode, 4>> s3_keys;
  for (const FrontFace& f : s3_) s3_keys.insert(face_key(f));
  for (std::size_t start = 0; start < open.size(); ++start) {
    if (seen[start]) continue;
    std::vector<FrontFace> pocket;
    std::deque<std::size_t> todo = {start};
    seen[start] = 1;
    bool touches_failed = false;
    while (!todo.empty()) {
      const std::size_t k = todo.front();
      todo.pop_front();
      pocket.push_back(open[k]);
      for (int i = 0; i < open[k].size; ++i)
        for (std::size_t j : at_edge[std::minmax(open[k].nodes[i], open[k].nodes[(i + 1) % open[k].size])])
          if (!seen[j]) {
            seen[j] = 1;
            todo.push_back(j);
          }
    }
    FrontFace where = pocket.front();
    for (const FrontFace& f : pocket)
      if (s3_keys.count(face_key(f))) where = f;
    // A void next to a pocket of step 2 that failed is that pocket's (reported there).
    for (const FailedPocket& fp : out_.failed_pockets)
      for (const FrontFace& f : fp.faces)
        for (const FrontFace& g : pocket) touches_failed = touches_failed || face_key(f) == face_key(g);
    if (touches_failed) continue;
    cancel_opposite(pocket);
    std::string why = closed_manifold(pocket);
    Filled how = Filled::no;
    if (why.empty()) how = fill(pocket, why);
    if (how == Filled::no) {
      fail(where, pocket, "(a pocket over S''' faces) " + why, true);
      continue;
    }
    ++out_.pockets_s3;
    out_.remedy_point += how == Filled::node_star || how == Filled::other_point;
    out_.remedy_split += how == Filled::split;
  }
}

// Points of withdrawn stars are dropped and the others renumbered in the order the cells use
// them, so that every added point is a node of a cell.
void FrontBuilder::compact_added_points() {
  std::map<index_t, index_t> renumber;
  std::vector<geo::Point3> kept;
  for (FillerCell& c : out_.cells)
    for (int i = 0; i < num_nodes(c.type); ++i) {
      if (!ctx_.work.is_added(c.nodes[i])) continue;
      const index_t old = ctx_.work.added_id(c.nodes[i]);
      auto [it, fresh] = renumber.emplace(old, static_cast<index_t>(kept.size()));
      if (fresh) kept.push_back(ctx_.added_points[old]);
      c.nodes[i] = ctx_.work.added(it->second);
    }
  ctx_.added_points = std::move(kept);
}

void FrontBuilder::run() {
  map_nodes();
  make_sides();
  fill_s2_pockets();
  fill_s3_pockets();
  for (FillerGuard::Handle h : cells_)
    if (guard_.active(h)) {
      FillerCell c;
      c.type = guard_.type(h);
      const auto n = guard_.nodes(h);
      std::copy(n.begin(), n.end(), c.nodes.begin());
      out_.cells.push_back(c);
    }
  compact_added_points();
  std::sort(out_.stuck_nodes.begin(), out_.stuck_nodes.end());
  out_.stuck_nodes.erase(std::unique(out_.stuck_nodes.begin(), out_.stuck_nodes.end()), out_.stuck_nodes.end());
}

}  // namespace detail

VolumeConnection connect_volume(InsertionContext& ctx, const std::vector<FrontFace>& s2,
                                const std::vector<FrontFace>& s3, bool paper_only, bool split_pockets,
                                bool merge_pockets) {
  ctx.added_points.clear();
  VolumeConnection out;
  detail::FrontBuilder(ctx, s2, s3, paper_only, split_pockets, merge_pockets, out).run();
  return out;
}

}  // namespace nhmd::insert
