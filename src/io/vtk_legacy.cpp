// Legacy VTK (.vtk), DATASET UNSTRUCTURED_GRID only.
// Writes version 4.2 (Gmsh cannot read 5.1): ASCII or binary (big-endian, as the format says),
// POINTS as double, CELLS "n size" + CELL_TYPES, integer cell data as SCALARS <name> int 1
// (vtktypeint64 if a value does not fit in 32 bits).
// Reads 4.2 (CELLS with counts) and 5.1 (CELLS with OFFSETS/CONNECTIVITY arrays), ASCII and
// binary, any numeric array type; integer one-component cell data from SCALARS, GLOBAL_IDS,
// PEDIGREE_IDS and FIELD arrays goes into MeshArrays::cell_data; everything else (point data,
// vectors, float arrays, METADATA, lookup tables) is skipped. Cell types: see vtk_cells.hpp
// (VTK_VERTEX cells are dropped together with their cell data).
#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <limits>
#include <optional>
#include <ostream>
#include <vector>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "io/vtk_cells.hpp"
#include "io/vtk_scalar.hpp"

namespace nhmd::io {
namespace {

constexpr bool host_is_little = std::endian::native == std::endian::little;

std::string upper(std::string_view s) {
  std::string u(s);
  for (char& c : u) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return u;
}

std::vector<std::string_view> split(std::string_view line) {
  std::vector<std::string_view> t;
  std::size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    std::size_t b = i;
    while (i < line.size() && !std::isspace(static_cast<unsigned char>(line[i]))) ++i;
    if (i > b) t.push_back(line.substr(b, i - b));
  }
  return t;
}

bool is_keyword(std::string_view t) {
  static constexpr std::string_view kws[] = {
      "DATASET", "POINTS", "CELLS", "CELL_TYPES", "CELL_DATA", "POINT_DATA", "FIELD", "SCALARS", "VECTORS",
      "NORMALS", "TENSORS", "TENSORS6", "TEXTURE_COORDINATES", "COLOR_SCALARS", "LOOKUP_TABLE", "GLOBAL_IDS",
      "PEDIGREE_IDS", "METADATA"};
  const std::string u = upper(t);
  return std::find(std::begin(kws), std::end(kws), u) != std::end(kws);
}

enum class Section { none, cell_data, point_data };

class LegacyReader {
 public:
  LegacyReader(std::string_view data, const std::string& name, const ReadOptions& options)
      : data_(data), name_(name), cur_(data, name), linearizer_(options) {}
  MeshArrays run(ReadReport* report);

 private:
  // --- value blocks: `count` values of type `type`, ASCII tokens or binary big-endian ---
  void begin_block(std::uint64_t count, VtkScalar type, std::string_view what);
  [[nodiscard]] std::int64_t next_int();
  [[nodiscard]] double next_real();
  void skip_value();
  void end_block();
  [[noreturn]] void fail_value(const std::string& message) const;

  [[nodiscard]] std::uint64_t count_arg(std::string_view t, std::string_view what) const;
  [[nodiscard]] VtkScalar type_arg(std::string_view t) const;
  [[noreturn]] void fail_header(const std::string& message) const {
    throw InputError(at_line(name_, header_line_) + message);
  }

  void read_points(const std::vector<std::string_view>& args);
  void read_cells(const std::vector<std::string_view>& args);
  void read_cell_types(const std::vector<std::string_view>& args);
  void read_attribute(const std::string& kw, const std::vector<std::string_view>& args);
  void read_field(const std::vector<std::string_view>& args);
  void skip_metadata();
  void skip_unknown(std::string_view kw);
  void keep_cell_data(const std::string& name, std::uint64_t tuples, int components, VtkScalar type);
  MeshArrays assemble();

  std::string_view data_;
  std::string name_;
  TextCursor cur_;
  Linearizer linearizer_;
  bool binary_ = false;
  std::uint64_t header_line_ = 1;
  Section section_ = Section::none;
  std::uint64_t section_count_ = 0;

