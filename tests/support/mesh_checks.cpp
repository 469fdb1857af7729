#include "support/mesh_checks.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <vector>

#include "reference/cell_tables.hpp"

namespace nhmd::gen_test {
namespace {

using P = std::array<double, 3>;

P sub(const P& a, const P& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double det3(const P& a, const P& b, const P& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// Corner triples (v; a, b, c) with det(a-v, b-v, c-v) > 0 for a positive cell, written out
// here rather than taken from src/mesh/cell_type.hpp so the test checks those tables too.
const std::vector<std::array<int, 4>>& corners(CellType t) {
  static const std::vector<std::array<int, 4>> hex = {{0, 1, 3, 4}, {1, 2, 0, 5}, {2, 3, 1, 6}, {3, 0, 2, 7},
                                                      {4, 7, 5, 0}, {5, 4, 6, 1}, {6, 5, 7, 2}, {7, 6, 4, 3}};
  static const std::vector<std::array<int, 4>> prism = {{0, 1, 2, 3}, {1, 2, 0, 4}, {2, 0, 1, 5},
                                                        {3, 5, 4, 0}, {4, 3, 5, 1}, {5, 4, 3, 2}};
  // Base corners, then the four tets of the two diagonal splits (apex 4).
  static const std::vector<std::array<int, 4>> pyramid = {{0, 1, 3, 4}, {1, 2, 0, 4}, {2, 3, 1, 4}, {3, 0, 2, 4},
                                                          {0, 1, 2, 4}, {0, 2, 3, 4}, {1, 2, 3, 4}, {0, 1, 3, 4}};
  static const std::vector<std::array<int, 4>> tet = {{0, 1, 2, 3}, {1, 2, 0, 3}, {2, 0, 1, 3}, {3, 0, 2, 1}};
  static const std::vector<std::array<int, 4>> none;
  switch (t) {
    case CellType::hexahedron: return hex;
    case CellType::prism: return prism;
    case CellType::pyramid: return pyramid;
    case CellType::tetrahedron: return tet;
    default: return none;
  }
}

struct FaceUse {
  std::size_t cell;
  std::vector<index_t> nodes;  // outward cyclic order
};

std::map<std::vector<index_t>, std::vector<FaceUse>> volume_faces(const MeshArrays& m) {
  std::map<std::vector<index_t>, std::vector<FaceUse>> faces;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const ref::RefCell d = ref::ref_cell(m.cell_types[c]);
    if (d.dim != 3) continue;
    const auto cell = m.cell(c);
    for (const ref::RefFace& f : d.faces) {
      FaceUse u{c, {}};
      for (int k = 0; k < f.size; ++k) u.nodes.push_back(cell[f.n[k]]);
      auto key = u.nodes;
      std::sort(key.begin(), key.end());
      faces[key].push_back(std::move(u));
    }
  }
  return faces;
}

bool reversed_cycles(const std::vector<index_t>& a, const std::vector<index_t>& b) {
  const std::size_t n = a.size();
  if (b.size() != n) return false;
  for (std::size_t s = 0; s < n; ++s) {
    bool ok = true;
    for (std::size_t i = 0; i < n && ok; ++i) ok = a[i] == b[(s + n - i) % n];
    if (ok) return true;
  }
  return false;
}

std::vector<std::vector<index_t>> boundary_faces(const MeshArrays& m) {
  std::vector<std::vector<index_t>> out;
  for (auto& [key, uses] : volume_faces(m))
    if (uses.size() == 1) out.push_back(uses[0].nodes);
  return out;
}

std::string check_directed_edges(const std::vector<std::vector<index_t>>& polys, bool closed, int max_per_edge,
                                 const char* what) {
  std::map<std::pair<index_t, index_t>, int> directed;
  std::map<std::pair<index_t, index_t>, int> undirected;
  for (const auto& p : polys)
    for (std::size_t i = 0; i < p.size(); ++i) {
      const index_t a = p[i], b = p[(i + 1) % p.size()];
      ++directed[{a, b}];
      ++undirected[{std::min(a, b), std::max(a, b)}];
    }
  for (const auto& [e, n] : undirected) {
    const int fw = directed.count(e) ? directed[e] : 0;
    const int bw = directed.count({e.second, e.first}) ? directed[{e.second, e.first}] : 0;
    if (closed && (fw != 1 || bw != 1))
      return fmt::format("{}: edge {}-{} used {} times forward, {} backward (closed needs 1 and 1)", what, e.first,
                         e.second, fw, bw);
    if (n > max_per_edge) return fmt::format("{}: edge {}-{} in {} cells", what, e.first, e.second, n);
    if (n == 2 && fw != 1) return fmt::format("{}: edge {}-{} has the same direction in both cells", what, e.first, e.second);
    if (n > 2 && fw != bw) return fmt::format("{}: non-manifold edge {}-{} unbalanced ({} vs {})", what, e.first, e.second, fw, bw);
  }
  return "";
}

std::vector<std::vector<index_t>> surface_cells(const MeshArrays& m) {
  std::vector<std::vector<index_t>> polys;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (ref::ref_cell(m.cell_types[c]).dim == 2) {
      const auto cell = m.cell(c);
      polys.emplace_back(cell.begin(), cell.end());
    }
  return polys;
}

double fan_volume(const MeshArrays& m, const std::vector<std::vector<index_t>>& polys) {
  double v = 0;
  for (const auto& p : polys) {
    P c{0, 0, 0};
    for (index_t i : p)
      for (int a = 0; a < 3; ++a) c[a] += m.points[i][a] / static_cast<double>(p.size());
    for (std::size_t i = 0; i < p.size(); ++i) v += det3(c, m.points[p[i]], m.points[p[(i + 1) % p.size()]]) / 6;
  }
  return v;
}

}  // namespace

std::string check_positive_cells(const MeshArrays& m) {
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const CellType t = m.cell_types[c];
    if (ref::ref_cell(t).dim != 3) continue;
    const auto cell = m.cell(c);
    double longest = 0;
    for (const auto& e : ref::ref_cell(t).edges) {
      const P v = sub(m.points[cell[e[0]]], m.points[cell[e[1]]]);
      longest = std::max(longest, std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]));
    }
    for (const auto& k : corners(t)) {
      const P& o = m.points[cell[k[0]]];
      const double det = det3(sub(m.points[cell[k[1]]], o), sub(m.points[cell[k[2]]], o), sub(m.points[cell[k[3]]], o));
      if (!(det > 1e-9 * longest * longest * longest))
        return fmt::format("cell {} ({}): corner {} determinant {} not positive", c, name(t), k[0], det);
    }
  }
  return "";
}

