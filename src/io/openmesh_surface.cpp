// Surface formats: OFF, OBJ, STL (ASCII and binary) and PLY (ASCII and binary, either byte
// order), read into and written from MeshArrays (triangles, quads; OBJ also lines).
//
// Why nhmd parses and writes these itself instead of calling OpenMesh::IO (measured with
// OpenMesh 9.0, Debian 12): (1) every OpenMesh reader and writer goes through 32-bit floats,
// even with a double-precision point type (0.1 in an OFF, OBJ or PLY file reads back as
// 0.10000000149011612, and the writers print floats), so coordinates could never round-trip;
// (2) OpenMesh's importer splits the vertices of non-manifold faces and drops faces that
// repeat a vertex, while nhmd must keep non-manifold surfaces as they are (the paper inserts
// into non-manifold targets); (3) it reports errors without a place. OpenMesh stays the
// independent reader in the tests (tests/io/surface_*), which check counts and coordinates
// against it.
//
// Polygons with more than four sides are triangulated deterministically: projected on the
// plane of their Newell normal, a strictly convex polygon is fanned from its first vertex;
// otherwise it is ear-clipped (the first ear in vertex order each time). A polygon whose
// sides may touch (O(n^2) test) is rejected first. Orientation signs use a floating-point
// filter; a sign the filter cannot certify counts as "touching" / "not convex" / "not an
// ear", so a degenerate or self-intersecting polygon is rejected (InputError naming the file
// and line or face) rather than triangulated wrongly. At most 1024 sides.
//
// Writing: text coordinates use the shortest decimal that reads back to the same double, so
// OFF, OBJ, ASCII STL and PLY (ASCII, or binary with double properties) round-trip bit for
// bit. Binary STL stores 32-bit floats by definition: coordinates are rounded to float there.
// STL holds triangles only: quads are written as the two triangles (0 1 2) and (0 2 3).
// Volume cells cannot be written to a surface format (UsageError); lines only to OBJ.
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fmt/format.h>
#include <limits>
#include <map>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {

namespace {

using Point = std::array<double, 3>;

// ---- polygons ------------------------------------------------------------------------------

// Sign of the 2D orientation of (a, b, c): +1, -1, or 0 when zero or too close to call.
int orient2d_filtered(const std::array<double, 2>& a, const std::array<double, 2>& b, const std::array<double, 2>& c) {
  const double l = (b[0] - a[0]) * (c[1] - a[1]);
  const double r = (b[1] - a[1]) * (c[0] - a[0]);
  const double det = l - r;
  // Shewchuk's ccwerrboundA, widened for the rounding of the differences.
  const double bound = 4.0 * std::numeric_limits<double>::epsilon() * (std::fabs(l) + std::fabs(r));
  if (det > bound) return 1;
  if (-det > bound) return -1;
  return 0;
}

using P2 = std::array<double, 2>;

// Whether segments ab and cd may share a point. Exact when it says false: either their
// bounding boxes are apart (exact comparisons) or all four orientations are certain and
// show no crossing; any uncertain sign answers true.
bool may_intersect(const P2& a, const P2& b, const P2& c, const P2& d) {
  for (int k = 0; k < 2; ++k)
    if (std::max(a[k], b[k]) < std::min(c[k], d[k]) || std::max(c[k], d[k]) < std::min(a[k], b[k])) return false;
  const int o1 = orient2d_filtered(a, b, c), o2 = orient2d_filtered(a, b, d);
  const int o3 = orient2d_filtered(c, d, a), o4 = orient2d_filtered(c, d, b);
  if (o1 == 0 || o2 == 0 || o3 == 0 || o4 == 0) return true;
  return o1 != o2 && o3 != o4;
}

// True if no two non-adjacent sides of the closed polygon q may touch (O(n^2)).
bool is_simple(const std::vector<P2>& q) {
  const std::size_t n = q.size();
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through vertex 0
      if (may_intersect(q[i], q[i + 1], q[j], q[(j + 1) % n])) return false;
    }
  return true;
}

// Polygons above this size are rejected: the simplicity test is quadratic and ear clipping
// cubic in the worst case, and no real surface file needs more.
constexpr std::size_t max_polygon_sides = 1024;

