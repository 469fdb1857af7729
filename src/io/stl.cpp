// STL, ASCII and binary. STL has no shared vertices: equal coordinates become one node. It
// holds triangles only: quads are written as (0 1 2), (0 2 3); binary STL stores floats.
#include <fmt/format.h>

#include <bit>
#include <cctype>
#include <cmath>
#include <cstring>
#include <map>

#include "io/surface_common.hpp"

namespace nhmd::io::surface {

// STL has no shared vertices: equal coordinates (bit for bit) become one node, numbered in
// order of first appearance.
struct VertexMerger {
  MeshArrays& mesh;
  std::map<std::array<std::uint64_t, 3>, index_t> ids;
  index_t operator()(const Point& p) {
    const std::array<std::uint64_t, 3> key{std::bit_cast<std::uint64_t>(p[0]), std::bit_cast<std::uint64_t>(p[1]),
                                           std::bit_cast<std::uint64_t>(p[2])};
    auto [it, inserted] = ids.emplace(key, static_cast<index_t>(mesh.points.size()));
    if (inserted) mesh.points.push_back(p);
    return it->second;
  }
};

// Facets are numbered 0-based in file order; STL has no vertex numbers (nodes are positions).
static void set_stl_ids(MeshArrays& m) {
  m.file_ids.cells = Numbering::offset("facet", 0, m.num_cells());
  set_surface_ids(m, "STL", "STL's 0-based facet numbers", "", 0,
                  "0-based positions (STL has no vertex numbers; equal coordinates are one node, in order of first "
                  "appearance)");
}

MeshArrays parse_stl_binary(std::string_view data, const std::string& file) {
  ByteCursor in(data, file, 80);
  const auto n = in.read<std::uint32_t>();
  if (84 + 50 * static_cast<std::uint64_t>(n) != data.size())
    throw InputError(fmt::format("{}: binary STL declares {} triangles ({} bytes) but the file has {} bytes", file, n,
                                 84 + 50 * static_cast<std::uint64_t>(n), data.size()));
  MeshArrays m;
  VertexMerger merge{m, {}};
  for (std::uint32_t i = 0; i < n; ++i) {
    in.seek(84 + 50 * static_cast<std::size_t>(i) + 12);  // skip the normal
    std::array<index_t, 3> tri{};
    for (int k = 0; k < 3; ++k) {
      Point p;
      for (double& x : p) {
        x = in.read<float>();
        if (!std::isfinite(x))
          throw InputError(fmt::format("{}: byte {}: triangle {}: coordinate is not finite", file, in.offset() - 4, i));
      }
      tri[k] = merge(p);
    }
    m.add_cell(CellType::triangle, tri);
  }
  set_stl_ids(m);
  return m;
}

MeshArrays parse_stl_ascii(std::string_view data, const std::string& file) {
  LineReader in(data, file);
  in.keep_hashes();  // '#' has no meaning in STL (solid names may hold it)
  MeshArrays m;
  VertexMerger merge{m, {}};
  auto expect = [&](std::string_view what) {
    if (!in.next()) in.fail(fmt::format("end of file, expected '{}'", what));
    if (in.tokens()[0] != what) in.fail(fmt::format("expected '{}', found '{}'", what, in.tokens()[0]));
  };
  bool any_solid = false;
  while (in.next()) {
    if (in.tokens()[0] != "solid") in.fail(fmt::format("expected 'solid', found '{}'", in.tokens()[0]));
    any_solid = true;
    for (;;) {
      if (!in.next()) in.fail("end of file inside a solid (missing 'endsolid')");
      if (in.tokens()[0] == "endsolid") break;
      if (in.tokens()[0] != "facet") in.fail(fmt::format("expected 'facet' or 'endsolid', found '{}'", in.tokens()[0]));
      expect("outer");
      std::array<index_t, 3> tri{};
      for (int k = 0; k < 3; ++k) {
        expect("vertex");
        if (in.tokens().size() != 4) in.fail("a vertex needs x y z");
        tri[k] = merge({in.real(in.tokens()[1]), in.real(in.tokens()[2]), in.real(in.tokens()[3])});
      }
      if (!in.next()) in.fail("end of file, expected 'endloop'");
      if (in.tokens()[0] == "vertex") in.fail("only triangles are allowed in STL (a loop has more than 3 vertices)");
      if (in.tokens()[0] != "endloop") in.fail(fmt::format("expected 'endloop', found '{}'", in.tokens()[0]));
      expect("endfacet");
      m.add_cell(CellType::triangle, tri);
    }
  }
  if (!any_solid) throw InputError(file + ": empty STL file");
  set_stl_ids(m);
  return m;
}

MeshArrays parse_stl(std::string_view data, const std::string& file) {
  if (data.size() >= 84) {
    std::uint32_t n = 0;
    std::memcpy(&n, data.data() + 80, 4);
    if (84 + 50 * static_cast<std::uint64_t>(n) == data.size()) return parse_stl_binary(data, file);
  }
  std::size_t i = 0;
  while (i < data.size() && std::isspace(static_cast<unsigned char>(data[i]))) ++i;
  if (data.substr(i, 5) == "solid") return parse_stl_ascii(data, file);
  if (data.size() >= 84) return parse_stl_binary(data, file);  // reports the size mismatch
  throw InputError(fmt::format("{}: not an STL file (no 'solid' and shorter than a binary STL header)", file));
}

std::vector<std::array<index_t, 3>> stl_triangles(const MeshArrays& m) {
  std::vector<std::array<index_t, 3>> t;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    t.push_back({n[0], n[1], n[2]});
    if (n.size() == 4) t.push_back({n[0], n[2], n[3]});
  }
  return t;
}