  // current value block
  VtkScalar type_ = VtkScalar::i32;
  std::size_t byte_pos_ = 0;   // binary: offset of the next value
  std::size_t value_at_ = 0;   // binary: offset of the last value read (for messages)
  std::uint64_t left_ = 0;     // values left in the block

  // what the file holds
  bool have_points_ = false, have_cells_ = false, have_types_ = false;
  std::vector<std::array<double, 3>> points_;
  std::vector<std::int64_t> cell_offsets_{0};  // into cell_nodes_, per cell
  std::vector<index_t> cell_nodes_;
  std::vector<std::int64_t> cell_types_;
  std::uint64_t cells_line_ = 0, types_line_ = 0;
  std::map<std::string, std::vector<std::int64_t>> cell_data_;
};

void LegacyReader::fail_value(const std::string& message) const {
  if (binary_) throw InputError(at_byte(name_, value_at_) + message);
  cur_.fail(message);
}

std::uint64_t LegacyReader::count_arg(std::string_view t, std::string_view what) const {
  std::uint64_t v = 0;
  std::size_t i = 0;
  if (t.empty()) fail_header(fmt::format("missing {}", what));
  for (; i < t.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(t[i])) || v > (std::uint64_t{1} << 50))
      fail_header(fmt::format("{} must be a non-negative integer, found '{}'", what, t));
    v = v * 10 + static_cast<std::uint64_t>(t[i] - '0');
  }
  return v;
}

VtkScalar LegacyReader::type_arg(std::string_view t) const {
  auto s = vtk_scalar_from_legacy(t);
  if (!s) fail_header(fmt::format("unsupported data type '{}'", t));
  return *s;
}

void LegacyReader::begin_block(std::uint64_t count, VtkScalar type, std::string_view what) {
  type_ = type;
  left_ = count;
  if (binary_) {
    byte_pos_ = cur_.offset();
    const std::uint64_t rem = data_.size() - byte_pos_;
    if (count > rem / static_cast<std::uint64_t>(vtk_scalar_size(type)))
      throw InputError(at_byte(name_, byte_pos_) + fmt::format("{}: {} values of {} bytes cannot fit in the {} bytes that remain",
                                                                 what, count, vtk_scalar_size(type), rem));
  } else {
    // Each ASCII value takes at least one character and one separator.
    const std::uint64_t rem = cur_.remaining();
    if (count > (rem + 1) / 2)
      fail_header(fmt::format("{}: {} values cannot fit in the {} bytes that remain", what, count, rem));
  }
}

std::int64_t LegacyReader::next_int() {
  --left_;
  if (!binary_) return cur_.integer();
  value_at_ = byte_pos_;
  const VtkValue v = vtk_load(type_, data_.data() + byte_pos_, host_is_little);
  byte_pos_ += static_cast<std::size_t>(vtk_scalar_size(type_));
  if (v.overflow) fail_value("integer value too large");
  if (v.is_float) {
    if (!(v.d == std::floor(v.d)) || std::fabs(v.d) > 9.0e15) fail_value(fmt::format("expected an integer, found {}", v.d));
    return static_cast<std::int64_t>(v.d);
  }
  return v.i;
}

double LegacyReader::next_real() {
  --left_;
  if (!binary_) return cur_.real();
  value_at_ = byte_pos_;
  const VtkValue v = vtk_load(type_, data_.data() + byte_pos_, host_is_little);
  byte_pos_ += static_cast<std::size_t>(vtk_scalar_size(type_));
  if (v.overflow) fail_value("integer value too large");
  if (!std::isfinite(v.d)) fail_value(fmt::format("coordinate is not finite ({})", v.d));
  return v.d;
}

void LegacyReader::skip_value() {
  --left_;
  if (binary_) byte_pos_ += static_cast<std::size_t>(vtk_scalar_size(type_));
  else (void)cur_.token();
}

void LegacyReader::end_block() {
  if (binary_) cur_.seek(byte_pos_);
}

