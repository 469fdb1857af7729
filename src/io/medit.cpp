// MEDIT .mesh reader (ASCII, MeshVersionFormatted 1 to 4: in ASCII the versions differ only in
// what their binary twins store, so all four read alike). The binary .meshb variant is not read.
// Keywords: MeshVersionFormatted, Dimension (2: z = 0; 3), Vertices (the vertex references are
// dropped: nhmd keeps no point data), Edges, Triangles, Quadrilaterals, Tetrahedra, Pyramids,
// Prisms, Hexahedra (also spelt Hexaedra), End (required: a file without it is taken as
// truncated). Keywords are matched without regard to case; a '#' starts a comment that runs to
// the end of the line. Element indices are 1-based with a reference after each element, kept as
// cell data "medit:ref" (as "origin" where the file has the comment line medit::origin_marker, which
// nhmd's writer puts in an insertion's output). Cells come in section order (types grouped as the file has them), in
// MEDIT's node order, which is the internal one (medit_common.hpp). Other keywords (Corners,
// Ridges, RequiredVertices, Normals, ...) are skipped with their items. The file's numbering is
// kept (MeshArrays::file_ids): vertices 1-based, elements 1-based within their keyword section.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <cctype>
#include <optional>

#include "io/file_util.hpp"
#include "io/medit_common.hpp"
#include "io/mesh_io.hpp"

namespace nhmd::io {
namespace {

bool same_word(std::string_view a, std::string_view b) {
  return a.size() == b.size() && std::equal(a.begin(), a.end(), b.begin(), [](char x, char y) {
           return std::tolower(static_cast<unsigned char>(x)) == std::tolower(static_cast<unsigned char>(y));
         });
}

std::string shown(std::string_view t) {
  std::string s(t.substr(0, 40));
  for (char& c : s)
    if (static_cast<unsigned char>(c) < 32 || static_cast<unsigned char>(c) > 126) c = '?';
  return t.size() > 40 ? s + "..." : s;
}

std::optional<CellType> element_section(std::string_view kw) {
  if (same_word(kw, "Hexaedra")) return CellType::hexahedron;  // Dobrzynski's spelling
  for (const auto& e : medit::element_keywords)
    if (same_word(kw, e.keyword)) return e.type;
  return std::nullopt;
}

// Keywords whose items are a fixed number of numbers (-1: the mesh dimension), skipped exactly.
int fixed_item_width(std::string_view kw) {
  static constexpr std::pair<std::string_view, int> table[] = {
      {"Corners", 1},          {"Ridges", 1},           {"RequiredVertices", 1},
      {"RequiredEdges", 1},    {"RequiredTriangles", 1}, {"RequiredQuadrilaterals", 1},
      {"RequiredTetrahedra", 1}, {"Normals", -1},       {"Tangents", -1},
      {"NormalAtVertices", 2}, {"TangentAtVertices", 2},
  };
  for (const auto& [k, w] : table)
    if (same_word(kw, k)) return w;
  return 0;
}

class MeditReader {
 public:
  MeditReader(std::string_view data, const std::string& name) : tc_(data, name) {}
  MeshArrays read();

 private:
  std::uint64_t count(std::uint64_t tokens_per_item, std::string_view what);
  void read_vertices();
  void read_elements(CellType type, std::string_view kw);

