// TetGen's .node/.ele/.face files (TetGen 1.5 manual, section 5.2), read and written.
// Reading: any of FILE.node, FILE.ele, FILE.face names the mesh FILE: FILE.node is required,
// FILE.ele and FILE.face are read where they exist (the one named must). Cells: the
// tetrahedra of .ele in file order, then the triangles of .face (TetGen writes the boundary
// faces there). Numbering: the first index of each file sets its base (0 or 1, as TetGen's -z
// says); the indices must then run consecutively, and .ele/.face node references use the base of
// .node. Kept: .node attributes as the point array "tetgen:attribute" (one component each) and
// its boundary markers as the point array "tetgen:boundary_marker"; the .ele region attribute
// (the first one) as the integer cell array "tetgen:region" (0 on faces) where it is integral,
// else as a real cell array; further .ele attributes as "tetgen:attribute" (NaN on faces); the
// .face markers as the integer cell array "tetgen:boundary_marker" (0 on tetrahedra). Second-order
// .ele (10 nodes, -o2) and .face (6 nodes) with ReadOptions::linear (io/high_order.hpp), refused without it.
// '#' starts a comment to the end of the line; blank lines are skipped.
// Writing (FILE.ele, .node or .face names FILE): FILE.node, FILE.ele when the mesh has
// tetrahedra, FILE.face when it has triangles, 1-based, with the same arrays where the mesh has
// them; other cell types are a usage error. Each file is written atomically (not the set); an
// existing FILE.ele or FILE.face that the mesh has no cells for is removed.
#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <limits>
#include <string>
#include <vector>

#include "io/file_util.hpp"
#include "io/high_order.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

// The lines of a file as tokens, comments and blank lines dropped.
class Lines {
 public:
  Lines(std::string data, std::string name) : data_(std::move(data)), name_(std::move(name)) {}
  /// Tokens of the next non-empty line; InputError at the end of the file.
  std::vector<std::string_view> next(std::string_view what) {
    while (pos_ < data_.size()) {
      std::size_t end = data_.find('\n', pos_);
      if (end == std::string::npos) end = data_.size();
      std::string_view line(data_.data() + pos_, end - pos_);
      pos_ = end + 1;
      ++line_;
      if (const std::size_t c = line.find('#'); c != std::string_view::npos) line = line.substr(0, c);
      std::vector<std::string_view> t;
      std::size_t i = 0;
      while (i < line.size()) {
        while (i < line.size() && (line[i] == ' ' || line[i] == '\t' || line[i] == '\r' || line[i] == ',')) ++i;
        const std::size_t s = i;
        while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '\r' && line[i] != ',') ++i;
        if (i > s) t.push_back(line.substr(s, i - s));
      }
      if (!t.empty()) return t;
    }
    throw InputError(fmt::format("{}: unexpected end of file: expected {}", name_, what));
  }
  [[noreturn]] void fail(const std::string& message) const { throw InputError(at_line(name_, line_) + message); }
  std::int64_t integer(std::string_view t, std::string_view what) const {
    std::int64_t v = 0;
    std::string error;
    if (!parse_integer(t, v, error)) fail(fmt::format("{}: {}", what, error));
    return v;
  }
  double real(std::string_view t, std::string_view what) const {
    double v = 0;
    std::string error;
    if (!parse_real(t, v, error)) fail(fmt::format("{}: {}", what, error));
    return v;
  }
  std::int64_t count(std::string_view t, std::string_view what, std::size_t min_bytes_each) const {
    const std::int64_t n = integer(t, what);
    if (n < 0) fail(fmt::format("negative {}: {}", what, n));
    if (static_cast<std::uint64_t>(n) > (data_.size() - std::min(pos_, data_.size())) / min_bytes_each + 1)
      fail(fmt::format("{} {} cannot fit in the rest of the file", what, n));
    return n;
  }
  /// The index of entry `i` of a section: sets the base at i = 0 (0 or 1), checks it after.
  void index(std::string_view t, std::int64_t i, std::int64_t& base, std::string_view what) const {
    const std::int64_t v = integer(t, what);
    if (i == 0) {
      if (v != 0 && v != 1) fail(fmt::format("the first {} is numbered {}: TetGen numbers from 0 or 1", what, v));
      base = v;
    } else if (v != base + i) {
      fail(fmt::format("{} numbered {}, expected {} (TetGen numbers them consecutively)", what, v, base + i));
    }
  }
  const std::string& name() const { return name_; }

 private:
  std::string data_;
  std::string name_;
  std::size_t pos_ = 0;
  std::uint64_t line_ = 0;
};

