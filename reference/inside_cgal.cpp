// CGAL inside oracle (see inside.hpp). One CGAL translation unit.
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Polygon_mesh_processing/orient_polygon_soup.h>
#include <CGAL/Polygon_mesh_processing/polygon_soup_to_polygon_mesh.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/boost/graph/helpers.h>

#include <fmt/format.h>

#include "mesh/error.hpp"
#include "reference/inside.hpp"
#include "reference/validity.hpp"

namespace nhmd::ref {
namespace PMP = CGAL::Polygon_mesh_processing;
using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;

struct CgalInside::Impl {
  Mesh mesh;
  Surface surface;  // for the warped-quad rule (its slivers)
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> side;
};

CgalInside::CgalInside(const Surface& s) : impl_(std::make_unique<Impl>()) {
  impl_->surface.slivers = s.slivers;
  impl_->surface.sliver_max_dx = s.sliver_max_dx;
  std::vector<K::Point_3> pts;
  pts.reserve(s.points.size());
  for (const auto& p : s.points) pts.emplace_back(p[0], p[1], p[2]);
  std::vector<std::vector<std::size_t>> polys;
  for (const auto& t : s.triangles) polys.push_back({t[0], t[1], t[2]});
  if (!PMP::is_polygon_soup_a_polygon_mesh(polys)) PMP::orient_polygon_soup(pts, polys);
  PMP::polygon_soup_to_polygon_mesh(pts, polys, impl_->mesh);
  if (impl_->mesh.number_of_faces() != s.triangles.size() || !CGAL::is_closed(impl_->mesh))
    throw InputError(fmt::format("tool surface ({} triangles) is not a closed 2-manifold", s.triangles.size()));
  impl_->side = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, K>>(impl_->mesh);
}

CgalInside::~CgalInside() = default;

Side CgalInside::side(const std::array<double, 3>& p) const {
  if (const auto w = sliver_side(impl_->surface, p, &cgal_orientation)) return *w;
  switch ((*impl_->side)(K::Point_3(p[0], p[1], p[2]))) {
    case CGAL::ON_BOUNDED_SIDE: return Side::inside;
    case CGAL::ON_BOUNDARY: return Side::boundary;
    default: return Side::outside;
  }
}

}  // namespace nhmd::ref