std::string check_conforming_volume(const MeshArrays& m) {
  const auto faces = volume_faces(m);
  std::set<std::vector<index_t>> quad_subsets;  // all 3-node subsets of quad faces
  for (const auto& [key, uses] : faces) {
    if (uses.size() > 2) return fmt::format("face of cell {} shared by {} cells", uses[0].cell, uses.size());
    if (uses.size() == 2 && !reversed_cycles(uses[0].nodes, uses[1].nodes))
      return fmt::format("cells {} and {} share a face with the same orientation", uses[0].cell, uses[1].cell);
    if (key.size() == 4)
      for (int skip = 0; skip < 4; ++skip) {
        std::vector<index_t> s;
        for (int i = 0; i < 4; ++i)
          if (i != skip) s.push_back(key[i]);
        quad_subsets.insert(s);
      }
  }
  for (const auto& [key, uses] : faces)
    if (key.size() == 3 && uses.size() == 1 && quad_subsets.count(key))
      return fmt::format("triangle face of cell {} lies in a quad face (quad matched by triangles)", uses[0].cell);
  return "";
}

std::string check_boundary_on_box(const MeshArrays& m, const P& lo, const P& hi) {
  for (const auto& f : boundary_faces(m)) {
    bool on = false;
    for (int a = 0; a < 3 && !on; ++a)
      for (double side : {lo[a], hi[a]}) {
        bool all = true;
        for (index_t v : f) all = all && m.points[v][a] == side;
        on = on || all;
      }
    if (!on) return fmt::format("boundary face with first node {} is not on the box boundary", f[0]);
  }
  return "";
}

std::string check_closed_boundary(const MeshArrays& m) {
  return check_directed_edges(boundary_faces(m), true, 2, "boundary");
}

std::string check_surface(const MeshArrays& m, int max_cells_per_edge) {
  return check_directed_edges(surface_cells(m), false, max_cells_per_edge, "surface");
}

std::string check_closed_shell(const MeshArrays& m) {
  if (auto e = check_no_isolated_or_duplicate(m); !e.empty()) return e;
  return check_directed_edges(surface_cells(m), true, 2, "shell");
}

std::string check_no_isolated_or_duplicate(const MeshArrays& m) {
  std::vector<bool> used(m.num_points(), false);
  std::set<std::vector<index_t>> seen;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    std::vector<index_t> k(m.cell(c).begin(), m.cell(c).end());
    for (index_t v : k) used[v] = true;
    std::sort(k.begin(), k.end());
    if (std::adjacent_find(k.begin(), k.end()) != k.end()) return fmt::format("cell {} repeats a node", c);
    if (!seen.insert(k).second) return fmt::format("cell {} duplicates an earlier cell", c);
  }
  for (std::size_t i = 0; i < used.size(); ++i)
    if (!used[i]) return fmt::format("node {} is used by no cell", i);
  return "";
}

double volume_3d(const MeshArrays& m) {
  std::vector<std::vector<index_t>> polys;
  for (const auto& [key, uses] : volume_faces(m))
    for (const auto& u : uses) polys.push_back(u.nodes);
  return fan_volume(m, polys);
}

double enclosed_volume(const MeshArrays& m) { return fan_volume(m, surface_cells(m)); }

bool same_arrays(const MeshArrays& a, const MeshArrays& b) {
  return a.points == b.points && a.cell_types == b.cell_types && a.offsets == b.offsets &&
         a.connectivity == b.connectivity && a.cell_data == b.cell_data;
}

}  // namespace nhmd::gen_test
