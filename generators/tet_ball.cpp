#include "generators/tet_ball.hpp"

#define TETLIBRARY
#include <tetgen.h>

#include <fmt/format.h>

#include <stdexcept>
#include <string>

#include "generators/shells.hpp"

namespace nhmd::gen {

MeshArrays tet_ball(const BallSpec& s) {
  if (!(s.radius > 0)) throw std::invalid_argument("tet_ball: radius must be > 0");
  const MeshArrays surface = tri_sphere(s.center, s.radius, s.subdivisions);
  tetgenio in, out;
  in.firstnumber = 0;
  in.numberofpoints = static_cast<int>(surface.num_points());
  in.pointlist = new REAL[3 * surface.num_points()];
  for (std::size_t i = 0; i < surface.num_points(); ++i)
    for (int a = 0; a < 3; ++a) in.pointlist[3 * i + a] = surface.points[i][a];
  in.numberoffacets = static_cast<int>(surface.num_cells());
  in.facetlist = new tetgenio::facet[surface.num_cells()];
  for (std::size_t c = 0; c < surface.num_cells(); ++c) {
    tetgenio::facet& f = in.facetlist[c];
    tetgenio::init(&f);
    f.numberofpolygons = 1;
    f.polygonlist = new tetgenio::polygon[1];
    tetgenio::init(&f.polygonlist[0]);
    f.polygonlist[0].numberofvertices = 3;
    f.polygonlist[0].vertexlist = new int[3];
    for (int k = 0; k < 3; ++k) f.polygonlist[0].vertexlist[k] = static_cast<int>(surface.cell(c)[k]);
  }
  const double vol = s.max_volume > 0 ? s.max_volume : s.radius * s.radius * s.radius / 200;
  std::string switches = fmt::format("pq1.5a{:.6g}YQ", vol);
  try {
    tetrahedralize(switches.data(), &in, &out);
  } catch (int code) {
    throw std::runtime_error(fmt::format("tet_ball: TetGen failed with code {}", code));
  }
  MeshArrays m;
  m.points.resize(static_cast<std::size_t>(out.numberofpoints));
  for (int i = 0; i < out.numberofpoints; ++i)
    m.points[i] = {out.pointlist[3 * i], out.pointlist[3 * i + 1], out.pointlist[3 * i + 2]};
  for (int t = 0; t < out.numberoftetrahedra; ++t) {
    std::array<index_t, 4> v{};
    for (int k = 0; k < 4; ++k) v[k] = static_cast<index_t>(out.tetrahedronlist[4 * t + k]);
    const auto &a = m.points[v[0]], &b = m.points[v[1]], &c = m.points[v[2]], &d = m.points[v[3]];
    const double e[3][3] = {{b[0] - a[0], b[1] - a[1], b[2] - a[2]},
                            {c[0] - a[0], c[1] - a[1], c[2] - a[2]},
                            {d[0] - a[0], d[1] - a[1], d[2] - a[2]}};
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    // TetGen's tets are all of one orientation; quality tets are far from flat, so the
    // double determinant has the right sign.
    if (det < 0) std::swap(v[1], v[2]);
    m.add_cell(CellType::tetrahedron, {v[0], v[1], v[2], v[3]});
  }
  return m;
}

}  // namespace nhmd::gen
