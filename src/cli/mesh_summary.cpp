#include "cli/mesh_summary.hpp"

#include <fmt/format.h>

#include <limits>

#include "mesh/nhmd.hpp"

namespace nhmd::cli {

MeshSummary summarize(const MeshArrays& mesh) {
  const Nhmd m(mesh);
  MeshSummary s;
  s.nodes = m.num_nodes();
  s.cells = mesh.count_by_type();
  s.dimension = mesh.dimension();
  if (!mesh.points.empty()) {
    s.lo = s.hi = mesh.points.front();
    for (const auto& p : mesh.points)
      for (int a = 0; a < 3; ++a) {
        s.lo[a] = std::min(s.lo[a], p[a]);
        s.hi[a] = std::max(s.hi[a], p[a]);
      }
  }
  s.isolated_nodes = m.isolated_nodes().size();
  s.boundary_faces = m.boundary_faces().size();
  s.boundary_edges = m.boundary_edges().size();
  s.non_manifold_edges = m.non_manifold_edges().size();
  s.non_manifold_faces = m.non_manifold_faces().size();
  s.non_manifold_nodes = m.non_manifold_nodes().size();
  s.nnz = m.nnz();
  s.topology_integers = m.topology_integers();
  s.topology_bytes = m.topology_bytes();
  s.coordinate_bytes = 3 * sizeof(double) * m.num_nodes();
  return s;
}

nlohmann::json to_json(const MeshSummary& s) {
  nlohmann::json cells = nlohmann::json::object();
  std::size_t total = 0;
  for (CellType t : all_cell_types) {
    cells[std::string(name(t))] = s.cells[static_cast<int>(t)];
    total += s.cells[static_cast<int>(t)];
  }
  return {{"nodes", s.nodes},
          {"cells", cells},
          {"cells_total", total},
          {"dimension", s.dimension},
          {"bounding_box", {{"min", s.lo}, {"max", s.hi}}},
          {"isolated_nodes", s.isolated_nodes},
          {"boundary_faces", s.boundary_faces},
          {"boundary_edges", s.boundary_edges},
          {"non_manifold_edges", s.non_manifold_edges},
          {"non_manifold_faces", s.non_manifold_faces},
          {"non_manifold_nodes", s.non_manifold_nodes},
          {"nhmd", {{"nnz", s.nnz},
                    {"topology_integers", s.topology_integers},
                    {"topology_bytes", s.topology_bytes},
                    {"coordinate_bytes", s.coordinate_bytes},
                    {"index_bytes", sizeof(index_t)}}}};
}

std::string to_text(const MeshSummary& s, const std::string& title) {
  std::string out = fmt::format("{}\n  nodes              {}\n", title, s.nodes);
  std::size_t total = 0;
  for (CellType t : all_cell_types) total += s.cells[static_cast<int>(t)];
  out += fmt::format("  cells              {}\n", total);
  for (CellType t : all_cell_types)
    if (s.cells[static_cast<int>(t)] != 0) out += fmt::format("    {:<16} {}\n", name(t), s.cells[static_cast<int>(t)]);
  out += fmt::format("  dimension          {}\n", s.dimension);
  out += fmt::format("  bounding box       [{}, {}, {}] .. [{}, {}, {}]\n", s.lo[0], s.lo[1], s.lo[2], s.hi[0], s.hi[1],
                     s.hi[2]);
  out += fmt::format("  isolated nodes     {}\n", s.isolated_nodes);
  out += fmt::format("  boundary faces     {}\n", s.boundary_faces);
  out += fmt::format("  boundary edges     {}\n", s.boundary_edges);
  out += fmt::format("  non-manifold edges {}\n", s.non_manifold_edges);
  out += fmt::format("  non-manifold faces {}\n", s.non_manifold_faces);
  out += fmt::format("  non-manifold nodes {}\n", s.non_manifold_nodes);
  out += fmt::format("  NHMD storage       {} integers = 2*nnz + N + 7 = 2*{} + {} + 7 ({} bytes, {}-bit); "
                     "coordinates {} bytes\n",
                     s.topology_integers, s.nnz, s.nodes, s.topology_bytes, 8 * sizeof(index_t), s.coordinate_bytes);
  return out;
}

}  // namespace nhmd::cli
