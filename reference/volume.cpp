// Exact volume oracle (see volume.hpp). The flux sums use CGAL::Exact_rational on the input
// doubles (eager, no rounding anywhere); the union uses CGAL's exact constructions kernel for
// corefinement and reads the exact coordinates of its result back into the same rationals.
#include "reference/volume.hpp"

#include <CGAL/Exact_predicates_exact_constructions_kernel.h>
#include <CGAL/Exact_rational.h>
#include <CGAL/Polygon_mesh_processing/corefinement.h>
#include <CGAL/Polygon_mesh_processing/orientation.h>
#include <CGAL/Polygon_mesh_processing/self_intersections.h>
#include <CGAL/Surface_mesh.h>
#include <fmt/format.h>

#include <array>
#include <map>
#include <optional>
#include <vector>

#include "reference/cell_tables.hpp"
#include "reference/faces.hpp"

namespace nhmd::ref {
namespace {

using Q = CGAL::Exact_rational;
using QP = std::array<Q, 3>;
using K = CGAL::Exact_predicates_exact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

QP to_q(const std::array<double, 3>& p) { return {Q(p[0]), Q(p[1]), Q(p[2])}; }

// det(a, b, c) = 6 x the signed volume of the tet (0, a, b, c).
Q det(const QP& a, const QP& b, const QP& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) + a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// 6 x the flux of one face (outward node order) relative to origin o: a triangle itself, a
// quad the average of its two diagonal splits (= the fan from its centroid).
Q face_flux6(const std::vector<std::array<double, 3>>& pts, const index_t* n, int size, const QP& o) {
  auto at = [&](int i) {
    QP p = to_q(pts[n[i]]);
    for (int k = 0; k < 3; ++k) p[k] -= o[k];
    return p;
  };
  if (size == 3) return det(at(0), at(1), at(2));
  const QP a = at(0), b = at(1), c = at(2), d = at(3);
  return (det(a, b, c) + det(a, c, d) + det(a, b, d) + det(b, c, d)) / 2;
}

QP origin_of(const MeshArrays& m) { return m.points.empty() ? QP{0, 0, 0} : to_q(m.points[0]); }

// 6 x the volume of the 3D cells: the flux of every face of every 3D cell.
Q volume6_of_3d_cells(const MeshArrays& m) {
  const QP o = origin_of(m);
  Q v = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const RefCell rc = ref_cell(m.cell_types[c]);
    if (rc.dim != 3) continue;
    const auto cell = m.cell(c);
    for (const RefFace& f : rc.faces) {
      std::array<index_t, 4> n{};
      for (int i = 0; i < f.size; ++i) n[i] = cell[f.n[i]];
      v += face_flux6(m.points, n.data(), f.size, o);
    }
  }
  return v;
}

// 6 x the volume the 2D cells enclose.
Q enclosed6(const MeshArrays& m) {
  const QP o = origin_of(m);
  Q v = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (ref_cell(m.cell_types[c]).dim != 2) continue;
    const auto cell = m.cell(c);
    v += face_flux6(m.points, cell.data(), static_cast<int>(cell.size()), o);
  }
  return v;
}

// The closed boundary of a mesh as an exact triangle surface: the boundary faces of its 3D
// cells (or its 2D cells if it has none), quads fanned from their exact centroids.
Mesh boundary_surface(const MeshArrays& m) {
  std::vector<std::array<index_t, 4>> faces;
  if (m.dimension() == 3) {
    faces = boundary_faces(m);
  } else {
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (ref_cell(m.cell_types[c]).dim == 2) {
        const auto n = m.cell(c);
        faces.push_back({n[0], n[1], n[2], n.size() == 4 ? n[3] : invalid_index});
      }
  }
  Mesh s;
  std::map<index_t, Mesh::Vertex_index> vertex;
  auto v = [&](index_t i) {
    auto [it, fresh] = vertex.try_emplace(i);
    if (fresh) it->second = s.add_vertex(K::Point_3(m.points[i][0], m.points[i][1], m.points[i][2]));
    return it->second;
  };
  for (const auto& f : faces) {
    if (f[3] == invalid_index) {
      s.add_face(v(f[0]), v(f[1]), v(f[2]));
      continue;
    }
    const std::array<Mesh::Vertex_index, 4> q{v(f[0]), v(f[1]), v(f[2]), v(f[3])};  // before reading points()
    const auto& p = s.points();
    const K::Point_3 c = CGAL::midpoint(CGAL::midpoint(p[q[0]], p[q[2]]), CGAL::midpoint(p[q[1]], p[q[3]]));
    const Mesh::Vertex_index vc = s.add_vertex(c);
    for (int i = 0; i < 4; ++i) s.add_face(vc, q[i], q[(i + 1) % 4]);
  }
  return s;
}