void LegacyReader::read_points(const std::vector<std::string_view>& args) {
  if (have_points_) fail_header("second POINTS section");
  if (args.size() < 2) fail_header("POINTS needs a count and a data type");
  const std::uint64_t n = count_arg(args[0], "POINTS count");
  const VtkScalar t = type_arg(args[1]);
  if (n >= invalid_index) fail_header(fmt::format("POINTS count {} too large for this build's indices", n));
  begin_block(n * 3, t, "POINTS");
  points_.resize(n);
  for (auto& p : points_)
    for (double& x : p) x = next_real();
  end_block();
  have_points_ = true;
}

void LegacyReader::read_cells(const std::vector<std::string_view>& args) {
  if (have_cells_) fail_header("second CELLS section");
  if (args.size() < 2) fail_header("CELLS needs two counts");
  cells_line_ = header_line_;
  const std::uint64_t a = count_arg(args[0], "CELLS count");
  const std::uint64_t b = count_arg(args[1], "CELLS size");
  const std::int64_t max_node = have_points_ ? static_cast<std::int64_t>(points_.size()) - 1
                                             : static_cast<std::int64_t>(invalid_index) - 1;
  auto node = [&](std::int64_t v) {
    if (v < 0 || v > max_node)
      fail_value(have_points_ ? fmt::format("node index {} out of range (the file has {} points)", v, points_.size())
                              : fmt::format("node index {} out of range", v));
    return static_cast<index_t>(v);
  };
  if (upper(cur_.peek_token()) == "OFFSETS") {
    // 5.1: CELLS <number of offsets = cells + 1> <connectivity size>, then two typed arrays.
    (void)cur_.token();
    header_line_ = cur_.line();
    const auto oargs = split(cur_.rest_of_line());
    if (oargs.empty()) fail_header("OFFSETS needs a data type");
    const VtkScalar ot = type_arg(oargs[0]);
    if (vtk_scalar_is_float(ot)) fail_header("OFFSETS must be an integer array");
    begin_block(a, ot, "OFFSETS");
    cell_offsets_.clear();
    cell_offsets_.reserve(a);
    for (std::uint64_t i = 0; i < a; ++i) {
      const std::int64_t o = next_int();
      const std::int64_t prev = cell_offsets_.empty() ? 0 : cell_offsets_.back();
      if ((i == 0 && o != 0) || o < prev || static_cast<std::uint64_t>(o) > b)
        fail_value(fmt::format("offset {} (entry {}) must be non-decreasing from 0 up to the connectivity size {}", o, i, b));
      cell_offsets_.push_back(o);
    }
    if (a > 0 && static_cast<std::uint64_t>(cell_offsets_.back()) != b)
      fail_value(fmt::format("last offset {} differs from the connectivity size {}", cell_offsets_.back(), b));
    if (a == 0) cell_offsets_.push_back(0);
    end_block();
    const std::string kw = upper(cur_.token());
    header_line_ = cur_.line();
    if (kw != "CONNECTIVITY") fail_header(fmt::format("expected CONNECTIVITY after OFFSETS, found '{}'", kw));
    const auto cargs = split(cur_.rest_of_line());
    if (cargs.empty()) fail_header("CONNECTIVITY needs a data type");
    const VtkScalar ct = type_arg(cargs[0]);
    if (vtk_scalar_is_float(ct)) fail_header("CONNECTIVITY must be an integer array");
    begin_block(b, ct, "CONNECTIVITY");
    cell_nodes_.resize(b);
    for (auto& v : cell_nodes_) v = node(next_int());
    end_block();
  } else {
    // 4.2: CELLS <cells> <size = cells + total nodes>, then per cell: k i_1 .. i_k (int).
    if (a > b) fail_header(fmt::format("CELLS size {} is smaller than the cell count {}", b, a));
    begin_block(b, VtkScalar::i32, "CELLS");
    cell_offsets_.reserve(a + 1);
    cell_nodes_.reserve(b - a);
    std::uint64_t used = 0;
    for (std::uint64_t c = 0; c < a; ++c) {
      const std::int64_t k = next_int();
      ++used;
      if (k < 0 || static_cast<std::uint64_t>(k) > b - used)
        fail_value(fmt::format("cell {}: node count {} does not fit in the declared CELLS size {}", c, k, b));
      for (std::int64_t i = 0; i < k; ++i) cell_nodes_.push_back(node(next_int()));
      used += static_cast<std::uint64_t>(k);
      cell_offsets_.push_back(static_cast<std::int64_t>(cell_nodes_.size()));
    }
    if (used != b) fail_header(fmt::format("CELLS size {} differs from the {} values its {} cells use", b, used, a));
    end_block();
  }
  have_cells_ = true;
}