// Splits polygon `poly` (node ids into pts) into triangles appended to `out`, or returns
// false if it is degenerate or self-intersecting in its best-fit plane.
bool triangulate(const std::vector<Point>& pts, const std::vector<index_t>& poly,
                 std::vector<std::array<index_t, 3>>& out) {
  const std::size_t n = poly.size();
  Point nrm{0, 0, 0};
  for (std::size_t i = 0; i < n; ++i) {
    const Point& a = pts[poly[i]];
    const Point& b = pts[poly[(i + 1) % n]];
    nrm[0] += (a[1] - b[1]) * (a[2] + b[2]);
    nrm[1] += (a[2] - b[2]) * (a[0] + b[0]);
    nrm[2] += (a[0] - b[0]) * (a[1] + b[1]);
  }
  // Drop the dominant axis; swap the other two if needed so the polygon turns counter-clockwise.
  int axis = 0;
  for (int k = 1; k < 3; ++k)
    if (std::fabs(nrm[k]) > std::fabs(nrm[axis])) axis = k;
  if (nrm[axis] == 0.0) return false;
  int u = (axis + 1) % 3, v = (axis + 2) % 3;
  if (nrm[axis] < 0) std::swap(u, v);
  std::vector<P2> q(n);
  for (std::size_t i = 0; i < n; ++i) q[i] = {pts[poly[i]][u], pts[poly[i]][v]};
  if (!is_simple(q)) return false;

  bool convex = true;
  for (std::size_t i = 0; i < n && convex; ++i) convex = orient2d_filtered(q[i], q[(i + 1) % n], q[(i + 2) % n]) > 0;
  if (convex) {
    for (std::size_t i = 1; i + 1 < n; ++i) out.push_back({poly[0], poly[i], poly[i + 1]});
    return true;
  }
  // Ear clipping over the remaining vertex list.
  std::vector<std::size_t> rest(n);
  for (std::size_t i = 0; i < n; ++i) rest[i] = i;
  while (rest.size() > 3) {
    bool clipped = false;
    for (std::size_t i = 0; i < rest.size() && !clipped; ++i) {
      const std::size_t a = rest[(i + rest.size() - 1) % rest.size()], b = rest[i], c = rest[(i + 1) % rest.size()];
      if (orient2d_filtered(q[a], q[b], q[c]) <= 0) continue;
      bool empty = true;  // no other remaining vertex inside or on the ear (unsure counts as inside)
      for (std::size_t j : rest) {
        if (j == a || j == b || j == c) continue;
        if (orient2d_filtered(q[a], q[b], q[j]) >= 0 && orient2d_filtered(q[b], q[c], q[j]) >= 0 &&
            orient2d_filtered(q[c], q[a], q[j]) >= 0) {
          empty = false;
          break;
        }
      }
      if (!empty) continue;
      out.push_back({poly[a], poly[b], poly[c]});
      rest.erase(rest.begin() + static_cast<std::ptrdiff_t>(i));
      clipped = true;
    }
    if (!clipped) return false;
  }
  if (orient2d_filtered(q[rest[0]], q[rest[1]], q[rest[2]]) <= 0) return false;
  out.push_back({poly[rest[0]], poly[rest[1]], poly[rest[2]]});
  return true;
}

// Collects polygons and OBJ lines in file order; triangles and quads are kept, larger
// polygons triangulated at the end (when every vertex is known).
struct SurfaceBuilder {
  std::string file;
  MeshArrays mesh;
  struct Item {
    std::vector<index_t> nodes;  // 2 nodes: an OBJ line segment
    std::uint64_t line;          // text line of a polygon, 0 if the format has none
    std::size_t number;          // face number in the file
  };
  std::vector<Item> items;
  std::size_t faces = 0;

  void polygon(std::vector<index_t> nodes, std::uint64_t line) {
    const std::string where = line ? at_line(file, line) : fmt::format("{}: face {}: ", file, faces);
    if (nodes.size() < 3) throw InputError(fmt::format("{}a face needs at least 3 vertices, has {}", where, nodes.size()));
    items.push_back({std::move(nodes), line, faces++});
  }
  void segment(index_t a, index_t b, std::uint64_t line) { items.push_back({{a, b}, line, 0}); }

  MeshArrays finish() {
    std::vector<std::array<index_t, 3>> tris;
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
          if (!triangulate(mesh.points, it.nodes, tris))
            throw InputError(fmt::format("{}the {}-sided polygon is degenerate or self-intersecting in its plane and "
                                         "cannot be triangulated",
                                         where(), it.nodes.size()));
          for (const auto& t : tris) mesh.add_cell(CellType::triangle, t);
      }
    }
    return std::move(mesh);
  }
};

// ---- text helpers --------------------------------------------------------------------------