Point unit_normal(const MeshArrays& m, const std::array<index_t, 3>& t) {
  const Point &a = m.points[t[0]], &b = m.points[t[1]], &c = m.points[t[2]];
  const Point u{b[0] - a[0], b[1] - a[1], b[2] - a[2]}, v{c[0] - a[0], c[1] - a[1], c[2] - a[2]};
  Point n{u[1] * v[2] - u[2] * v[1], u[2] * v[0] - u[0] * v[2], u[0] * v[1] - u[1] * v[0]};
  const double len = std::sqrt(n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  if (len > 0 && std::isfinite(len))
    for (double& x : n) x /= len;
  else
    n = {0, 0, 0};
  return n;
}

void format_stl(std::ostream& out, const MeshArrays& m, bool binary) {
  const auto tris = stl_triangles(m);
  if (!binary) {
    out << "solid nhmd\n";
    for (const auto& t : tris) {
      out << "facet normal " << xyz(unit_normal(m, t)) << "\n outer loop\n";
      for (index_t v : t) out << "  vertex " << xyz(m.points[v]) << "\n";
      out << " endloop\nendfacet\n";
    }
    out << "endsolid nhmd\n";
    return;
  }
  if (tris.size() > 0xFFFFFFFFu) throw UsageError("binary STL holds at most 2^32-1 triangles");
  std::string header(80, ' ');
  header.replace(0, 29, "binary STL written by nhmd   ");
  out.write(header.data(), 80);
  const auto n = static_cast<std::uint32_t>(tris.size());
  out.write(reinterpret_cast<const char*>(&n), 4);
  for (const auto& t : tris) {
    float rec[12];
    const Point nrm = unit_normal(m, t);
    for (int k = 0; k < 3; ++k) rec[k] = static_cast<float>(nrm[k]);
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) rec[3 + 3 * i + k] = static_cast<float>(m.points[t[i]][k]);
    out.write(reinterpret_cast<const char*>(rec), sizeof rec);
    const std::uint16_t attr = 0;
    out.write(reinterpret_cast<const char*>(&attr), 2);
  }
}

}  // namespace nhmd::io::surface
