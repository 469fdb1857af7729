// VTK XML unstructured grids (.vtu).
// Writes version 1.0, one Piece, header_type UInt64, host byte order: ASCII, or inline base64
// binary (format="binary", header and data in one base64 run, uncompressed). Points as Float64,
// connectivity/offsets as Int64, types as UInt8, integer cell data as Int32 (Int64 if needed).
// Reads ascii, inline binary, appended (raw and base64 encoding), uncompressed or compressed by
// vtkZLibDataCompressor, header UInt32 or UInt64, either byte order, several Pieces
// (concatenated), any numeric array type. Integer one-component CellData arrays become cell data;
// PointData, FieldData and float arrays are skipped. Cell types: see vtk_cells.hpp.
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstring>
#include <cmath>
#include <limits>
#include <optional>
#include <ostream>
#include <set>
#include <vector>

#include "io/base64.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "io/vtk_cells.hpp"
#include "io/vtk_scalar.hpp"
#include "io/vtk_xml.hpp"
#include "io/zlib_util.hpp"

namespace nhmd::io {
namespace {

constexpr bool host_is_little = std::endian::native == std::endian::little;

struct ArrayRef {
  std::string name;
  VtkScalar type = VtkScalar::f64;
  std::uint64_t components = 1;
  enum class Format { ascii, binary, appended } format = Format::ascii;
  std::uint64_t offset = 0;         // appended: offset into the appended data
  std::size_t text_begin = 0, text_end = 0;  // ascii/binary: the element's text
  std::size_t tag_offset = 0;       // for messages
};

struct PieceRef {
  std::uint64_t num_points = 0, num_cells = 0;
  std::size_t tag_offset = 0;
  std::optional<ArrayRef> points, connectivity, offsets, types;
  std::vector<ArrayRef> cell_data, point_data;
};

// A Piece's real-valued arrays (every PointData array; CellData arrays that are floating point
// or have several components), concatenated over the pieces; an array missing from a Piece is
// dropped at the end, as integer cell data is.
struct RealArrays {
  std::map<std::string, DataArray> arrays;
  std::map<std::string, std::size_t> pieces;  // in how many pieces each name was found
};

std::uint64_t parse_count(const XmlScanner& sc, const XmlTag& tag, std::string_view key, bool required,
                          std::uint64_t fallback = 0) {
  const std::string* v = tag.attribute(key);
  if (v == nullptr) {
    if (required) sc.fail(tag.begin, fmt::format("<{}> has no {} attribute", tag.name, key));
    return fallback;
  }
  std::uint64_t n = 0;
  auto [p, ec] = std::from_chars(v->data(), v->data() + v->size(), n);
  if (ec != std::errc() || p != v->data() + v->size() || n > (std::uint64_t{1} << 50))
    sc.fail(tag.begin, fmt::format("<{}> {}=\"{}\" is not a valid count", tag.name, key, *v));
  return n;
}

class VtuReader {
 public:
  VtuReader(std::string_view data, const std::string& name, const ReadOptions& options)
      : data_(data), name_(name), sc_(data, name), linearizer_(options) {}
  MeshArrays run(ReadReport* report);

 private:
  void scan();
  ArrayRef array_ref(const XmlTag& open);
  [[nodiscard]] std::string where(const ArrayRef& a) const {
    return at_line(name_, sc_.line_of(a.tag_offset)) + fmt::format("DataArray '{}': ", a.name);
  }
  /// Decoded bytes of a binary/appended array that must hold exactly `count` values.
  std::string binary_bytes(const ArrayRef& a, std::uint64_t count);
  /// `count` values as int64 (integer arrays only) or double.
  std::vector<std::int64_t> ints(const ArrayRef& a, std::uint64_t count);
  std::vector<double> reals(const ArrayRef& a, std::uint64_t count, bool data = false);
  template <class T, class Ascii, class Conv>
  std::vector<T> values(const ArrayRef& a, std::uint64_t count, Ascii ascii, Conv conv);
  /// The number of values of an array whose length only its own data tells (connectivity).
  void read_piece(const PieceRef& p, MeshArrays& m, std::map<std::string, std::vector<std::int64_t>>& data,
                  std::vector<bool>& kept, RealArrays& point_arrays, RealArrays& cell_arrays);
  void add_reals(const ArrayRef& a, std::uint64_t tuples, std::size_t before, RealArrays& into);