void LegacyReader::read_cell_types(const std::vector<std::string_view>& args) {
  if (have_types_) fail_header("second CELL_TYPES section");
  if (args.empty()) fail_header("CELL_TYPES needs a count");
  types_line_ = header_line_;
  const std::uint64_t n = count_arg(args[0], "CELL_TYPES count");
  begin_block(n, VtkScalar::i32, "CELL_TYPES");
  cell_types_.resize(n);
  for (std::uint64_t c = 0; c < n; ++c) {
    cell_types_[c] = next_int();
    if (vtk_file_node_count(cell_types_[c], linearizer_.enabled()) < 0) {
      try {
        check_vtk_cell_type(cell_types_[c], fmt::format("cell {}: ", c), linearizer_.enabled());
      } catch (const InputError& e) {
        fail_value(e.what());
      }
    }
  }
  end_block();
  have_types_ = true;
}

void LegacyReader::keep_cell_data(const std::string& name, std::uint64_t tuples, int components, VtkScalar type) {
  const bool keep = section_ == Section::cell_data && components == 1 && !vtk_scalar_is_float(type);
  begin_block(tuples * static_cast<std::uint64_t>(components), type, name);
  if (keep) {
    if (cell_data_.count(name)) fail_header(fmt::format("second cell data array named '{}'", name));
    auto& values = cell_data_[name];
    values.resize(tuples);
    for (auto& v : values) v = next_int();
  } else {
    while (left_ > 0) skip_value();
  }
  end_block();
}

void LegacyReader::read_attribute(const std::string& kw, const std::vector<std::string_view>& args) {
  if (section_ == Section::none) fail_header(fmt::format("{} outside CELL_DATA or POINT_DATA", kw));
  const std::uint64_t n = section_count_;
  auto arg = [&](std::size_t i, std::string_view what) {
    if (args.size() <= i) fail_header(fmt::format("{} needs {}", kw, what));
    return args[i];
  };
  if (kw == "SCALARS") {
    const std::string name = vtk_decode_name(arg(0, "a name"));
    const VtkScalar t = type_arg(arg(1, "a data type"));
    const std::uint64_t comps = args.size() > 2 ? count_arg(args[2], "component count") : 1;
    if (comps < 1 || comps > 4) fail_header(fmt::format("SCALARS component count {} not in 1..4", comps));
    if (upper(cur_.peek_token()) == "LOOKUP_TABLE") {
      (void)cur_.token();
      (void)cur_.rest_of_line();
    }
    keep_cell_data(name, n, static_cast<int>(comps), t);
  } else if (kw == "GLOBAL_IDS" || kw == "PEDIGREE_IDS") {
    keep_cell_data(vtk_decode_name(arg(0, "a name")), n, 1, type_arg(arg(1, "a data type")));
  } else if (kw == "VECTORS" || kw == "NORMALS" || kw == "TENSORS" || kw == "TENSORS6") {
    const int comps = kw == "TENSORS" ? 9 : kw == "TENSORS6" ? 6 : 3;
    (void)arg(0, "a name");
    begin_block(n * comps, type_arg(arg(1, "a data type")), kw);
    while (left_ > 0) skip_value();
    end_block();
  } else if (kw == "TEXTURE_COORDINATES") {
    (void)arg(0, "a name");
    const std::uint64_t dim = count_arg(arg(1, "a dimension"), "dimension");
    if (dim < 1 || dim > 3) fail_header(fmt::format("TEXTURE_COORDINATES dimension {} not in 1..3", dim));
    begin_block(n * dim, type_arg(arg(2, "a data type")), kw);
    while (left_ > 0) skip_value();
    end_block();
  } else if (kw == "COLOR_SCALARS") {
    (void)arg(0, "a name");
    const std::uint64_t comps = count_arg(arg(1, "a component count"), "component count");
    if (comps > 4) fail_header(fmt::format("COLOR_SCALARS component count {} not in 1..4", comps));
    // ASCII: floats in [0,1]; binary: unsigned char.
    begin_block(n * comps, binary_ ? VtkScalar::u8 : VtkScalar::f32, kw);
    while (left_ > 0) skip_value();
    end_block();
  } else if (kw == "LOOKUP_TABLE") {
    (void)arg(0, "a name");
    const std::uint64_t size = count_arg(arg(1, "a size"), "table size");
    begin_block(size * 4, binary_ ? VtkScalar::u8 : VtkScalar::f32, kw);
    while (left_ > 0) skip_value();
    end_block();
  }
}