// Lines of a text file with comments ('#' to end of line) removed, split into tokens.
class LineReader {
 public:
  LineReader(std::string_view text, std::string file) : text_(text), file_(std::move(file)) {}
  // Next non-empty line; false at end of file.
  bool next() {
    while (pos_ < text_.size()) {
      const std::size_t end = std::min(text_.find('\n', pos_), text_.size());
      std::string_view line = text_.substr(pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (auto h = line.find('#'); h != std::string_view::npos && strip_comments_) line = line.substr(0, h);
      tokens_.clear();
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && is_space(line[i])) ++i;
        std::size_t j = i;
        while (j < line.size() && !is_space(line[j])) ++j;
        if (j > i) tokens_.push_back(line.substr(i, j - i));
        i = j;
      }
      if (!tokens_.empty()) return true;
    }
    return false;
  }
  [[nodiscard]] const std::vector<std::string_view>& tokens() const { return tokens_; }
  [[nodiscard]] std::uint64_t line() const { return line_; }
  [[nodiscard]] std::size_t offset() const { return pos_; }
  [[noreturn]] void fail(std::string_view msg) const { throw InputError(at_line(file_, line_) + std::string(msg)); }
  [[nodiscard]] double real(std::string_view t) const {
    double v = 0;
    if (std::string error; !parse_real(t, v, error)) fail(error);
    return v;
  }
  [[nodiscard]] std::int64_t integer(std::string_view t) const {
    std::int64_t v = 0;
    if (std::string error; !parse_integer(t, v, error)) fail(error);
    return v;
  }
  void keep_hashes() { strip_comments_ = false; }

 private:
  static bool is_space(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\v' || c == '\f'; }
  std::string_view text_;
  std::string file_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 0;
  bool strip_comments_ = true;
  std::vector<std::string_view> tokens_;
};

// ---- OFF -----------------------------------------------------------------------------------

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
  return b.finish();
}

// ---- OBJ -----------------------------------------------------------------------------------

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
  return b.finish();
}

// ---- STL -----------------------------------------------------------------------------------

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

// ---- PLY -----------------------------------------------------------------------------------

enum class PlyType { i8, u8, i16, u16, i32, u32, f32, f64 };

std::optional<PlyType> ply_type(std::string_view s) {
  if (s == "char" || s == "int8") return PlyType::i8;
  if (s == "uchar" || s == "uint8") return PlyType::u8;
  if (s == "short" || s == "int16") return PlyType::i16;
  if (s == "ushort" || s == "uint16") return PlyType::u16;
  if (s == "int" || s == "int32") return PlyType::i32;
  if (s == "uint" || s == "uint32") return PlyType::u32;
  if (s == "float" || s == "float32") return PlyType::f32;
  if (s == "double" || s == "float64") return PlyType::f64;
  return std::nullopt;
}
std::size_t ply_size(PlyType t) {
  constexpr std::size_t sizes[] = {1, 1, 2, 2, 4, 4, 4, 8};
  return sizes[static_cast<int>(t)];
}

struct PlyProperty {
  std::string name;
  PlyType type = PlyType::f32;
  bool list = false;
  PlyType count_type = PlyType::u8;
};
struct PlyElement {
  std::string name;
  std::uint64_t count = 0;
  std::vector<PlyProperty> props;
};

double read_ply_binary(ByteCursor& in, PlyType t) {
  switch (t) {
    case PlyType::i8: return in.read<std::int8_t>();
    case PlyType::u8: return in.read<std::uint8_t>();
    case PlyType::i16: return in.read<std::int16_t>();
    case PlyType::u16: return in.read<std::uint16_t>();
    case PlyType::i32: return in.read<std::int32_t>();
    case PlyType::u32: return in.read<std::uint32_t>();
    case PlyType::f32: return in.read<float>();
    case PlyType::f64: return in.read<double>();
  }
  return 0;
}

