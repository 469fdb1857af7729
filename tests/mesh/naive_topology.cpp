#include "naive_topology.hpp"

#include <algorithm>
#include <functional>
#include <numeric>

namespace nhmd::testing {

NaiveTopology::NaiveTopology(const MeshArrays& m) {
  // NHMD order: by type, input order within a type.
  for (CellType t : all_cell_types)
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (m.cell_types[c] == t) to_input.push_back(static_cast<index_t>(c));
  from_input.resize(m.num_cells());
  for (std::size_t id = 0; id < to_input.size(); ++id) from_input[to_input[id]] = static_cast<index_t>(id);
  for (index_t in : to_input) {
    types.push_back(m.cell_types[in]);
    auto nodes = m.cell(in);
    cells.emplace_back(nodes.begin(), nodes.end());
    ++num_elements[static_cast<int>(m.cell_types[in])];
  }
  for (std::size_t c = 0; c < cells.size(); ++c)
    for (index_t v : cells[c]) {
      ci.push_back(v);
      entry_cell.push_back(CellId(static_cast<index_t>(c)));
    }
  node_cells.resize(m.num_points());
  for (index_t v = 0; v < m.num_points(); ++v) {
    ck.push_back(static_cast<index_t>(cj.size()));
    for (index_t k = 0; k < ci.size(); ++k)
      if (ci[k] == v) cj.push_back(k);
  }
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const CellId id(static_cast<index_t>(c));
    for (index_t v : cells[c]) {
      auto& nc = node_cells[v];
      if (std::find(nc.begin(), nc.end(), id) == nc.end()) nc.push_back(id);
    }
    const auto& d = descriptor(types[c]);
    for (int e = 0; e < d.num_edges; ++e) {
      const EdgeId eid{id, static_cast<std::uint8_t>(e)};
      edges[edge_key(eid)].push_back(eid);
    }
    if (d.dimension >= 2)
      for (int f = 0; f < d.num_faces; ++f) {
        const FaceId fid{id, static_cast<std::uint8_t>(f)};
        (d.dimension == 3 ? faces3 : faces2)[face_key(fid)].push_back(fid);
      }
  }
}

std::vector<NodeId> NaiveTopology::nodes_around_node(NodeId n) const {
  std::set<index_t> around;
  for (const auto& [key, occurrences] : edges) {
    if (key.first == n.value && key.second != n.value) around.insert(key.second);
    if (key.second == n.value && key.first != n.value) around.insert(key.first);
  }
  std::vector<NodeId> out;
  for (index_t m : around) out.push_back(NodeId(m));
  return out;
}

NaiveTopology::EdgeKey NaiveTopology::edge_key(EdgeId e) const {
  const auto& d = descriptor(types[e.cell.value]);
  const auto& n = cells[e.cell.value];
  return std::minmax(n[d.edges[e.local][0]], n[d.edges[e.local][1]]);
}

std::vector<NodeId> NaiveTopology::face_cycle(FaceId f) const {
  const auto& lf = descriptor(types[f.cell.value]).faces[f.local];
  std::vector<NodeId> out;
  for (int i = 0; i < lf.size; ++i) out.push_back(NodeId(cells[f.cell.value][lf.nodes[i]]));
  return out;
}

NaiveTopology::FaceKey NaiveTopology::face_key(FaceId f) const {
  FaceKey k;
  for (NodeId n : face_cycle(f)) k.push_back(n.value);
  std::sort(k.begin(), k.end());
  return k;
}

std::vector<CellId> NaiveTopology::cells_around_edge(EdgeId e) const {
  std::set<CellId> s;
  for (EdgeId o : edges.at(edge_key(e))) s.insert(o.cell);
  return {s.begin(), s.end()};
}

std::vector<FaceId> NaiveTopology::faces_around_edge(EdgeId e) const {
  // Every face of every 2D/3D cell whose boundary cycle has the side {a, b}.
  const EdgeKey k = edge_key(e);
  std::set<FaceId> s;
  for (std::size_t c = 0; c < cells.size(); ++c) {
    const auto& d = descriptor(types[c]);
    if (d.dimension < 2) continue;
    for (int f = 0; f < d.num_faces; ++f) {
      const FaceId fid{CellId(static_cast<index_t>(c)), static_cast<std::uint8_t>(f)};
      const auto cyc = face_cycle(fid);
      for (std::size_t i = 0; i < cyc.size(); ++i)
        if (EdgeKey(std::minmax(cyc[i].value, cyc[(i + 1) % cyc.size()].value)) == k) s.insert(fid);
    }
  }
  return {s.begin(), s.end()};
}

