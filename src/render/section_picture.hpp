// The cross-section picture of a mesh (the paper's figures are cross-sections): the 3D cells
// cut by an axis-aligned plane (plane_section.hpp), filled with one colour per value of
// an integer cell field ("origin" by default: tool, kept target, modified target, filler;
// insert/origin.hpp), dark cell edges, the cuts of 2D cells (a surface target and its fillers)
// as thick lines in their colour over them, a title line and a legend, in a picture of fixed size.
// Same mesh and options, same pixels (and so the same PNG bytes).
#pragma once
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "mesh/mesh_arrays.hpp"
#include "render/image.hpp"
#include "render/plane_section.hpp"

namespace nhmd::render {

/// The field name that colours cells by their type instead of by cell data.
inline constexpr const char* cell_type_field = "cell-type";

struct SectionOptions {
  int axis = 2;               // the plane's normal: 0 x, 1 y, 2 z
  std::optional<double> at;   // the plane's offset; default: the middle of the mesh's extent along axis
  std::string field = "origin";  // an integer cell array of the mesh, or cell_type_field
  int width = 800, height = 800;  // pixels, each >= 200
  /// Cell edges are drawn unless the cut cells are smaller than this many pixels on average
  /// (then edges would hide the colours; the title says "edges omitted").
  double min_mean_cell_pixels = 20.0;
};

struct LegendEntry {
  std::int64_t value = 0;
  std::string label;
  Rgb colour;
  std::size_t cells_cut = 0;  // cut cells with this value
};

struct SectionPicture {
  Image image{1, 1, {}};
  Plane plane;
  std::string field;           // as used (the option's)
  std::size_t cells_cut = 0;   // cells with a section polygon or segment
  bool edges_drawn = true;
  /// The values cut, in value order (origin: its four meanings always, tool first). The picture
  /// shows at most four rows of them, then "... N more".
  std::vector<LegendEntry> legend;
  /// The view: pixel (x, y) of a point (u, v) of the plane (plane_coordinates), v up.
  double scale = 1, u0 = 0, v0 = 0, x0 = 0, y0 = 0;
  [[nodiscard]] std::array<double, 2> to_pixel(const std::array<double, 2>& uv) const {
    return {x0 + (uv[0] - u0) * scale, y0 - (uv[1] - v0) * scale};
  }
};

/// The colour of each value of `field` as render_section uses it (for the tests and callers
/// that draw a matching key). For "origin": fixed colours per insert/origin.hpp value.
[[nodiscard]] Rgb field_colour(const std::string& field, std::int64_t value, std::size_t rank);

/// Renders the section. Throws UsageError if the mesh has no 3D or 2D cells, the axis is not 0-2,
/// the size is below 200 pixels, the field is neither a cell array of the mesh nor
/// cell_type_field (the message lists the arrays it has), or the plane cuts no cell (the
/// message gives the mesh's extent along the axis).
[[nodiscard]] SectionPicture render_section(const MeshArrays& mesh, const SectionOptions& options);

}  // namespace nhmd::render
