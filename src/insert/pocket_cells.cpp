// The cells of one pocket (pocket_cells.hpp).
#include "insert/pocket_cells.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <utility>

#include <fmt/format.h>

namespace nhmd::insert {

namespace {

// Equal as oriented polygons: the same size and b a rotation of a.
bool same_polygon(const FrontFace& a, std::span<const WorkNode> b) {
  if (a.size != b.size()) return false;
  for (std::size_t r = 0; r < a.size; ++r) {
    bool eq = true;
    for (std::size_t i = 0; eq && i < a.size; ++i) eq = a.nodes[(r + i) % a.size] == b[i];
    if (eq) return true;
  }
  return false;
}

// True if the cell's faces (descriptor, outward) are exactly `faces`, one to one.
bool faces_match(CellType type, const std::array<WorkNode, 8>& n, std::span<const FrontFace> faces) {
  const CellDescriptor& d = descriptor(type);
  if (static_cast<std::size_t>(d.num_faces) != faces.size()) return false;
  std::vector<char> used(faces.size(), 0);
  for (int f = 0; f < d.num_faces; ++f) {
    std::array<WorkNode, 4> fn{};
    for (int i = 0; i < d.faces[f].size; ++i) fn[i] = n[d.faces[f].nodes[i]];
    bool found = false;
    for (std::size_t k = 0; !found && k < faces.size(); ++k)
      if (!used[k] && same_polygon(faces[k], std::span<const WorkNode>(fn.data(), d.faces[f].size))) {
        used[k] = 1;
        found = true;
      }
    if (!found) return false;
  }
  return true;
}

std::vector<WorkNode> nodes_of(std::span<const FrontFace> faces) {
  std::vector<WorkNode> v;
  for (const FrontFace& f : faces) v.insert(v.end(), f.nodes.begin(), f.nodes.begin() + f.size);
  std::sort(v.begin(), v.end());
  v.erase(std::unique(v.begin(), v.end()), v.end());
  return v;
}

}  // namespace

FrontFace reversed(const FrontFace& f) {
  FrontFace r = f;
  std::reverse(r.nodes.begin() + 1, r.nodes.begin() + f.size);
  return r;
}

void cancel_opposite(std::vector<FrontFace>& faces) {
  std::vector<char> gone(faces.size(), 0);
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (std::size_t j = i + 1; !gone[i] && j < faces.size(); ++j) {
      if (gone[j] || faces[j].size != faces[i].size) continue;
      const FrontFace r = reversed(faces[j]);
      if (same_polygon(faces[i], std::span<const WorkNode>(r.nodes.data(), r.size))) gone[i] = gone[j] = 1;
    }
  std::size_t k = 0;
  for (std::size_t i = 0; i < faces.size(); ++i)
    if (!gone[i]) faces[k++] = faces[i];
  faces.resize(k);
}

std::array<WorkNode, 4> face_key(const FrontFace& f) {
  std::array<WorkNode, 4> k = f.nodes;
  if (f.size == 3) k[3] = WorkNode{};
  std::sort(k.begin(), k.end());
  return k;
}

std::string closed_manifold(std::span<const FrontFace> faces) {
  std::map<std::pair<WorkNode, WorkNode>, int> directed;
  std::set<std::array<WorkNode, 4>> seen;
  for (const FrontFace& f : faces) {
    if (!seen.insert(face_key(f)).second) return "a face appears twice";
    for (int i = 0; i < f.size; ++i) ++directed[{f.nodes[i], f.nodes[(i + 1) % f.size]}];
  }
  for (const auto& [e, n] : directed) {
    if (n != 1) return fmt::format("edge {}-{} is used {} times in one direction", e.first.value, e.second.value, n);
    if (!directed.count({e.second, e.first})) return fmt::format("edge {}-{} is used in one direction only", e.first.value, e.second.value);
  }
  return "";
}

std::optional<FillerCell> primitive_cell(std::span<const FrontFace> faces) {
  int tris = 0, quads = 0;
  for (const FrontFace& f : faces) (f.size == 3 ? tris : quads) += 1;
  const std::vector<WorkNode> all = nodes_of(faces);
  FillerCell c;
  auto first_of = [&](int size) {
    for (const FrontFace& f : faces)
      if (f.size == size) return &f;
    return static_cast<const FrontFace*>(nullptr);
  };
  if (tris == 4 && quads == 0 && all.size() == 4) {
    const FrontFace& t = *first_of(3);  // face 0 of a tet is (0, 2, 1)
    c.type = CellType::tetrahedron;
    c.nodes[0] = t.nodes[0];
    c.nodes[2] = t.nodes[1];
    c.nodes[1] = t.nodes[2];
    for (WorkNode w : all)
      if (w != t.nodes[0] && w != t.nodes[1] && w != t.nodes[2]) c.nodes[3] = w;
    if (faces_match(c.type, c.nodes, faces)) return c;
  } else if (tris == 4 && quads == 1 && all.size() == 5) {
    const FrontFace& q = *first_of(4);  // face 0 of a pyramid is (0, 3, 2, 1)
    c.type = CellType::pyramid;
    c.nodes = {q.nodes[0], q.nodes[3], q.nodes[2], q.nodes[1]};
    for (WorkNode w : all)
      if (std::find(q.nodes.begin(), q.nodes.end(), w) == q.nodes.end()) c.nodes[4] = w;
    if (faces_match(c.type, c.nodes, faces)) return c;
  } else if (tris == 2 && quads == 3 && all.size() == 6) {
    const FrontFace* t0 = nullptr;
    const FrontFace* t1 = nullptr;
    for (const FrontFace& f : faces)
      if (f.size == 3) (t0 ? t1 : t0) = &f;
    c.type = CellType::prism;  // face 0 is (0, 2, 1), face 1 (3, 4, 5)
    for (int r = 0; r < 3; ++r) {
      c.nodes = {t0->nodes[0], t0->nodes[2], t0->nodes[1], t1->nodes[r], t1->nodes[(r + 1) % 3], t1->nodes[(r + 2) % 3]};
      if (faces_match(c.type, c.nodes, faces)) return c;
    }
  } else if (tris == 0 && quads == 6 && all.size() == 8) {
    const FrontFace& q = *first_of(4);  // face 0 is (0, 3, 2, 1), face 1 (4, 5, 6, 7)
    const FrontFace* opposite = nullptr;
    for (const FrontFace& f : faces) {
      bool shares = false;
      for (int i = 0; i < 4; ++i)
        shares = shares || std::find(q.nodes.begin(), q.nodes.end(), f.nodes[i]) != q.nodes.end();
      if (!shares) opposite = &f;
    }
    if (opposite == nullptr) return std::nullopt;
    c.type = CellType::hexahedron;
    for (int r = 0; r < 4; ++r) {
      c.nodes = {q.nodes[0], q.nodes[3], q.nodes[2], q.nodes[1], opposite->nodes[r], opposite->nodes[(r + 1) % 4],
                 opposite->nodes[(r + 2) % 4], opposite->nodes[(r + 3) % 4]};
      if (faces_match(c.type, c.nodes, faces)) return c;
    }
  }
  return std::nullopt;
}

std::vector<FillerCell> star_cells(std::span<const FrontFace> faces, WorkNode apex) {
  std::vector<FillerCell> cells;
  for (const FrontFace& f : faces) {
    FillerCell c;
    if (f.size == 4) {
      c.type = CellType::pyramid;  // base face (0, 3, 2, 1) outward
      c.nodes = {f.nodes[0], f.nodes[3], f.nodes[2], f.nodes[1], apex};
    } else {
      c.type = CellType::tetrahedron;  // base face (0, 2, 1) outward
      c.nodes = {f.nodes[0], f.nodes[2], f.nodes[1], apex};
    }
    cells.push_back(c);
  }
  return cells;
}

std::vector<FillerCell> node_star_cells(std::span<const FrontFace> faces, WorkNode v) {
  std::vector<FrontFace> base;
  for (const FrontFace& f : faces) {
    const bool has = std::find(f.nodes.begin(), f.nodes.begin() + f.size, v) != f.nodes.begin() + f.size;
    if (has && f.size == 4) return {};
    if (!has) base.push_back(f);
  }
  return star_cells(base, v);
}

}  // namespace nhmd::insert