MeshArrays parse_ply(std::string_view data, const std::string& file) {
  LineReader in(data, file);
  in.keep_hashes();
  if (!in.next() || in.tokens()[0] != "ply") throw InputError(file + ":1: expected 'ply'");
  std::string format;
  std::vector<PlyElement> elems;
  for (;;) {
    if (!in.next()) in.fail("end of file inside the PLY header (missing 'end_header')");
    const auto& t = in.tokens();
    if (t[0] == "end_header") break;
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "format") {
      if (t.size() < 2) in.fail("format needs a name");
      format = std::string(t[1]);
      if (format != "ascii" && format != "binary_little_endian" && format != "binary_big_endian")
        in.fail(fmt::format("unknown PLY format '{}'", format));
    } else if (t[0] == "element") {
      if (t.size() != 3) in.fail("expected 'element NAME COUNT'");
      const std::int64_t c = in.integer(t[2]);
      if (c < 0) in.fail("negative element count");
      elems.push_back({std::string(t[1]), static_cast<std::uint64_t>(c), {}});
    } else if (t[0] == "property") {
      if (elems.empty()) in.fail("property before any element");
      PlyProperty p;
      if (t.size() == 5 && t[1] == "list") {
        auto ct = ply_type(t[2]), vt = ply_type(t[3]);
        if (!ct || !vt) in.fail("unknown PLY list type");
        if (*ct == PlyType::f32 || *ct == PlyType::f64) in.fail("a PLY list count must be an integer type");
        p = {std::string(t[4]), *vt, true, *ct};
      } else if (t.size() == 3) {
        auto vt = ply_type(t[1]);
        if (!vt) in.fail(fmt::format("unknown PLY type '{}'", t[1]));
        p = {std::string(t[2]), *vt, false, PlyType::u8};
      } else {
        in.fail("expected 'property TYPE NAME' or 'property list COUNT_TYPE TYPE NAME'");
      }
      elems.back().props.push_back(p);
    } else {
      in.fail(fmt::format("unknown PLY header line '{}'", t[0]));
    }
  }
  if (format.empty()) in.fail("the PLY header has no format line");
  const bool binary = format != "ascii";
  const bool swap = format == "binary_big_endian";  // x86/ARM hosts: little-endian
  static_assert(std::endian::native == std::endian::little, "PLY reader assumes a little-endian host");

  SurfaceBuilder b{file, {}, {}, 0};
  ByteCursor bin(data, file, in.offset(), swap);
  LineReader txt(data.substr(std::min(in.offset(), data.size())), file);
  const std::uint64_t header_lines = in.line();
  std::size_t tok = 0;  // next token of txt's current line
  auto next_text = [&]() -> std::string_view {
    while (tok >= txt.tokens().size()) {
      if (!txt.next()) throw InputError(fmt::format("{}: unexpected end of PLY data", file));
      tok = 0;
    }
    return txt.tokens()[tok++];
  };
  auto text_fail = [&](const std::string& msg) {
    throw InputError(at_line(file, header_lines + txt.line()) + msg);
  };
  auto value = [&](PlyType t, bool integral) -> double {
    if (binary) return read_ply_binary(bin, t);
    const std::string_view s = next_text();
    double v = 0;
    const char* p0 = s.data();
    if (!s.empty() && *p0 == '+') ++p0;
    if (integral || (t != PlyType::f32 && t != PlyType::f64)) {
      std::int64_t iv = 0;
      auto [p, ec] = std::from_chars(p0, s.data() + s.size(), iv);
      if (ec != std::errc() || p != s.data() + s.size()) text_fail(fmt::format("expected an integer, found '{}'", s));
      return static_cast<double>(iv);
    }
    auto [p, ec] = std::from_chars(p0, s.data() + s.size(), v);
    if (ec != std::errc() || p != s.data() + s.size()) text_fail(fmt::format("expected a number, found '{}'", s));
    return v;
  };
  for (const PlyElement& e : elems) {
    // Every row takes at least one byte per scalar (binary: its size) or two (text: digit + blank).
    std::uint64_t min_row = 0;
    for (const auto& p : e.props) min_row += binary ? ply_size(p.list ? p.count_type : p.type) : 2;
    const std::uint64_t left = binary ? bin.remaining() : data.size() - std::min(in.offset(), data.size());
    if (e.count > 0 && (min_row == 0 || e.count > left / min_row))
      throw InputError(fmt::format("{}: element '{}' declares {} rows, more than the file can hold", file, e.name, e.count));
    const bool is_vertex = e.name == "vertex", is_face = e.name == "face";
    int ix = -1, iy = -1, iz = -1, ifaces = -1;
    for (std::size_t i = 0; i < e.props.size(); ++i) {
      const auto& p = e.props[i];
      if (is_vertex && !p.list && p.name == "x") ix = static_cast<int>(i);
      if (is_vertex && !p.list && p.name == "y") iy = static_cast<int>(i);
      if (is_vertex && !p.list && p.name == "z") iz = static_cast<int>(i);
      if (is_face && p.list && (p.name == "vertex_indices" || p.name == "vertex_index")) ifaces = static_cast<int>(i);
    }
    if (is_vertex && (ix < 0 || iy < 0 || iz < 0)) throw InputError(file + ": PLY vertex element lacks x, y or z");
    if (is_face && ifaces < 0) throw InputError(file + ": PLY face element lacks a vertex_indices list");
    if (is_vertex) b.mesh.points.reserve(e.count);
    std::vector<index_t> poly;
    for (std::uint64_t r = 0; r < e.count; ++r) {
      Point pt{0, 0, 0};
      for (std::size_t i = 0; i < e.props.size(); ++i) {
        const auto& p = e.props[i];
        if (!p.list) {
          const double v = value(p.type, false);
          if (static_cast<int>(i) == ix) pt[0] = v;
          if (static_cast<int>(i) == iy) pt[1] = v;
          if (static_cast<int>(i) == iz) pt[2] = v;
          continue;
        }
        const double cnt = value(p.count_type, true);
        if (cnt < 0 || cnt > 1e6) throw InputError(fmt::format("{}: element '{}' row {}: bad list length {}", file, e.name, r, cnt));
        const auto n = static_cast<std::size_t>(cnt);
        if (static_cast<int>(i) == ifaces) poly.clear();
        for (std::size_t k = 0; k < n; ++k) {
          const double v = value(p.type, true);
          if (static_cast<int>(i) == ifaces) {
            if (v < 0 || v >= 4294967295.0) throw InputError(fmt::format("{}: face {}: bad vertex index {}", file, r, v));
            poly.push_back(static_cast<index_t>(v));
          }
        }
      }
      if (is_vertex) {
        for (double x : pt)
          if (!std::isfinite(x)) throw InputError(fmt::format("{}: vertex {}: coordinate is not finite", file, r));
        b.mesh.points.push_back(pt);
      }
      if (is_face) b.polygon(poly, 0);
    }
  }
  return b.finish();
}

