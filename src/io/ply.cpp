// PLY, ASCII and binary (either byte order): vertex x y z and face vertex_indices; other
// elements and properties are read past. Written with double coordinates (bit-exact).
#include <fmt/format.h>

#include <bit>
#include <charconv>
#include <cmath>
#include <optional>

#include "io/surface_common.hpp"

namespace nhmd::io::surface {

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
  MeshArrays m = b.finish("face", false);
  set_surface_ids(m, "PLY", "PLY's 0-based face numbers", "vertex", 0, "PLY's 0-based vertex numbers");
  return m;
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

}  // namespace nhmd::io::surface