// Why a boundary surface cannot be corefined, or nullopt.
std::optional<std::string> unusable(const Mesh& s, const char* what) {
  namespace PMP = CGAL::Polygon_mesh_processing;
  if (s.number_of_faces() == 0) return fmt::format("{} has no boundary faces", what);
  if (!CGAL::is_closed(s)) return fmt::format("{}'s boundary is not closed", what);
  if (PMP::does_self_intersect(s)) return fmt::format("{}'s boundary intersects itself", what);
  if (!PMP::does_bound_a_volume(s)) return fmt::format("{}'s boundary does not bound a volume", what);
  return std::nullopt;
}

// 6 x the volume of a closed triangle surface with exact points.
Q surface_volume6(const Mesh& s) {
  Q v = 0;
  const auto& p = s.points();
  for (const auto f : s.faces()) {
    std::array<QP, 3> t;
    int i = 0;
    for (const auto u : CGAL::vertices_around_face(s.halfedge(f), s)) {
      const auto& e = CGAL::exact(p[u]);
      t[i++] = {e.x(), e.y(), e.z()};
    }
    v += det(t[0], t[1], t[2]);
  }
  return v;
}

}  // namespace

const char* rule_name(VolumeRule r) {
  switch (r) {
    case VolumeRule::target: return "vol(T)";
    case VolumeRule::target_enclosed: return "vol(T) - enclosed(S)";
    case VolumeRule::union_with_tool: return "vol(T union S)";
  }
  return "?";
}

std::string VolumeDecision::summary() const {
  if (!decided) return "not decided: " + why_not;
  return fmt::format("exact: vol(O) {} expected {}: {}", output, expected,
                     equal ? "equal" : fmt::format("differs by {}", difference));
}

double exact_volume_of_3d_cells(const MeshArrays& m) { return CGAL::to_double(volume6_of_3d_cells(m) / 6); }
double exact_enclosed_volume(const MeshArrays& shell) { return CGAL::to_double(enclosed6(shell) / 6); }

VolumeDecision decide_volume(const MeshArrays& output, const MeshArrays& target, const MeshArrays& tool,
                             VolumeRule rule) {
  VolumeDecision d;
  // The origins differ between the meshes; a flux sum over closed surfaces does not depend on it.
  const Q vo = volume6_of_3d_cells(output);
  Q expected = 0;
  switch (rule) {
    case VolumeRule::target: expected = volume6_of_3d_cells(target); break;
    case VolumeRule::target_enclosed: {
      const Q e = enclosed6(tool);
      expected = volume6_of_3d_cells(target) - (e < 0 ? -e : e);
      break;
    }
    case VolumeRule::union_with_tool: {
      Mesh t = boundary_surface(target), s = boundary_surface(tool);
      if (auto why = unusable(t, "the target")) d.why_not = *why;
      else if (auto why2 = unusable(s, "the tool")) d.why_not = *why2;
      if (!d.why_not.empty()) return d;
      Mesh u;
      if (!CGAL::Polygon_mesh_processing::corefine_and_compute_union(t, s, u)) {
        d.why_not = "CGAL's corefinement could not compute the union (non-manifold result)";
        return d;
      }
      expected = surface_volume6(u);
      break;
    }
  }
  d.decided = true;
  d.equal = vo == expected;
  d.output = CGAL::to_double(vo / 6);
  d.expected = CGAL::to_double(expected / 6);
  d.difference = CGAL::to_double((vo - expected) / 6);
  return d;
}

}  // namespace nhmd::ref
