#include "io/surface_common.hpp"

#include <fmt/format.h>

#include "io/polygon_triangulate.hpp"

namespace nhmd::io::surface {

void SurfaceBuilder::polygon(std::vector<index_t> nodes, std::uint64_t line) {
  const std::string where = line ? at_line(file, line) : fmt::format("{}: face {}: ", file, faces);
  if (nodes.size() < 3) throw InputError(fmt::format("{}a face needs at least 3 vertices, has {}", where, nodes.size()));
  items.push_back({std::move(nodes), line, faces++});
}

MeshArrays SurfaceBuilder::finish(const char* word, bool by_line) {
  std::vector<std::array<index_t, 3>> tris;
  std::vector<std::int64_t> ids;
  ids.reserve(items.size());
  for (const Item& it : items) {
    auto where = [&] { return it.line ? at_line(file, it.line) : fmt::format("{}: face {}: ", file, it.number); };
    for (index_t v : it.nodes)
      if (v >= mesh.points.size())
        throw InputError(fmt::format("{}vertex index {} out of range ({} vertices)", where(), v, mesh.points.size()));
    switch (it.nodes.size()) {
      case 2: mesh.add_cell(CellType::line, it.nodes); break;
      case 3: mesh.add_cell(CellType::triangle, it.nodes); break;
      case 4: mesh.add_cell(CellType::quadrilateral, it.nodes); break;
      default:
        if (it.nodes.size() > max_polygon_sides)
          throw InputError(fmt::format("{}a polygon of {} sides: at most {} are supported", where(), it.nodes.size(),
                                       max_polygon_sides));
        tris.clear();
        if (!triangulate_polygon(mesh.points, it.nodes, tris))
          throw InputError(fmt::format("{}the {}-sided polygon is degenerate or self-intersecting in its plane and "
                                       "cannot be triangulated",
                                       where(), it.nodes.size()));
        for (const auto& t : tris) mesh.add_cell(CellType::triangle, t);
    }
    ids.resize(mesh.num_cells(), by_line ? static_cast<std::int64_t>(it.line) : static_cast<std::int64_t>(it.number));
  }
  mesh.file_ids.cells = Numbering::from_ids(word, std::move(ids));
  return std::move(mesh);
}

void set_surface_ids(MeshArrays& m, const char* format, const char* cells_are, const char* vertex_word,
                     std::int64_t first_vertex, const char* nodes_are) {
  m.file_ids.format = format;
  m.file_ids.cells_are = cells_are;
  m.file_ids.nodes_are = nodes_are;
  if (*vertex_word != 0) m.file_ids.nodes = Numbering::offset(vertex_word, first_vertex, m.points.size());
}

void require_surface(const MeshArrays& m, const std::string& path, bool lines_ok) {
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const int d = dimension(m.cell_types[c]);
    if (d == 3)
      throw UsageError(fmt::format("{}: cell {} is a {}: surface formats hold triangles and quads only", path, c,
                                   name(m.cell_types[c])));
    if (d == 1 && !lines_ok)
      throw UsageError(fmt::format("{}: cell {} is a line: of the surface formats only OBJ holds lines", path, c));
  }
}

std::string xyz(const Point& p) { return format_double(p[0]) + " " + format_double(p[1]) + " " + format_double(p[2]); }

}  // namespace nhmd::io::surface
