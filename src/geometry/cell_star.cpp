#include "geometry/cell_star.hpp"

#include "geometry/predicates.hpp"

namespace nhmd::geo {

int face_seen_from_behind(CellType t, std::span<const index_t> ids, std::span<const Vec3> p, bool strict) {
  if (t == CellType::tetrahedron) return -1;
  double g[3] = {0, 0, 0};
  for (const auto& q : p)
    for (int k = 0; k < 3; ++k) g[k] += q[k];
  for (double& x : g) x /= static_cast<double>(p.size());
  const Point3 apex{g[0], g[1], g[2]};
  const CellDescriptor& d = descriptor(t);
  // Faces are outward: the centroid is on their inner side when orient3d(face, apex) < 0.
  auto bad = [&](int a, int b, int c) {
    const int s = orient3d(p[a], p[b], p[c], apex);
    return strict ? s >= 0 : s > 0;
  };
  for (int f = 0; f < d.num_faces; ++f) {
    const LocalFace& lf = d.faces[f];
    if (lf.size == 3) {
      if (bad(lf.nodes[0], lf.nodes[1], lf.nodes[2])) return f;
      continue;
    }
    int k = 0;
    for (int i = 1; i < 4; ++i)
      if (ids[lf.nodes[i]] < ids[lf.nodes[k]]) k = i;
    const int a = lf.nodes[k], b = lf.nodes[(k + 1) % 4], c = lf.nodes[(k + 2) % 4], e = lf.nodes[(k + 3) % 4];
    if (bad(a, b, c) || bad(a, c, e)) return f;
  }
  return -1;
}

}  // namespace nhmd::geo
