// What the surface readers and writers (off.cpp, obj.cpp, stl.cpp, ply.cpp) share: a
// tokenizing line reader with file:line errors, the builder that collects polygons and
// triangulates the large ones (polygon_triangulate.hpp), the surface-only check of the
// writers, and the per-format entry points that surface_io.cpp dispatches to. Internal to
// src/io: the public entry points are read_surface / write_surface in mesh_io.hpp.
#pragma once
#include <algorithm>
#include <array>
#include <cstdint>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "io/file_util.hpp"
#include "mesh/error.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::io::surface {

using Point = std::array<double, 3>;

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

  /// A polygon of the file (at least 3 nodes, else InputError); `line` 0 if the format has none.
  void polygon(std::vector<index_t> nodes, std::uint64_t line);
  void segment(index_t a, index_t b, std::uint64_t line) { items.push_back({{a, b}, line, 0}); }

  /// The cells in file order (lines, triangles, quads; larger polygons triangulated). Throws
  /// InputError naming the file and line or face for an index out of range or a polygon that
  /// cannot be triangulated. The cells' file ids (MeshArrays::file_ids.cells) are the 0-based
  /// face numbers (the triangles of a polygon share its number), or with `by_line` the text
  /// line of each statement (OBJ, whose faces and lines have no numbers); `word` names them.
  MeshArrays finish(const char* word, bool by_line);
};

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

/// Sets the format and node numbering of a surface's file ids (cells: SurfaceBuilder::finish).
/// `first_vertex` 0 or 1; `vertex_word` empty: the format has no vertex numbers (STL).
void set_surface_ids(MeshArrays& m, const char* format, const char* cells_are, const char* vertex_word,
                     std::int64_t first_vertex, const char* nodes_are);

/// Refuses (UsageError) 3D cells, and lines unless `lines_ok` (OBJ).
void require_surface(const MeshArrays& m, const std::string& path, bool lines_ok);
/// "x y z", each the shortest decimal that reads back to the same double.
[[nodiscard]] std::string xyz(const Point& p);

// The formats. parse_*: `data` is the whole file, `file` its name for messages.
[[nodiscard]] MeshArrays parse_off(std::string_view data, const std::string& file);
void format_off(std::ostream& out, const MeshArrays& m);
[[nodiscard]] MeshArrays parse_obj(std::string_view data, const std::string& file);
void format_obj(std::ostream& out, const MeshArrays& m);
[[nodiscard]] MeshArrays parse_stl(std::string_view data, const std::string& file);
void format_stl(std::ostream& out, const MeshArrays& m, bool binary);
[[nodiscard]] MeshArrays parse_ply(std::string_view data, const std::string& file);
void format_ply(std::ostream& out, const MeshArrays& m, bool binary);

}  // namespace nhmd::io::surface