  TextCursor tc_;
  int version_ = 0;
  int dim_ = 0;
  bool have_vertices_ = false;
  MeshArrays mesh_;
  std::vector<std::int64_t> refs_;
  bool origin_ = false;  // the file has medit::origin_marker: the references are "origin"
  std::uint64_t max_index_ = 0;       // largest vertex index used by an element...
  std::uint64_t max_index_line_ = 0;  // ...and the line where it first appears
  std::array<std::int64_t, num_cell_types> section_count_{};  // elements read per keyword so far
};

// A count followed by items of `tokens_per_item` tokens; each token takes at least 2 bytes.
std::uint64_t MeditReader::count(std::uint64_t tokens_per_item, std::string_view what) {
  const std::int64_t n = tc_.integer();
  if (n < 0) tc_.fail(fmt::format("negative number of {}: {}", what, n));
  const std::uint64_t min_bytes = 2 * tokens_per_item;
  if (min_bytes != 0 && static_cast<std::uint64_t>(n) > tc_.remaining() / min_bytes)
    tc_.fail(fmt::format("declared {} {} cannot fit in the {} bytes that remain", n, what, tc_.remaining()));
  return static_cast<std::uint64_t>(n);
}

void MeditReader::read_vertices() {
  if (version_ == 0) tc_.fail("Vertices before MeshVersionFormatted");
  if (dim_ == 0) tc_.fail("Vertices before Dimension");
  if (have_vertices_) tc_.fail("second Vertices section");
  const std::uint64_t n = count(static_cast<std::uint64_t>(dim_) + 1, "vertices");
  if (n >= invalid_index) tc_.fail(fmt::format("{} vertices do not fit 32-bit indices", n));
  mesh_.points.reserve(n);
  for (std::uint64_t i = 0; i < n; ++i) {
    std::array<double, 3> p{0, 0, 0};
    for (int k = 0; k < dim_; ++k) p[k] = tc_.real();
    (void)tc_.integer();  // vertex reference: not kept
    mesh_.points.push_back(p);
  }
  have_vertices_ = true;
}

void MeditReader::read_elements(CellType type, std::string_view kw) {
  if (dim_ == 0) tc_.fail(fmt::format("{} before Dimension", shown(kw)));
  const int nn = num_nodes(type);
  const std::uint64_t n = count(static_cast<std::uint64_t>(nn) + 1, "elements");
  std::array<index_t, 8> nodes{};
  // The file numbers elements 1, 2, ... within each keyword (a second section of one keyword
  // goes on counting): one run of the cells' file ids per section.
  std::string keyword(kw);
  for (const auto& k : medit::element_keywords)
    if (k.type == type) keyword = k.keyword;
  auto& done = section_count_[static_cast<int>(type)];
  mesh_.file_ids.cells.runs.push_back({mesh_.num_cells(), done + 1, keyword});
  done += static_cast<std::int64_t>(n);
  for (std::uint64_t e = 0; e < n; ++e) {
    for (int j = 0; j < nn; ++j) {
      const std::int64_t v = tc_.integer();
      if (v < 1) tc_.fail(fmt::format("{} {}: vertex index {} is not >= 1", shown(kw), e + 1, v));
      if (static_cast<std::uint64_t>(v) >= invalid_index)
        tc_.fail(fmt::format("{} {}: vertex index {} is out of range", shown(kw), e + 1, v));
      if (static_cast<std::uint64_t>(v) > max_index_) {
        max_index_ = static_cast<std::uint64_t>(v);
        max_index_line_ = tc_.line();
      }
      nodes[j] = static_cast<index_t>(v - 1);
    }
    refs_.push_back(tc_.integer());
    if (mesh_.connectivity.size() + nn >= invalid_index)
      tc_.fail("too many cell nodes for 32-bit indices (build with NHMD_INDEX64)");
    mesh_.add_cell(type, std::span<const index_t>(nodes.data(), nn));
  }
}

MeshArrays MeditReader::read() {
  for (;;) {
    if (tc_.at_end()) tc_.fail("missing End keyword (file truncated?)");
    const std::string_view kw = tc_.token();
    if (kw[0] == '#') {
      const std::string comment = std::string(kw) + " " + std::string(tc_.rest_of_line());
      if (comment == medit::origin_marker) origin_ = true;
      continue;
    }
    if (!std::isalpha(static_cast<unsigned char>(kw[0])))
      tc_.fail(fmt::format("expected a MEDIT keyword, found '{}'", shown(kw)));
    if (same_word(kw, "End")) break;
    if (same_word(kw, "MeshVersionFormatted")) {
      if (version_ != 0) tc_.fail("second MeshVersionFormatted");
      version_ = static_cast<int>(tc_.integer_in(1, 4, "MeshVersionFormatted"));
    } else if (same_word(kw, "Dimension")) {
      if (dim_ != 0) tc_.fail("second Dimension");
      dim_ = static_cast<int>(tc_.integer_in(2, 3, "Dimension"));
    } else if (same_word(kw, "Vertices")) {
      read_vertices();
    } else if (auto type = element_section(kw)) {
      read_elements(*type, kw);
    } else if (const int w = fixed_item_width(kw); w != 0) {
      if (dim_ == 0 && w < 0) tc_.fail(fmt::format("{} before Dimension", shown(kw)));
      const std::uint64_t width = w < 0 ? static_cast<std::uint64_t>(dim_) : static_cast<std::uint64_t>(w);
      const std::uint64_t n = count(width, "items");
      for (std::uint64_t i = 0; i < n * width; ++i) (void)tc_.token();
    } else if (same_word(kw, "Identifier") || same_word(kw, "Geometry")) {
      if (tc_.rest_of_line().empty()) tc_.skip_line();  // the string is on this line or the next
    } else {
      // Unknown keyword: skip its items, i.e. every token up to the next keyword.
      for (;;) {
        const std::string_view next = tc_.peek_token();
        if (next.empty() || std::isalpha(static_cast<unsigned char>(next[0]))) break;
        (void)tc_.token();
      }
    }
  }
  if (max_index_ > mesh_.points.size())
    throw InputError(at_line(tc_.file(), max_index_line_) +
                     fmt::format("vertex index {} out of range (the file has {} vertices)", max_index_,
                                 mesh_.points.size()));
  if (version_ == 0) tc_.fail("no MeshVersionFormatted keyword");
  mesh_.cell_data[origin_ ? "origin" : "medit:ref"] = std::move(refs_);
  mesh_.file_ids.format = "MEDIT";
  mesh_.file_ids.cells_are = "MEDIT's 1-based index within each keyword section (Tetrahedra 3: the third tetrahedron)";
  mesh_.file_ids.nodes_are = "MEDIT's 1-based vertex indices";
  mesh_.file_ids.nodes = Numbering::offset("vertex", 1, mesh_.points.size());
  if (mesh_.file_ids.cells.runs.empty()) mesh_.file_ids.cells.runs.push_back({0, 1, "element"});
  mesh_.file_ids.cells.count = mesh_.num_cells();
  return std::move(mesh_);
}

}  // namespace

MeshArrays parse_medit(std::string_view data, const std::string& name) { return MeditReader(data, name).read(); }

}  // namespace nhmd::io