void LegacyReader::read_field(const std::vector<std::string_view>& args) {
  if (args.size() < 2) fail_header("FIELD needs a name and an array count");
  const std::uint64_t arrays = count_arg(args[1], "FIELD array count");
  if (arrays > cur_.remaining()) fail_header(fmt::format("FIELD declares {} arrays, more than the file can hold", arrays));
  const Section outer = section_;
  for (std::uint64_t a = 0; a < arrays; ++a) {
    std::string_view first = cur_.token();
    header_line_ = cur_.line();
    if (upper(first) == "METADATA") {  // 5.1 writes it after an array
      skip_metadata();
      first = cur_.token();
      header_line_ = cur_.line();
    }
    const auto rest = split(cur_.rest_of_line());
    if (upper(first) == "NULL_ARRAY") continue;
    if (rest.size() < 3) fail_header("FIELD array needs: name components tuples type");
    const std::uint64_t comps = count_arg(rest[0], "component count");
    const std::uint64_t tuples = count_arg(rest[1], "tuple count");
    if (upper(rest[2]) == "STRING" || upper(rest[2]) == "UTF8_STRING" || upper(rest[2]) == "BIT")
      fail_header(fmt::format("FIELD array of type '{}' is not supported", rest[2]));
    const VtkScalar t = type_arg(rest[2]);
    if (comps < 1 || comps > 1024) fail_header(fmt::format("FIELD component count {} not in 1..1024", comps));
    // An array of one value per cell inside CELL_DATA is cell data; anything else is skipped.
    section_ = (outer == Section::cell_data && tuples == section_count_) ? Section::cell_data : Section::point_data;
    keep_cell_data(vtk_decode_name(first), tuples, static_cast<int>(comps), t);
  }
  section_ = outer;
}

void LegacyReader::skip_metadata() {
  // METADATA, then INFORMATION/COMPONENT_NAMES lines, ended by an empty line (or a keyword).
  (void)cur_.rest_of_line();
  while (cur_.remaining() > 0) {
    const std::size_t at = cur_.offset();
    const std::string_view l = cur_.rest_of_line();
    if (l.empty()) return;
    const auto t = split(l);
    if (!t.empty() && is_keyword(t[0]) && upper(t[0]) != "METADATA") {
      cur_ = TextCursor(data_, name_, at);  // give the keyword back
      return;
    }
  }
}

void LegacyReader::skip_unknown(std::string_view kw) {
  if (binary_)
    fail_header(fmt::format("unknown section '{}': cannot skip it in a binary file", kw));
  // ASCII: skip tokens up to the next keyword this reader knows.
  while (!cur_.at_end()) {
    if (is_keyword(cur_.peek_token())) return;
    (void)cur_.token();
  }
}

