// Wavefront OBJ: vertices, faces (f) and polylines (l, split into line cells); texture,
// normal and grouping statements are ignored, free-form geometry is refused.
#include <fmt/format.h>

#include <algorithm>
#include <iterator>

#include "io/surface_common.hpp"

namespace nhmd::io::surface {

MeshArrays parse_obj(std::string_view data, const std::string& file) {
  LineReader in(data, file);
  SurfaceBuilder b{file, {}, {}, 0};
  std::vector<index_t> poly;
  // Statements nhmd has no use for; anything else unknown (free-form curves, surfaces) is an error.
  static constexpr std::string_view ignored[] = {"vt", "vn", "vp", "g", "o", "s", "usemtl", "mtllib", "p", "mg", "lod", "bevel", "c_interp", "d_interp", "maplib", "usemap", "shadow_obj", "trace_obj"};
  while (in.next()) {
    const auto& t = in.tokens();
    const std::string_view key = t[0];
    auto index = [&](std::string_view tok) -> index_t {
      const std::string_view first = tok.substr(0, tok.find('/'));
      const std::int64_t i = in.integer(first);
      const auto n = static_cast<std::int64_t>(b.mesh.points.size());
      const std::int64_t v = i > 0 ? i - 1 : n + i;  // negative: relative to the last vertex
      if (i == 0 || v < 0 || v >= n) in.fail(fmt::format("vertex index {} out of range ({} vertices so far)", i, n));
      return static_cast<index_t>(v);
    };
    if (key == "v") {
      if (t.size() < 4) in.fail("a vertex needs x y z");
      b.mesh.points.push_back({in.real(t[1]), in.real(t[2]), in.real(t[3])});
    } else if (key == "f") {
      poly.clear();
      for (std::size_t i = 1; i < t.size(); ++i) poly.push_back(index(t[i]));
      b.polygon(poly, in.line());
    } else if (key == "l") {
      if (t.size() < 3) in.fail("a line needs at least 2 vertices");
      for (std::size_t i = 1; i + 1 < t.size(); ++i) b.segment(index(t[i]), index(t[i + 1]), in.line());
    } else if (std::find(std::begin(ignored), std::end(ignored), key) == std::end(ignored)) {
      in.fail(fmt::format("unsupported OBJ statement '{}'", key));
    }
  }
  MeshArrays m = b.finish("statement at line", true);
  set_surface_ids(m, "OBJ", "the text line of their f or l statement (OBJ does not number faces)", "vertex", 1,
                  "OBJ's 1-based vertex numbers");
  return m;
}

void format_obj(std::ostream& out, const MeshArrays& m) {
  out << "# written by nhmd\n";
  for (const auto& p : m.points) out << "v " << xyz(p) << "\n";
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    out << (m.cell_types[c] == CellType::line ? "l" : "f");
    for (index_t v : m.cell(c)) out << " " << v + 1;
    out << "\n";
  }
}

}  // namespace nhmd::io::surface