std::vector<FaceId> NaiveTopology::faces_across(FaceId f) const {
  const auto& map = descriptor(types[f.cell.value]).dimension == 3 ? faces3 : faces2;
  std::vector<FaceId> out;
  for (FaceId g : map.at(face_key(f)))
    if (g != f) out.push_back(g);
  return out;
}

std::vector<FaceId> NaiveTopology::boundary_faces() const {
  std::vector<FaceId> out;
  for (const auto& [k, occ] : faces3)
    if (occ.size() == 1) out.push_back(occ[0]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<EdgeId> NaiveTopology::unique_edges() const {
  std::vector<EdgeId> out;
  for (const auto& [k, occ] : edges) out.push_back(occ.front());
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<FaceId> NaiveTopology::unique_faces() const {
  std::map<FaceKey, FaceId> first;
  for (const auto* map : {&faces3, &faces2})
    for (const auto& [k, occ] : *map) {
      auto [it, inserted] = first.emplace(k, occ.front());
      if (!inserted) it->second = std::min(it->second, occ.front());
    }
  std::vector<FaceId> out;
  for (const auto& [k, f] : first) out.push_back(f);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<NodeId> NaiveTopology::isolated_nodes() const {
  std::vector<NodeId> out;
  for (index_t v = 0; v < node_cells.size(); ++v)
    if (node_cells[v].empty()) out.push_back(NodeId(v));
  return out;
}

std::vector<EdgeId> NaiveTopology::surface_occurrences(const EdgeKey& k) const {
  std::vector<EdgeId> out;
  auto it = edges.find(k);
  if (it == edges.end()) return out;
  for (EdgeId o : it->second)
    if (dimension(types[o.cell.value]) == 2) out.push_back(o);
  return out;
}

std::vector<EdgeId> NaiveTopology::boundary_edges() const {
  std::vector<EdgeId> out;
  for (const auto& [k, occ] : edges)
    if (auto s = surface_occurrences(k); s.size() == 1) out.push_back(s[0]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<EdgeId> NaiveTopology::non_manifold_edges() const {
  std::vector<EdgeId> out;
  for (const auto& [k, occ] : edges)
    if (auto s = surface_occurrences(k); s.size() >= 3) out.push_back(s[0]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<FaceId> NaiveTopology::non_manifold_faces() const {
  std::vector<FaceId> out;
  for (const auto& [k, occ] : faces3)
    if (occ.size() >= 3) out.push_back(occ[0]);
  std::sort(out.begin(), out.end());
  return out;
}

std::vector<NodeId> NaiveTopology::non_manifold_nodes() const {
  std::vector<NodeId> out;
  for (index_t v = 0; v < node_cells.size(); ++v) {
    int dim = 0;
    for (CellId c : node_cells[v]) dim = std::max(dim, dimension(types[c.value]));
    if (dim < 2) continue;
    std::map<CellId, CellId> parent;  // union-find over the top-dimensional cells around v
    for (CellId c : node_cells[v])
      if (dimension(types[c.value]) == dim) parent[c] = c;
    std::function<CellId(CellId)> find = [&](CellId c) { return parent[c] == c ? c : parent[c] = find(parent[c]); };
    bool bad = false;
    auto join = [&](const std::vector<CellId>& group) {
      for (CellId c : group) parent[find(c)] = find(group.front());
    };
    if (dim == 2) {
      for (const auto& [k, occ] : edges) {
        if (k.first != v && k.second != v) continue;
        const auto s = surface_occurrences(k);
        if (s.empty()) continue;
        if (s.size() >= 3) bad = true;
        std::vector<CellId> group;
        for (EdgeId o : s) group.push_back(o.cell);
        join(group);
      }
    } else {
      for (const auto& [k, occ] : faces3) {
        if (std::find(k.begin(), k.end(), v) == k.end()) continue;
        if (occ.size() >= 3) bad = true;
        std::vector<CellId> group;
        for (FaceId f : occ) group.push_back(f.cell);
        join(group);
      }
    }
    std::set<CellId> roots;
    for (auto& [c, p] : parent) roots.insert(find(c));
    if (bad || roots.size() > 1) out.push_back(NodeId(v));
  }
  return out;
}

}  // namespace nhmd::testing