// ---- writers -------------------------------------------------------------------------------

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

void format_off(std::ostream& out, const MeshArrays& m) {
  out << "OFF\n" << m.num_points() << " " << m.num_cells() << " 0\n";
  for (const auto& p : m.points) out << xyz(p) << "\n";
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    out << m.cell(c).size();
    for (index_t v : m.cell(c)) out << " " << v;
    out << "\n";
  }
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

void format_ply(std::ostream& out, const MeshArrays& m, bool binary) {
  if (m.num_points() > 0x7FFFFFFFu) throw UsageError("PLY (int indices) holds at most 2^31-1 vertices");
  out << "ply\nformat " << (binary ? "binary_little_endian" : "ascii") << " 1.0\ncomment written by nhmd\n"
      << "element vertex " << m.num_points() << "\nproperty double x\nproperty double y\nproperty double z\n"
      << "element face " << m.num_cells() << "\nproperty list uchar int vertex_indices\nend_header\n";
  if (!binary) {
    for (const auto& p : m.points) out << xyz(p) << "\n";
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
      out << m.cell(c).size();
      for (index_t v : m.cell(c)) out << " " << v;
      out << "\n";
    }
    return;
  }
  for (const auto& p : m.points) out.write(reinterpret_cast<const char*>(p.data()), 24);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = static_cast<std::uint8_t>(m.cell(c).size());
    out.write(reinterpret_cast<const char*>(&n), 1);
    for (index_t v : m.cell(c)) {
      const auto i = static_cast<std::int32_t>(v);
      out.write(reinterpret_cast<const char*>(&i), 4);
    }
  }
}

}  // namespace

MeshArrays read_surface(const std::string& path) {
  const std::string ext = extension_of(path);
  const std::string data = read_file_bytes(path);
  MeshArrays m;
  if (ext == "off") m = parse_off(data, path);
  else if (ext == "obj") m = parse_obj(data, path);
  else if (ext == "stl") m = parse_stl(data, path);
  else if (ext == "ply") m = parse_ply(data, path);
  else throw InputError(fmt::format("{}: not a surface format (.off .obj .stl .ply)", path));
  validate_arrays(m, path);
  return m;
}

void write_surface(const std::string& path, const MeshArrays& mesh, bool binary) {
  const std::string ext = extension_of(path);
  if (ext != "off" && ext != "obj" && ext != "stl" && ext != "ply")
    throw UsageError(fmt::format("{}: not a surface format (.off .obj .stl .ply)", path));
  require_surface(mesh, path, ext == "obj");
  write_file_atomically(path, [&](std::ostream& out) {
    if (ext == "off") format_off(out, mesh);
    else if (ext == "obj") format_obj(out, mesh);
    else if (ext == "stl") format_stl(out, mesh, binary);
    else format_ply(out, mesh, binary);
  });
}

}  // namespace nhmd::io