bool integral(double v) { return v == std::floor(v) && std::fabs(v) < 9.0e15; }

struct TetgenFiles {
  std::string base, node, ele, face;
};

TetgenFiles files_of(const std::string& path) {
  const std::string ext = extension_of(path);
  TetgenFiles f;
  f.base = path.substr(0, path.size() - ext.size() - 1);
  f.node = f.base + ".node";
  f.ele = f.base + ".ele";
  f.face = f.base + ".face";
  return f;
}

}  // namespace

MeshArrays read_tetgen(const std::string& path, const ReadOptions& options, ReadReport* report) {
  const TetgenFiles files = files_of(path);
  const std::string ext = extension_of(path);
  namespace fs = std::filesystem;
  if (!fs::is_regular_file(files.node))
    throw InputError(fmt::format("{}: TetGen mesh without its .node file ({} not found)", path, files.node));
  MeshArrays m;
  Linearizer linearizer(options);
  std::int64_t node_base = 0;
  {
    Lines in(read_file_bytes(files.node), files.node);
    const auto h = in.next("the .node header (points, dimension, attributes, boundary markers)");
    if (h.size() < 2) in.fail("the .node header needs at least the number of points and the dimension");
    const std::int64_t n = in.count(h[0], "number of points", 8);
    const std::int64_t dim = in.integer(h[1], "dimension");
    if (dim != 3) in.fail(fmt::format("dimension {}: nhmd reads TetGen's 3D .node files (dimension 3)", dim));
    const std::int64_t nattr = h.size() > 2 ? in.count(h[2], "number of attributes", 1) : 0;
    const std::int64_t nmark = h.size() > 3 ? in.integer(h[3], "boundary marker flag") : 0;
    if (nmark != 0 && nmark != 1) in.fail(fmt::format("boundary marker flag {} (0 or 1)", nmark));
    if (nattr > 1024) in.fail(fmt::format("{} attributes per point (at most 1024)", nattr));
    m.points.reserve(static_cast<std::size_t>(n));
    std::vector<double> attrs, marks;
    for (std::int64_t i = 0; i < n; ++i) {
      const auto t = in.next("a point line");
      const auto want = static_cast<std::size_t>(4 + nattr + nmark);
      if (t.size() != want) in.fail(fmt::format("point line has {} values, expected {}", t.size(), want));
      in.index(t[0], i, node_base, "point");
      m.points.push_back({in.real(t[1], "x"), in.real(t[2], "y"), in.real(t[3], "z")});
      for (std::int64_t k = 0; k < nattr; ++k) attrs.push_back(in.real(t[static_cast<std::size_t>(4 + k)], "attribute"));
      if (nmark) marks.push_back(static_cast<double>(in.integer(t[static_cast<std::size_t>(4 + nattr)], "boundary marker")));
    }
    if (nattr > 0) m.point_data["tetgen:attribute"] = DataArray{static_cast<int>(nattr), std::move(attrs)};
    if (nmark) m.point_data["tetgen:boundary_marker"] = DataArray{1, std::move(marks)};
  }
  const auto node_ref = [&](const Lines& in, std::string_view t, const std::string& cell) -> index_t {
    const std::int64_t v = in.integer(t, "node");
    const std::int64_t i = v - node_base;
    if (i < 0 || static_cast<std::uint64_t>(i) >= m.points.size())
      in.fail(fmt::format("{} refers to point {}, which the .node file does not define (it numbers {}..{})", cell, v,
                          node_base, node_base + static_cast<std::int64_t>(m.points.size()) - 1));
    return static_cast<index_t>(i);
  };
  std::vector<Numbering::Run> runs;
  std::vector<double> ele_attrs;
  std::int64_t nele_attr = 0;
  const bool have_ele = fs::is_regular_file(files.ele);
  if (ext == "ele" && !have_ele) throw InputError(fmt::format("{}: cannot open the file", files.ele));
  if (have_ele) {
    Lines in(read_file_bytes(files.ele), files.ele);
    const auto h = in.next("the .ele header (tetrahedra, nodes per tetrahedron, attributes)");
    if (h.size() < 2) in.fail("the .ele header needs the number of tetrahedra and the nodes per tetrahedron");
    const std::int64_t n = in.count(h[0], "number of tetrahedra", 10);
    const std::int64_t per = in.integer(h[1], "nodes per tetrahedron");
    nele_attr = h.size() > 2 ? in.count(h[2], "number of attributes", 1) : 0;
    if (nele_attr > 1024) in.fail(fmt::format("{} attributes per tetrahedron (at most 1024)", nele_attr));
    if (per != 4 && per != 10) in.fail(fmt::format("{} nodes per tetrahedron: TetGen writes 4 (or 10 with -o2)", per));
    if (per == 10 && !linearizer.enabled())
      in.fail(fmt::format("10-node (second-order, tetgen -o2) tetrahedra: {}", linear_option_hint));
    std::int64_t base = 0;
    std::array<index_t, 10> nodes{};
    for (std::int64_t i = 0; i < n; ++i) {
      const auto t = in.next("a tetrahedron line");
      const auto want = static_cast<std::size_t>(1 + per + nele_attr);
      if (t.size() != want) in.fail(fmt::format("tetrahedron line has {} values, expected {}", t.size(), want));
      in.index(t[0], i, base, "tetrahedron");
      const std::string cell = fmt::format("tetrahedron {}", base + i);
      for (std::int64_t k = 0; k < per; ++k) nodes[static_cast<std::size_t>(k)] = node_ref(in, t[static_cast<std::size_t>(1 + k)], cell);
      m.add_cell(CellType::tetrahedron, std::span<const index_t>(nodes.data(), 4));
      if (per == 10) linearizer.add(std::span<const index_t>(nodes.data() + 4, 6));
      for (std::int64_t k = 0; k < nele_attr; ++k) ele_attrs.push_back(in.real(t[static_cast<std::size_t>(1 + per + k)], "attribute"));
    }
    if (n > 0) runs.push_back({0, base, "tetrahedron"});
  }
  const std::size_t ntets = m.num_cells();
  std::vector<std::int64_t> face_marks(ntets, 0);
  bool have_face_marks = false;
  const bool have_face = fs::is_regular_file(files.face);
  if (ext == "face" && !have_face) throw InputError(fmt::format("{}: cannot open the file", files.face));
  if (have_face) {
    Lines in(read_file_bytes(files.face), files.face);
    const auto h = in.next("the .face header (faces, boundary markers)");
    const std::int64_t n = in.count(h[0], "number of faces", 8);
    const std::int64_t nmark = h.size() > 1 ? in.integer(h[1], "boundary marker flag") : 0;
    if (nmark != 0 && nmark != 1) in.fail(fmt::format("boundary marker flag {} (0 or 1)", nmark));
    have_face_marks = nmark == 1;
    std::int64_t base = 0;
    std::size_t per = 0;  // nodes per face: 3, or 6 (second order, tetgen -o2), from the first line
    for (std::int64_t i = 0; i < n; ++i) {
      const auto t = in.next("a face line");
      if (i == 0) {
        per = t.size() >= static_cast<std::size_t>(7 + nmark) ? 6 : 3;
        if (per == 6 && !linearizer.enabled())
          in.fail(fmt::format("6-node (second-order, tetgen -o2) faces: {}", linear_option_hint));
      }
      const std::size_t want = 1 + per + static_cast<std::size_t>(nmark);
      if (t.size() != want) in.fail(fmt::format("face line has {} values, expected {}", t.size(), want));
      in.index(t[0], i, base, "face");
      const std::string cell = fmt::format("face {}", base + i);
      std::array<index_t, 6> nodes{};
      for (std::size_t k = 0; k < per; ++k) nodes[k] = node_ref(in, t[1 + k], cell);
      m.add_cell(CellType::triangle, std::span<const index_t>(nodes.data(), 3));
      if (per == 6) linearizer.add(std::span<const index_t>(nodes.data() + 3, 3));
      face_marks.push_back(nmark ? in.integer(t[1 + per], "boundary marker") : 0);
    }
    if (n > 0) runs.push_back({ntets, base, "face"});
  }
  // Cell arrays: the first .ele attribute is the region.
  const std::size_t nfaces = m.num_cells() - ntets;
  if (nele_attr > 0) {
    const auto na = static_cast<std::size_t>(nele_attr);
    bool all_integral = true;
    for (std::size_t c = 0; c < ntets; ++c) all_integral = all_integral && integral(ele_attrs[c * na]);
    if (all_integral) {
      std::vector<std::int64_t> r;
      for (std::size_t c = 0; c < ntets; ++c) r.push_back(static_cast<std::int64_t>(ele_attrs[c * na]));
      r.resize(ntets + nfaces, 0);
      m.cell_data["tetgen:region"] = std::move(r);
    } else {
      std::vector<double> r;
      for (std::size_t c = 0; c < ntets; ++c) r.push_back(ele_attrs[c * na]);
      r.resize(ntets + nfaces, std::numeric_limits<double>::quiet_NaN());
      m.cell_fields["tetgen:region"] = DataArray{1, std::move(r)};
    }
    if (na > 1) {
      DataArray rest{static_cast<int>(na - 1), {}};
      for (std::size_t c = 0; c < ntets; ++c)
        rest.values.insert(rest.values.end(), ele_attrs.begin() + static_cast<std::ptrdiff_t>(c * na + 1),
                           ele_attrs.begin() + static_cast<std::ptrdiff_t>((c + 1) * na));
      rest.values.resize((ntets + nfaces) * (na - 1), std::numeric_limits<double>::quiet_NaN());
      m.cell_fields["tetgen:attribute"] = std::move(rest);
    }
  }
  if (have_face_marks) m.cell_data["tetgen:boundary_marker"] = std::move(face_marks);
  m.file_ids.format = "TetGen";
  m.file_ids.cells_are = "TetGen's .ele tetrahedron and .face face numbers";
  m.file_ids.nodes_are = "TetGen's .node point numbers";
  m.file_ids.nodes = Numbering::offset("point", node_base, m.points.size());
  m.file_ids.cells.runs = std::move(runs);
  m.file_ids.cells.count = m.num_cells();
  const ReadReport r = linearizer.finish(m);
  if (report != nullptr) *report = r;
  return m;
}

