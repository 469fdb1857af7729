// validity_gmsh.hpp: one discrete volume entity with the 3D cells, the plugin, its view.
#include "reference/gmsh/validity_gmsh.hpp"

#include <gmsh.h>

#include <cmath>
#include <limits>
#include <mutex>
#include <stdexcept>
#include <string>

namespace nhmd::ref {
namespace {

std::mutex g_gmsh_mutex;

/// Initializes Gmsh once (quiet) and finalizes it when the program ends.
struct Session {
  Session() {
    gmsh::initialize();
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setNumber("General.Verbosity", 0);
  }
  ~Session() { gmsh::finalize(); }
  Session(const Session&) = delete;
  Session& operator=(const Session&) = delete;
};

}  // namespace

std::vector<double> gmsh_jacobian_ratios(const MeshArrays& m) {
  std::lock_guard<std::mutex> lock(g_gmsh_mutex);
  static Session session;
  std::vector<double> out(m.num_cells(), std::numeric_limits<double>::quiet_NaN());
  gmsh::model::add("nhmd_validity");
  const int entity = gmsh::model::addDiscreteEntity(3);
  std::vector<std::size_t> node_tags(m.num_points());
  std::vector<double> xyz;
  xyz.reserve(3 * m.num_points());
  for (std::size_t i = 0; i < m.num_points(); ++i) {
    node_tags[i] = i + 1;
    xyz.insert(xyz.end(), m.points[i].begin(), m.points[i].end());
  }
  gmsh::model::mesh::addNodes(3, entity, node_tags, xyz);
  for (CellType t : all_cell_types) {
    if (dimension(t) != 3) continue;
    std::vector<std::size_t> tags, nodes;
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
      if (m.cell_types[c] != t) continue;
      tags.push_back(c + 1);  // element tag = cell position + 1
      for (index_t n : m.cell(c)) nodes.push_back(static_cast<std::size_t>(n) + 1);
    }
    if (!tags.empty()) gmsh::model::mesh::addElementsByType(entity, gmsh_type_id(t), tags, nodes);
  }
  gmsh::plugin::setNumber("AnalyseMeshQuality", "JacobianDeterminant", 1);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "CreateView", 1);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "DimensionOfElements", 3);
  gmsh::plugin::setNumber("AnalyseMeshQuality", "Recompute", 1);
  gmsh::plugin::run("AnalyseMeshQuality");
  std::vector<int> views;
  gmsh::view::getTags(views);
  bool found = false;
  for (int v : views) {
    std::string type;
    std::vector<std::size_t> tags;
    std::vector<std::vector<double>> data;
    double time;
    int components;
    gmsh::view::getModelData(v, 0, type, tags, data, time, components);
    for (std::size_t i = 0; i < tags.size(); ++i)
      if (tags[i] >= 1 && tags[i] <= m.num_cells() && !data[i].empty()) {
        out[tags[i] - 1] = data[i][0];
        found = true;
      }
    gmsh::view::remove(v);
  }
  // minJ/maxJ is positive for a cell inverted everywhere (both negative): Gmsh's own
  // determinant at the reference centre tells those apart.
  for (CellType t : all_cell_types) {
    if (dimension(t) != 3) continue;
    std::vector<std::size_t> tags, nodes;
    gmsh::model::mesh::getElementsByType(gmsh_type_id(t), tags, nodes, entity);
    if (tags.empty()) continue;
    const std::vector<double> centre = t == CellType::hexahedron ? std::vector<double>{0, 0, 0}
                                       : t == CellType::prism    ? std::vector<double>{1.0 / 3, 1.0 / 3, 0}
                                       : t == CellType::pyramid  ? std::vector<double>{0, 0, 0.2}
                                                                 : std::vector<double>{0.25, 0.25, 0.25};
    std::vector<double> jac, det, xyz_at;
    gmsh::model::mesh::getJacobians(gmsh_type_id(t), centre, jac, det, xyz_at, entity);
    for (std::size_t i = 0; i < tags.size() && i < det.size(); ++i) {
      double& r = out[tags[i] - 1];
      if (!(r < 0) && det[i] <= 0) r = -1;
    }
  }
  gmsh::model::remove();
  bool any3d = false;
  for (CellType t : m.cell_types) any3d = any3d || dimension(t) == 3;
  if (any3d && !found) throw std::runtime_error("gmsh_jacobian_ratios: AnalyseMeshQuality made no minJ/maxJ view");
  return out;
}

}  // namespace nhmd::ref
