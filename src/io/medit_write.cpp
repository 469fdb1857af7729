// MEDIT .mesh writer: MeshVersionFormatted 2, Dimension 3, ASCII. Vertices get reference 0.
// Cells are written grouped by type (MEDIT has one section per type, in the order of
// medit::element_keywords), in their order within each type, in MEDIT's node order (the
// internal one, see medit_common.hpp). The reference after each element is cell data "medit:ref", else
// "gmsh:physical", else "origin" (an insertion's output; a comment line, medit::origin_marker,
// says so, and the reader reads it back as "origin"), else 0. Coordinates are shortest
// round-trip decimals (bit-exact).
#include <fmt/format.h>

#include <ostream>

#include "io/file_util.hpp"
#include "io/medit_common.hpp"
#include "io/mesh_io.hpp"

namespace nhmd::io {

void format_medit(std::ostream& out, const MeshArrays& mesh) {
  const std::vector<std::int64_t>* refs = nullptr;
  bool origin = false;
  for (const char* key : {"medit:ref", "gmsh:physical", "origin"}) {
    auto it = mesh.cell_data.find(key);
    if (it != mesh.cell_data.end()) {
      refs = &it->second;
      origin = std::string_view(key) == "origin";
      break;
    }
  }
  fmt::memory_buffer buf;
  const auto flush = [&](bool force) {
    if (force || buf.size() > (1u << 20)) {
      out.write(buf.data(), static_cast<std::streamsize>(buf.size()));
      buf.clear();
    }
  };
  auto o = std::back_inserter(buf);
  fmt::format_to(o, "MeshVersionFormatted 2\n");
  if (origin) fmt::format_to(o, "{}\n", medit::origin_marker);
  fmt::format_to(o, "\nDimension 3\n\nVertices\n{}\n", mesh.num_points());
  for (const auto& p : mesh.points) {
    fmt::format_to(o, "{} {} {} 0\n", p[0], p[1], p[2]);
    flush(false);
  }
  const auto counts = mesh.count_by_type();
  for (const auto& section : medit::element_keywords) {
    const std::size_t n = counts[static_cast<int>(section.type)];
    if (n == 0) continue;
    fmt::format_to(o, "\n{}\n{}\n", section.keyword, n);
    for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
      if (mesh.cell_types[c] != section.type) continue;
      const auto nodes = mesh.cell(c);
      for (index_t v : nodes) fmt::format_to(o, "{} ", static_cast<std::uint64_t>(v) + 1);
      fmt::format_to(o, "{}\n", refs != nullptr ? (*refs)[c] : 0);
      flush(false);
    }
  }
  fmt::format_to(o, "\nEnd\n");
  flush(true);
}

}  // namespace nhmd::io