  std::string_view data_;
  std::string name_;
  XmlScanner sc_;
  Linearizer linearizer_;
  bool swap_ = false;
  bool header64_ = false;
  bool compressed_ = false;
  bool appended_base64_ = false;
  std::optional<std::size_t> appended_begin_;
  std::size_t appended_end_ = 0;
  std::vector<PieceRef> pieces_;
};

ArrayRef VtuReader::array_ref(const XmlTag& t) {
  ArrayRef a;
  a.tag_offset = t.begin;
  if (const std::string* n = t.attribute("Name")) a.name = *n;
  const std::string* type = t.attribute("type");
  if (type == nullptr) sc_.fail(t.begin, fmt::format("DataArray '{}' has no type attribute", a.name));
  const auto s = vtk_scalar_from_xml(*type);
  if (!s) sc_.fail(t.begin, fmt::format("DataArray '{}': unsupported type '{}'", a.name, *type));
  a.type = *s;
  a.components = parse_count(sc_, t, "NumberOfComponents", false, 1);
  if (a.components < 1 || a.components > 1024)
    sc_.fail(t.begin, fmt::format("DataArray '{}': NumberOfComponents {} not in 1..1024", a.name, a.components));
  const std::string* f = t.attribute("format");
  const std::string fmt_name = f != nullptr ? *f : "ascii";
  if (fmt_name == "ascii") a.format = ArrayRef::Format::ascii;
  else if (fmt_name == "binary") a.format = ArrayRef::Format::binary;
  else if (fmt_name == "appended") a.format = ArrayRef::Format::appended;
  else sc_.fail(t.begin, fmt::format("DataArray '{}': unknown format '{}'", a.name, fmt_name));
  if (a.format == ArrayRef::Format::appended) a.offset = parse_count(sc_, t, "offset", true);
  a.text_begin = a.text_end = t.end;
  if (!t.self_closing) {
    // The data is the element's text before its first child (VTK 9 writes <InformationKey>
    // children after the data); if that is blank, the text after the last child.
    XmlTag c;
    int depth = 0;
    std::size_t first_child = std::string_view::npos, last_child_end = t.end;
    for (;;) {
      if (!sc_.next(c)) sc_.fail(t.begin, fmt::format("DataArray '{}' is not closed", a.name));
      if (depth == 0 && c.closing) {
        if (c.name != "DataArray") sc_.fail(c.begin, fmt::format("expected </DataArray>, found </{}>", c.name));
        const auto blank = [&](std::size_t b, std::size_t e) {
          return data_.substr(b, e - b).find_first_not_of(" \t\r\n") == std::string_view::npos;
        };
        if (first_child == std::string_view::npos || !blank(t.end, first_child)) {
          a.text_end = first_child == std::string_view::npos ? c.begin : first_child;
        } else {
          a.text_begin = last_child_end;
          a.text_end = c.begin;
        }
        break;
      }
      if (depth == 0 && first_child == std::string_view::npos) first_child = c.begin;
      if (c.closing) --depth;
      else if (!c.self_closing) ++depth;
      if (depth == 0) last_child_end = c.end;
    }
  }
  return a;
}

void VtuReader::scan() {
  XmlTag t;
  std::vector<std::string> stack;
  bool have_file = false, have_grid = false;
  while (sc_.next(t)) {
    if (t.closing) {
      if (stack.empty() || stack.back() != t.name)
        sc_.fail(t.begin, fmt::format("unexpected </{}>{}", t.name, stack.empty() ? "" : " (open: <" + stack.back() + ">)"));
      stack.pop_back();
      continue;
    }
    const std::string parent = stack.empty() ? "" : stack.back();
    if (t.name == "VTKFile") {
      if (have_file || !stack.empty()) sc_.fail(t.begin, "nested or second <VTKFile>");
      have_file = true;
      const std::string* type = t.attribute("type");
      if (type == nullptr || *type != "UnstructuredGrid")
        sc_.fail(t.begin, fmt::format("VTKFile type '{}' is not supported: nhmd reads UnstructuredGrid (.vtu)",
                                      type ? *type : ""));
      const std::string* order = t.attribute("byte_order");
      if (order != nullptr && *order != "LittleEndian" && *order != "BigEndian")
        sc_.fail(t.begin, fmt::format("unknown byte_order '{}'", *order));
      const bool little = order == nullptr || *order == "LittleEndian";
      swap_ = little != host_is_little;
      const std::string* header = t.attribute("header_type");
      if (header != nullptr && *header != "UInt32" && *header != "UInt64")
        sc_.fail(t.begin, fmt::format("header_type '{}' is not supported (UInt32 or UInt64)", *header));
      header64_ = header != nullptr && *header == "UInt64";
      if (const std::string* comp = t.attribute("compressor"); comp != nullptr && !comp->empty()) {
        if (*comp != "vtkZLibDataCompressor")
          sc_.fail(t.begin, fmt::format("compressor '{}' is not supported (only vtkZLibDataCompressor)", *comp));
        compressed_ = true;
      }
    } else if (!have_file) {
      sc_.fail(t.begin, fmt::format("expected <VTKFile>, found <{}>", t.name));
    } else if (t.name == "UnstructuredGrid" && parent == "VTKFile") {
      have_grid = true;
    } else if (t.name == "Piece" && parent == "UnstructuredGrid") {
      PieceRef p;
      p.tag_offset = t.begin;
      p.num_points = parse_count(sc_, t, "NumberOfPoints", true);
      p.num_cells = parse_count(sc_, t, "NumberOfCells", true);
      pieces_.push_back(std::move(p));
    } else if (t.name == "DataArray") {
      ArrayRef a = array_ref(t);
      if (!pieces_.empty() && stack.size() >= 2 && stack[stack.size() - 2] == "Piece") {
        PieceRef& p = pieces_.back();
        auto set = [&](std::optional<ArrayRef>& slot, std::string_view what) {
          if (slot) sc_.fail(t.begin, fmt::format("second {} array in this Piece", what));
          slot = std::move(a);
        };
        if (parent == "Points") set(p.points, "Points");
        else if (parent == "Cells" && a.name == "connectivity") set(p.connectivity, "connectivity");
        else if (parent == "Cells" && a.name == "offsets") set(p.offsets, "offsets");
        else if (parent == "Cells" && a.name == "types") set(p.types, "types");
        else if (parent == "CellData") p.cell_data.push_back(std::move(a));
        else if (parent == "PointData") p.point_data.push_back(std::move(a));
      }
      continue;  // array_ref consumed the element
    } else if (t.name == "AppendedData" && parent == "VTKFile") {
      const std::string* enc = t.attribute("encoding");
      if (enc == nullptr || (*enc != "raw" && *enc != "base64"))
        sc_.fail(t.begin, fmt::format("AppendedData encoding '{}' is not supported (raw or base64)", enc ? *enc : ""));
      appended_base64_ = *enc == "base64";
      const std::size_t us = data_.find('_', t.end);
      if (us == std::string_view::npos || data_.substr(t.end, us - t.end).find_first_not_of(" \t\r\n") != std::string_view::npos)
        sc_.fail(t.end, "AppendedData must start with '_'");
      appended_begin_ = us + 1;
      appended_end_ = data_.size();
      if (appended_base64_) {
        const std::size_t lt = data_.find('<', us);
        if (lt != std::string_view::npos) appended_end_ = lt;
      }
      break;  // raw bytes follow: nothing after them matters
    }
    if (!t.self_closing) stack.push_back(std::string(t.name));
  }
  if (!have_file) throw InputError(fmt::format("{}: not a VTK XML file (no <VTKFile>)", name_));
  if (!have_grid) throw InputError(fmt::format("{}: no <UnstructuredGrid> element", name_));
  if (!appended_begin_ && !stack.empty())
    throw InputError(fmt::format("{}: unexpected end of file inside <{}>", name_, stack.back()));
}

std::string VtuReader::binary_bytes(const ArrayRef& a, std::uint64_t count) {
  const std::uint64_t scalar = static_cast<std::uint64_t>(vtk_scalar_size(a.type));
  if (count > std::numeric_limits<std::uint64_t>::max() / scalar)  // (fuzz/regressions/vtu: a wrapped byte count)
    throw InputError(where(a) + fmt::format("{} values of {} bytes are more than any file holds", count, scalar));
  const std::uint64_t want = count * scalar;
  const std::size_t word = header64_ ? 8 : 4;
  // Source of bytes: base64 text (inline binary, appended base64) or raw appended bytes.
  std::optional<Base64Reader> b64;
  std::optional<ByteCursor> raw;
  if (a.format == ArrayRef::Format::binary) {
    b64.emplace(data_.substr(a.text_begin, a.text_end - a.text_begin), name_, a.text_begin);
  } else {
    if (!appended_begin_) throw InputError(where(a) + "format=\"appended\" but the file has no AppendedData");
    const std::size_t begin = *appended_begin_;
    if (a.offset > appended_end_ - begin)
      throw InputError(where(a) + fmt::format("offset {} is past the end of the appended data", a.offset));
    if (appended_base64_) b64.emplace(data_.substr(begin + a.offset, appended_end_ - begin - a.offset), name_, begin + a.offset);
    else raw.emplace(data_.substr(0, appended_end_), name_, begin + a.offset);
  }
  auto available = [&]() -> std::uint64_t { return b64 ? b64->max_decoded() : raw->remaining(); };
  auto fetch = [&](std::uint64_t n, std::string& out) {
    if (n > available())
      throw InputError(where(a) + fmt::format("needs {} bytes, at most {} remain", n, available()));
    if (b64) b64->read(static_cast<std::size_t>(n), out);
    else out.append(raw->bytes(static_cast<std::size_t>(n)));
  };
  auto header_word = [&](std::string_view what) -> std::uint64_t {
    std::string w;
    fetch(word, w);
    if (word == 8) {
      const VtkValue v = vtk_load(VtkScalar::u64, w.data(), swap_);
      if (v.overflow) throw InputError(where(a) + fmt::format("{} in the block header is too large", what));
      return static_cast<std::uint64_t>(v.i);
    }
    return static_cast<std::uint64_t>(vtk_load(VtkScalar::u32, w.data(), swap_).i);
  };
  std::string out;
  if (!compressed_) {
    const std::uint64_t n = header_word("byte count");
    if (n != want)
      throw InputError(where(a) + fmt::format("block holds {} bytes, {} values of {} bytes need {}", n, count,
                                              vtk_scalar_size(a.type), want));
    fetch(n, out);
    return out;
  }
  // Compressed: [number of blocks][block size][last block size][compressed size of each block].
  const std::uint64_t nblocks = header_word("block count");
  const std::uint64_t block_size = header_word("block size");
  const std::uint64_t last_size = header_word("last block size");
  if (nblocks > available() / word)
    throw InputError(where(a) + fmt::format("header declares {} compressed blocks, more than the data can hold", nblocks));
  std::vector<std::uint64_t> sizes(nblocks);
  std::uint64_t total_compressed = 0;
  for (auto& s : sizes) {
    s = header_word("compressed block size");
    if (s > available())
      throw InputError(where(a) + fmt::format("compressed block of {} bytes is longer than the data", s));
    total_compressed += s;
  }
  const std::uint64_t last = nblocks == 0 ? 0 : (last_size == 0 ? block_size : last_size);
  if (nblocks > 0 && (last > block_size || block_size > (std::uint64_t{1} << 40)))
    throw InputError(where(a) + fmt::format("bad block sizes (block {} bytes, last block {} bytes)", block_size, last_size));
  const std::uint64_t total = nblocks == 0 ? 0 : (nblocks - 1) * block_size + last;
  if (total != want)
    throw InputError(where(a) + fmt::format("compressed blocks hold {} bytes, {} values of {} bytes need {}", total,
                                            count, vtk_scalar_size(a.type), want));
  if (total_compressed > available())
    throw InputError(where(a) + fmt::format("compressed blocks need {} bytes, at most {} remain", total_compressed, available()));
  if (total > zlib_max_ratio * total_compressed + 64 * nblocks)
    throw InputError(where(a) + fmt::format("{} compressed bytes cannot inflate to {} bytes", total_compressed, total));
  out.reserve(static_cast<std::size_t>(total));
  std::string block;
  for (std::uint64_t b = 0; b < nblocks; ++b) {
    const std::size_t at = b64 ? b64->file_offset() : raw->offset();
    block.clear();
    fetch(sizes[b], block);
    zlib_inflate_exact(block, static_cast<std::size_t>(b + 1 == nblocks ? last : block_size), out,
                       at_byte(name_, at) + fmt::format("DataArray '{}': block {}: ", a.name, b));
  }
  return out;
}

template <class T, class Ascii, class Conv>
std::vector<T> VtuReader::values(const ArrayRef& a, std::uint64_t count, Ascii ascii, Conv conv) {
  std::vector<T> v;
  if (a.format == ArrayRef::Format::ascii) {
    TextCursor cur(data_.substr(0, a.text_end), name_, a.text_begin);
    if (count > (cur.remaining() + 1) / 2)
      throw InputError(where(a) + fmt::format("{} values cannot fit in its {} bytes of text", count, cur.remaining()));
    v.resize(count);
    for (auto& x : v) {
      if (cur.at_end()) cur.fail(fmt::format("DataArray '{}': {} values expected, text ends early", a.name, count));
      x = ascii(cur);
    }
    if (!cur.at_end()) cur.fail(fmt::format("DataArray '{}': more than the {} values expected", a.name, count));
    return v;
  }
  const std::string bytes = binary_bytes(a, count);
  const std::size_t size = static_cast<std::size_t>(vtk_scalar_size(a.type));
  v.resize(count);
  for (std::size_t i = 0; i < count; ++i) v[i] = conv(vtk_load(a.type, bytes.data() + i * size, swap_), i);
  return v;
}

std::vector<std::int64_t> VtuReader::ints(const ArrayRef& a, std::uint64_t count) {
  if (vtk_scalar_is_float(a.type)) throw InputError(where(a) + "must be an integer array");
  return values<std::int64_t>(
      a, count, [](TextCursor& c) { return c.integer(); },
      [&](const VtkValue& v, std::size_t i) {
        if (v.overflow) throw InputError(where(a) + fmt::format("value {} too large", i));
        return v.i;
      });
}

std::vector<double> VtuReader::reals(const ArrayRef& a, std::uint64_t count, bool data) {
  // Points must be finite; a data array may hold NaN and infinities (no value, as VTK writes
  // them: "nan", "inf", "-inf" in ASCII).
  return values<double>(
      a, count,
      [&](TextCursor& c) {
        if (!data) return c.real();
        const std::string_view t = c.token();
        if (t == "nan" || t == "-nan" || t == "NaN") return std::numeric_limits<double>::quiet_NaN();
        if (t == "inf" || t == "Infinity") return std::numeric_limits<double>::infinity();
        if (t == "-inf" || t == "-Infinity") return -std::numeric_limits<double>::infinity();
        double v = 0;
        std::string error;
        if (!parse_real(t, v, error)) c.fail(error);
        return v;
      },
      [&](const VtkValue& v, std::size_t i) {
        if (v.overflow) throw InputError(where(a) + fmt::format("value {} too large", i));
        if (!data && !std::isfinite(v.d)) throw InputError(where(a) + fmt::format("value {} is not finite ({})", i, v.d));
        return v.d;
      });
}

void VtuReader::add_reals(const ArrayRef& a, std::uint64_t tuples, std::size_t before, RealArrays& into) {
  if (a.components < 1 || a.components > 64)
    throw InputError(where(a) + fmt::format("{} components (1 to 64 are read)", a.components));
  const std::vector<double> v = reals(a, tuples * static_cast<std::uint64_t>(a.components), true);
  const int comps = static_cast<int>(a.components);
  DataArray& d = into.arrays.try_emplace(a.name, DataArray{comps, {}}).first->second;
  if (d.components != comps)
    throw InputError(where(a) + fmt::format("{} components here, {} in an earlier Piece", a.components, d.components));
  if (++into.pieces[a.name] == 1 && before > 0) return;  // missing from an earlier Piece: dropped
  d.values.insert(d.values.end(), v.begin(), v.end());
}

void VtuReader::read_piece(const PieceRef& p, MeshArrays& m, std::map<std::string, std::vector<std::int64_t>>& data,
                           std::vector<bool>& kept, RealArrays& point_arrays, RealArrays& cell_arrays) {
  const std::string at_piece = at_line(name_, sc_.line_of(p.tag_offset));
  const std::size_t base = m.points.size();
  for (const ArrayRef& a : p.point_data) add_reals(a, p.num_points, base, point_arrays);
  for (const ArrayRef& a : p.cell_data)
    if (a.components != 1 || vtk_scalar_is_float(a.type)) add_reals(a, p.num_cells, kept.size(), cell_arrays);
  if (p.num_points + base >= invalid_index) throw InputError(at_piece + "too many points for this build's indices");
  if (p.num_points > 0) {
    if (!p.points) throw InputError(at_piece + "Piece has points but no <Points> DataArray");
    if (p.points->components != 3)
      throw InputError(where(*p.points) + fmt::format("points need 3 components, not {}", p.points->components));
    const std::vector<double> xyz = reals(*p.points, p.num_points * 3);
    for (std::size_t i = 0; i < p.num_points; ++i) m.points.push_back({xyz[3 * i], xyz[3 * i + 1], xyz[3 * i + 2]});
  }
  if (p.num_cells == 0) return;
  if (!p.connectivity || !p.offsets || !p.types)
    throw InputError(at_piece + "Piece has cells but lacks a connectivity, offsets or types DataArray");
  for (const ArrayRef* a : {&*p.offsets, &*p.types, &*p.connectivity})
    if (a->components != 1) throw InputError(where(*a) + "must have one component");
  const std::vector<std::int64_t> types = ints(*p.types, p.num_cells);
  const std::vector<std::int64_t> offsets = ints(*p.offsets, p.num_cells);
  std::int64_t prev = 0;
  for (std::size_t c = 0; c < offsets.size(); ++c) {
    if (offsets[c] < prev)
      throw InputError(where(*p.offsets) + fmt::format("offset {} of cell {} is smaller than the previous one {}",
                                                       offsets[c], c, prev));
    prev = offsets[c];
  }
  const std::vector<std::int64_t> conn = ints(*p.connectivity, static_cast<std::uint64_t>(prev));
  std::array<index_t, 27> nodes{};  // triquadratic hexahedron at most
  std::int64_t begin = 0;
  const std::string where_types = where(*p.types);  // once: line_of() scans the file
  for (std::size_t c = 0; c < p.num_cells; ++c) {
    const std::string where_cell = where_types + fmt::format("cell {}: ", c);
    const bool linear = linearizer_.enabled();
    check_vtk_cell_type(types[c], where_cell, linear);
    const std::int64_t k = offsets[c] - begin;
    if (k != vtk_file_node_count(types[c], linear))
      throw InputError(where_cell + fmt::format("VTK {} cell must have {} nodes, offsets give {}",
                                                vtk_cell_type_name(types[c]), vtk_file_node_count(types[c], linear), k));
    for (std::int64_t i = 0; i < k; ++i) {
      const std::int64_t v = conn[static_cast<std::size_t>(begin + i)];
      if (v < 0 || static_cast<std::uint64_t>(v) >= p.num_points)
        throw InputError(where(*p.connectivity) + fmt::format("cell {}: node index {} out of range (the piece has {} points)",
                                                              c, v, p.num_points));
      nodes[static_cast<std::size_t>(i)] = static_cast<index_t>(base + static_cast<std::uint64_t>(v));
    }
    kept.push_back(append_vtk_cell(m, types[c], std::span<const index_t>(nodes.data(), static_cast<std::size_t>(k)),
                                   where_cell, &linearizer_));
    begin = offsets[c];
  }
  for (const ArrayRef& a : p.cell_data) {
    if (a.components != 1 || vtk_scalar_is_float(a.type)) continue;  // real arrays: cell_fields (above)
    if (data.count(a.name)) throw InputError(where(a) + "second cell data array of that name in this Piece");
    data[a.name] = ints(a, p.num_cells);
  }
}

MeshArrays VtuReader::run(ReadReport* report) {
  scan();
  MeshArrays m;
  std::vector<bool> kept;
  RealArrays point_arrays, cell_arrays;
  std::map<std::string, std::vector<std::int64_t>> all_data;
  std::set<std::string> names_in_every_piece;
  for (std::size_t i = 0; i < pieces_.size(); ++i) {
    std::map<std::string, std::vector<std::int64_t>> data;
    const std::size_t first_cell = kept.size();
    read_piece(pieces_[i], m, data, kept, point_arrays, cell_arrays);
    std::set<std::string> names;
    for (auto& [k, v] : data) {
      names.insert(k);
      auto& dst = all_data[k];
      dst.resize(first_cell, 0);
      dst.insert(dst.end(), v.begin(), v.end());
    }
    if (i == 0) names_in_every_piece = names;
    else
      std::erase_if(names_in_every_piece, [&](const std::string& k) { return !names.count(k); });
  }
  set_vtk_file_ids(m, kept, "VTU");
  // Arrays missing from some Piece cannot be given to every cell: they are dropped.
  for (const std::string& k : names_in_every_piece) {
    const auto& v = all_data[k];
    std::vector<std::int64_t> out;
    out.reserve(m.num_cells());
    for (std::size_t c = 0; c < kept.size(); ++c)
      if (kept[c]) out.push_back(v[c]);
    m.cell_data[k] = std::move(out);
  }
  for (auto& [k, a] : point_arrays.arrays)
    if (a.values.size() == m.num_points() * static_cast<std::size_t>(a.components)) m.point_data[k] = std::move(a);
  for (auto& [k, a] : cell_arrays.arrays) {
    const auto comps = static_cast<std::size_t>(a.components);
    if (a.values.size() != kept.size() * comps) continue;
    DataArray out{a.components, {}};
    out.values.reserve(m.num_cells() * comps);
    for (std::size_t c = 0; c < kept.size(); ++c)
      if (kept[c]) out.values.insert(out.values.end(), a.values.begin() + c * comps, a.values.begin() + (c + 1) * comps);
    m.cell_fields[k] = std::move(out);
  }
  const ReadReport r = linearizer_.finish(m);  // after the point arrays: they are indexed by file point
  if (report != nullptr) *report = r;
  return m;
}

// ---------------------------------------------------------------------------------------------
// Writer

template <class T>
void append_raw(std::string& buf, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  buf.append(b, sizeof(T));
}

class VtuWriter {
 public:
  VtuWriter(std::ostream& out, bool binary) : out_(out), binary_(binary) {}