MeshArrays LegacyReader::assemble() {
  if (!have_points_) throw InputError(fmt::format("{}: no POINTS section", name_));
  MeshArrays m;
  m.points = std::move(points_);
  const std::size_t ncells = have_cells_ ? cell_offsets_.size() - 1 : 0;
  if (have_cells_ && !have_types_) throw InputError(at_line(name_, cells_line_) + "CELLS without CELL_TYPES");
  if (!have_cells_ && have_types_ && !cell_types_.empty())
    throw InputError(at_line(name_, types_line_) + "CELL_TYPES without CELLS");
  if (have_types_ && cell_types_.size() != ncells)
    throw InputError(at_line(name_, types_line_) +
                     fmt::format("CELL_TYPES count {} differs from the {} cells of CELLS", cell_types_.size(), ncells));
  std::vector<bool> kept(ncells, false);
  m.offsets.reserve(ncells + 1);
  m.connectivity.reserve(cell_nodes_.size());
  for (std::size_t c = 0; c < ncells; ++c) {
    const std::span<const index_t> nodes(cell_nodes_.data() + cell_offsets_[c],
                                         static_cast<std::size_t>(cell_offsets_[c + 1] - cell_offsets_[c]));
    for (index_t v : nodes)
      if (v >= m.points.size())
        throw InputError(at_line(name_, cells_line_) +
                         fmt::format("cell {}: node index {} out of range (the file has {} points)", c, v, m.points.size()));
    kept[c] = append_vtk_cell(m, cell_types_[c], nodes, at_line(name_, cells_line_) + fmt::format("cell {}: ", c),
                              &linearizer_);
  }
  set_vtk_file_ids(m, kept, "VTK");
  for (auto& [key, values] : cell_data_) {
    if (values.size() != ncells)
      throw InputError(fmt::format("{}: cell data '{}' has {} values for {} cells", name_, key, values.size(), ncells));
    std::vector<std::int64_t> v;
    v.reserve(m.num_cells());
    for (std::size_t c = 0; c < ncells; ++c)
      if (kept[c]) v.push_back(values[c]);
    m.cell_data[key] = std::move(v);
  }
  return m;
}

MeshArrays LegacyReader::run(ReadReport* report) {
  const std::string_view first = cur_.rest_of_line();
  const std::string magic = "# vtk datafile version";
  std::string lower(first.substr(0, std::min(first.size(), magic.size())));
  for (char& c : lower) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (lower != magic) throw InputError(at_line(name_, 1) + "not a legacy VTK file (no '# vtk DataFile Version' line)");
  const auto vt = split(first.substr(magic.size()));
  double version = 0;
  if (vt.empty() || std::sscanf(std::string(vt[0]).c_str(), "%lf", &version) != 1 || version < 1 || version >= 6)
    throw InputError(at_line(name_, 1) + fmt::format("unsupported legacy VTK version '{}'", vt.empty() ? "" : vt[0]));
  if (cur_.remaining() == 0) throw InputError(at_line(name_, 2) + "unexpected end of file (no title line)");
  (void)cur_.rest_of_line();  // title
  header_line_ = cur_.line();
  const std::string fmt_kw = upper(cur_.token());
  if (fmt_kw == "BINARY") binary_ = true;
  else if (fmt_kw != "ASCII") cur_.fail(fmt::format("expected ASCII or BINARY, found '{}'", fmt_kw));
  (void)cur_.rest_of_line();
  bool have_dataset = false;
  while (!cur_.at_end()) {
    const std::string kw = upper(cur_.token());
    header_line_ = cur_.line();
    if (kw == "METADATA") {
      skip_metadata();
      continue;
    }
    const std::string_view line = cur_.rest_of_line();
    const auto args = split(line);
    if (kw == "DATASET") {
      if (args.empty() || upper(args[0]) != "UNSTRUCTURED_GRID")
        fail_header(fmt::format("DATASET {} is not supported: nhmd reads UNSTRUCTURED_GRID", args.empty() ? "" : args[0]));
      have_dataset = true;
    } else if (kw == "POINTS") {
      read_points(args);
    } else if (kw == "CELLS") {
      read_cells(args);
    } else if (kw == "CELL_TYPES") {
      read_cell_types(args);
    } else if (kw == "CELL_DATA" || kw == "POINT_DATA") {
      if (args.empty()) fail_header(fmt::format("{} needs a count", kw));
      section_ = kw == "CELL_DATA" ? Section::cell_data : Section::point_data;
      section_count_ = count_arg(args[0], kw + " count");
    } else if (kw == "FIELD") {
      read_field(args);
    } else if (is_keyword(kw)) {
      read_attribute(kw, args);
    } else {
      skip_unknown(kw);
    }
  }
  if (!have_dataset) throw InputError(fmt::format("{}: no DATASET line", name_));
  MeshArrays m = assemble();
  const ReadReport r = linearizer_.finish(m);
  if (report != nullptr) *report = r;
  return m;
}