void write_tetgen(const std::string& path, const MeshArrays& m) {
  const TetgenFiles files = files_of(path);
  std::size_t ntets = 0, nfaces = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const CellType t = m.cell_types[c];
    if (t == CellType::tetrahedron) ++ntets;
    else if (t == CellType::triangle) ++nfaces;
    else
      throw UsageError(fmt::format("{}: TetGen's .ele/.face hold tetrahedra and triangles; {} is a {}", path,
                                   m.cell_name(c), name(t)));
  }
  const auto point_array = [&](const char* key) -> const DataArray* {
    auto it = m.point_data.find(key);
    return it != m.point_data.end() && it->second.values.size() == m.num_points() * static_cast<std::size_t>(it->second.components)
               ? &it->second
               : nullptr;
  };
  const DataArray* attrs = point_array("tetgen:attribute");
  const DataArray* marks = point_array("tetgen:boundary_marker");
  write_file_atomically(files.node, [&](std::ostream& out) {
    out << fmt::format("{} 3 {} {}\n", m.num_points(), attrs ? attrs->components : 0, marks ? 1 : 0);
    for (std::size_t v = 0; v < m.num_points(); ++v) {
      out << fmt::format("{} {} {} {}", v + 1, m.points[v][0], m.points[v][1], m.points[v][2]);
      if (attrs)
        for (int k = 0; k < attrs->components; ++k) out << fmt::format(" {}", attrs->values[v * attrs->components + k]);
      if (marks) out << fmt::format(" {}", static_cast<std::int64_t>(marks->values[v]));
      out << '\n';
    }
  });
  const auto cell_ints = [&](const char* key) -> const std::vector<std::int64_t>* {
    auto it = m.cell_data.find(key);
    return it != m.cell_data.end() && it->second.size() == m.num_cells() ? &it->second : nullptr;
  };
  const std::vector<std::int64_t>* region = cell_ints("tetgen:region");
  const std::vector<std::int64_t>* bmark = cell_ints("tetgen:boundary_marker");
  // A file of the set that this mesh has nothing for is removed, so that no earlier one is read
  // back with it.
  if (ntets == 0) std::filesystem::remove(files.ele);
  if (nfaces == 0) std::filesystem::remove(files.face);
  if (ntets > 0)
    write_file_atomically(files.ele, [&](std::ostream& out) {
      out << fmt::format("{} 4 {}\n", ntets, region ? 1 : 0);
      std::size_t i = 0;
      for (std::size_t c = 0; c < m.num_cells(); ++c) {
        if (m.cell_types[c] != CellType::tetrahedron) continue;
        const auto n = m.cell(c);
        out << fmt::format("{} {} {} {} {}", ++i, n[0] + 1, n[1] + 1, n[2] + 1, n[3] + 1);
        if (region) out << fmt::format(" {}", (*region)[c]);
        out << '\n';
      }
    });
  if (nfaces > 0)
    write_file_atomically(files.face, [&](std::ostream& out) {
      out << fmt::format("{} {}\n", nfaces, bmark ? 1 : 0);
      std::size_t i = 0;
      for (std::size_t c = 0; c < m.num_cells(); ++c) {
        if (m.cell_types[c] != CellType::triangle) continue;
        const auto n = m.cell(c);
        out << fmt::format("{} {} {} {}", ++i, n[0] + 1, n[1] + 1, n[2] + 1);
        if (bmark) out << fmt::format(" {}", (*bmark)[c]);
        out << '\n';
      }
    });
}

}  // namespace nhmd::io