  // Writes one DataArray; `emit(buf)` appends the raw values, `text()` writes them as ASCII.
  template <class Raw, class Text>
  void array(std::string_view type, std::string_view name, int components, const Raw& raw, const Text& text) {
    out_ << "        <DataArray type=\"" << type << "\" Name=\"" << xml_escape(name) << '"';
    if (components != 1) out_ << " NumberOfComponents=\"" << components << '"';
    out_ << " format=\"" << (binary_ ? "binary" : "ascii") << "\">\n";
    if (binary_) {
      std::string buf;
      append_raw<std::uint64_t>(buf, 0);
      raw(buf);
      const std::uint64_t n = buf.size() - 8;
      std::memcpy(buf.data(), &n, 8);
      out_ << "          " << base64_encode(buf) << '\n';
    } else {
      text(out_);
    }
    out_ << "        </DataArray>\n";
  }

 private:
  std::ostream& out_;
  bool binary_;
};

}  // namespace

// A real array (point data, cell fields) as Float64, bit for bit in binary, shortest round-trip
// decimal in ASCII.
static void real_array(VtuWriter& w, const std::string& name, const DataArray& a) {
  w.array(
      "Float64", name, a.components,
      [&](std::string& b) {
        for (double x : a.values) append_raw(b, x);
      },
      [&](std::ostream& o) {
        const auto k = static_cast<std::size_t>(a.components);
        for (std::size_t i = 0; i < a.values.size(); i += k) {
          o << "         ";
          for (std::size_t j = 0; j < k; ++j) o << ' ' << format_double(a.values[i + j]);
          o << '\n';
        }
      });
}

MeshArrays parse_vtu(std::string_view data, const std::string& name, const ReadOptions& options, ReadReport* report) {
  return VtuReader(data, name, options).run(report);
}

void format_vtu(std::ostream& out, const MeshArrays& m, bool binary) {
  const std::size_t n = m.num_points(), nc = m.num_cells();
  out << "<?xml version=\"1.0\"?>\n<VTKFile type=\"UnstructuredGrid\" version=\"1.0\" byte_order=\""
      << (host_is_little ? "LittleEndian" : "BigEndian") << "\" header_type=\"UInt64\">\n"
      << "  <UnstructuredGrid>\n    <Piece NumberOfPoints=\"" << n << "\" NumberOfCells=\"" << nc << "\">\n";
  VtuWriter w(out, binary);
  if (!m.cell_data.empty() || !m.cell_fields.empty()) {
    out << "      <CellData>\n";
    for (const auto& entry : m.cell_data) {
      // Not a structured binding: clang before 16 cannot capture one in the lambdas below.
      const std::string& key = entry.first;
      const std::vector<std::int64_t>& values = entry.second;
      const bool narrow = std::all_of(values.begin(), values.end(), [](std::int64_t x) {
        return x >= std::numeric_limits<std::int32_t>::min() && x <= std::numeric_limits<std::int32_t>::max();
      });
      w.array(
          narrow ? "Int32" : "Int64", key, 1,
          [&](std::string& b) {
            for (std::int64_t v : values) {
              if (narrow) append_raw(b, static_cast<std::int32_t>(v));
              else append_raw(b, v);
            }
          },
          [&](std::ostream& o) {
            for (std::int64_t v : values) o << "          " << v << '\n';
          });
    }
    for (const auto& entry : m.cell_fields) real_array(w, entry.first, entry.second);
    out << "      </CellData>\n";
  }
  if (!m.point_data.empty()) {
    out << "      <PointData>\n";
    for (const auto& entry : m.point_data) real_array(w, entry.first, entry.second);
    out << "      </PointData>\n";
  }
  out << "      <Points>\n";
  w.array(
      "Float64", "Points", 3,
      [&](std::string& b) {
        for (const auto& p : m.points)
          for (double x : p) append_raw(b, x);
      },
      [&](std::ostream& o) {
        for (const auto& p : m.points)
          o << "          " << format_double(p[0]) << ' ' << format_double(p[1]) << ' ' << format_double(p[2]) << '\n';
      });
  out << "      </Points>\n      <Cells>\n";
  std::array<index_t, 8> nodes{};
  w.array(
      "Int64", "connectivity", 1,
      [&](std::string& b) {
        for (std::size_t c = 0; c < nc; ++c) {
          const int k = vtk_cell_nodes(m, c, nodes);
          for (int i = 0; i < k; ++i) append_raw(b, static_cast<std::int64_t>(nodes[i]));
        }
      },
      [&](std::ostream& o) {
        for (std::size_t c = 0; c < nc; ++c) {
          const int k = vtk_cell_nodes(m, c, nodes);
          o << "         ";
          for (int i = 0; i < k; ++i) o << ' ' << nodes[i];
          o << '\n';
        }
      });
  w.array(
      "Int64", "offsets", 1,
      [&](std::string& b) {
        for (std::size_t c = 0; c < nc; ++c) append_raw(b, static_cast<std::int64_t>(m.offsets[c + 1]));
      },
      [&](std::ostream& o) {
        for (std::size_t c = 0; c < nc; ++c) o << "          " << m.offsets[c + 1] << '\n';
      });
  w.array(
      "UInt8", "types", 1,
      [&](std::string& b) {
        for (CellType t : m.cell_types) append_raw(b, static_cast<std::uint8_t>(vtk_type_id(t)));
      },
      [&](std::ostream& o) {
        for (CellType t : m.cell_types) o << "          " << vtk_type_id(t) << '\n';
      });
  out << "      </Cells>\n    </Piece>\n  </UnstructuredGrid>\n</VTKFile>\n";
}

}  // namespace nhmd::io