// ---------------------------------------------------------------------------------------------
// Writer

template <class T>
void put_be(std::ostream& out, T v) {
  unsigned char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (host_is_little) std::reverse(b, b + sizeof(T));
  out.write(reinterpret_cast<const char*>(b), sizeof(T));
}

bool fits_int32(const std::vector<std::int64_t>& v) {
  return std::all_of(v.begin(), v.end(), [](std::int64_t x) {
    return x >= std::numeric_limits<std::int32_t>::min() && x <= std::numeric_limits<std::int32_t>::max();
  });
}

}  // namespace

MeshArrays parse_vtk(std::string_view data, const std::string& name, const ReadOptions& options, ReadReport* report) {
  return LegacyReader(data, name, options).run(report);
}

void format_vtk(std::ostream& out, const MeshArrays& m, bool binary) {
  const std::size_t n = m.num_points(), nc = m.num_cells();
  const std::uint64_t size = nc + m.connectivity.size();
  if (size > static_cast<std::uint64_t>(std::numeric_limits<std::int32_t>::max()))
    throw UsageError(fmt::format("mesh too large for legacy VTK 4.2 (CELLS size {} exceeds 32 bits): write .vtu", size));
  out << "# vtk DataFile Version 4.2\nnhmd\n" << (binary ? "BINARY" : "ASCII") << "\nDATASET UNSTRUCTURED_GRID\n";
  out << "POINTS " << n << " double\n";
  if (binary) {
    for (const auto& p : m.points)
      for (double x : p) put_be(out, x);
    out << '\n';
  } else {
    for (const auto& p : m.points) out << format_double(p[0]) << ' ' << format_double(p[1]) << ' ' << format_double(p[2]) << '\n';
  }
  out << "CELLS " << nc << ' ' << size << '\n';
  std::array<index_t, 8> nodes{};
  for (std::size_t c = 0; c < nc; ++c) {
    const int k = vtk_cell_nodes(m, c, nodes);
    if (binary) {
      put_be(out, static_cast<std::int32_t>(k));
      for (int i = 0; i < k; ++i) put_be(out, static_cast<std::int32_t>(nodes[i]));
    } else {
      out << k;
      for (int i = 0; i < k; ++i) out << ' ' << nodes[i];
      out << '\n';
    }
  }
  if (binary) out << '\n';
  out << "CELL_TYPES " << nc << '\n';
  for (std::size_t c = 0; c < nc; ++c) {
    if (binary) put_be(out, static_cast<std::int32_t>(vtk_type_id(m.cell_types[c])));
    else out << vtk_type_id(m.cell_types[c]) << '\n';
  }
  if (binary) out << '\n';
  if (m.cell_data.empty()) return;
  out << "CELL_DATA " << nc << '\n';
  for (const auto& [key, values] : m.cell_data) {
    const bool narrow = fits_int32(values);
    out << "SCALARS " << vtk_encode_name(key) << (narrow ? " int" : " vtktypeint64") << " 1\nLOOKUP_TABLE default\n";
    for (std::int64_t v : values) {
      if (binary && narrow) put_be(out, static_cast<std::int32_t>(v));
      else if (binary) put_be(out, v);
      else out << v << '\n';
    }
    if (binary) out << '\n';
  }
}

}  // namespace nhmd::io
