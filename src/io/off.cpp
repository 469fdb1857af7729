// OFF (ASCII, the 3D forms [ST][C][N]OFF): read into and written from MeshArrays.
// Extra per-vertex values (colours, normals) are ignored; binary OFF is refused.
#include <fmt/format.h>

#include "io/surface_common.hpp"

namespace nhmd::io::surface {

MeshArrays parse_off(std::string_view data, const std::string& file) {
  LineReader in(data, file);
  if (!in.next()) throw InputError(file + ": empty file, expected an OFF header");
  std::string_view head = in.tokens()[0];
  // [ST][C][N][4][n]OFF: only the 3D forms; extra per-vertex values (colours, normals,
  // texture coordinates) follow x y z on the vertex line and are ignored.
  if (head.size() < 3 || head.substr(head.size() - 3) != "OFF") in.fail(fmt::format("expected an OFF header, found '{}'", head));
  const std::string_view prefix = head.substr(0, head.size() - 3);
  if (prefix.find('4') != std::string_view::npos || prefix.find('n') != std::string_view::npos)
    in.fail(fmt::format("'{}': only 3D OFF files are supported", head));
  if (prefix.find_first_not_of("STCN") != std::string_view::npos) in.fail(fmt::format("unknown OFF header '{}'", head));
  std::size_t first = 1;
  if (in.tokens().size() > 1 && in.tokens()[1] == "BINARY") in.fail("binary OFF is not supported (convert it to ASCII)");
  if (in.tokens().size() == 1) {
    if (!in.next()) in.fail("missing the vertex/face count line");
    first = 0;
  }
  const auto& t = in.tokens();
  if (t.size() < first + 2) in.fail("expected 'vertices faces [edges]'");
  const std::int64_t nv = in.integer(t[first]), nf = in.integer(t[first + 1]);
  // Each vertex line needs at least 6 bytes ("0 0 0\n"), each face line at least 8.
  if (nv < 0 || nf < 0 || static_cast<std::uint64_t>(nv) > data.size() / 6 ||
      static_cast<std::uint64_t>(nf) > data.size() / 8)
    in.fail(fmt::format("counts {} vertices, {} faces do not fit in a file of {} bytes", nv, nf, data.size()));
  SurfaceBuilder b{file, {}, {}, 0};
  b.mesh.points.reserve(static_cast<std::size_t>(nv));
  for (std::int64_t i = 0; i < nv; ++i) {
    if (!in.next()) in.fail(fmt::format("end of file after {} of {} vertices", i, nv));
    if (in.tokens().size() < 3) in.fail("a vertex needs x y z");
    b.mesh.points.push_back({in.real(in.tokens()[0]), in.real(in.tokens()[1]), in.real(in.tokens()[2])});
  }
  std::vector<index_t> poly;
  for (std::int64_t i = 0; i < nf; ++i) {
    if (!in.next()) in.fail(fmt::format("end of file after {} of {} faces", i, nf));
    const auto& ft = in.tokens();
    const std::int64_t k = in.integer(ft[0]);
    if (k < 3) in.fail(fmt::format("a face needs at least 3 vertices, has {}", k));
    if (static_cast<std::size_t>(k) + 1 > ft.size()) in.fail(fmt::format("face lists {} vertices but has {}", k, ft.size() - 1));
    poly.clear();
    for (std::int64_t j = 1; j <= k; ++j) {
      const std::int64_t v = in.integer(ft[j]);
      if (v < 0 || v >= nv) in.fail(fmt::format("vertex index {} out of range (0..{})", v, nv - 1));
      poly.push_back(static_cast<index_t>(v));
    }
    b.polygon(poly, in.line());
  }
  MeshArrays m = b.finish("face", false);
  set_surface_ids(m, "OFF", "OFF's 0-based face numbers", "vertex", 0, "OFF's 0-based vertex numbers");
  return m;
}

void format_off(std::ostream& out, const MeshArrays& m) {
  out << "OFF\n" << m.num_points() << " " << m.num_cells() << " 0\n";
  for (const auto& p : m.points) out << xyz(p) << "\n";
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    out << m.cell(c).size();
    for (index_t v : m.cell(c)) out << " " << v;
    out << "\n";
  }
}

}  // namespace nhmd::io::surface
