#include "render/section_picture.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "insert/origin.hpp"
#include "mesh/error.hpp"
#include "render/font.hpp"

namespace nhmd::render {

namespace {
constexpr Rgb kBackground{255, 255, 255};
constexpr Rgb kEdge{35, 35, 35};
constexpr Rgb kText{20, 20, 20};
// Ten distinct colours (Tableau 10) for the values of fields other than origin, by rank.
constexpr Rgb kPalette[10] = {{31, 119, 180}, {255, 127, 14}, {44, 160, 44},   {214, 39, 40},  {148, 103, 189},
                              {140, 86, 75},  {227, 119, 194}, {127, 127, 127}, {188, 189, 34}, {23, 190, 207}};
constexpr int kTextScale = 2;
constexpr int kMargin = 16;
constexpr int kBox = 14;         // legend colour box side
constexpr int kRowHeight = 24;   // title and legend rows
constexpr int kMaxLegendRows = 4;
constexpr int kSegmentWidth = 4;  // pixels, the cut of a 2D cell

const char* axis_name(int axis) { return axis == 0 ? "x" : axis == 1 ? "y" : "z"; }

std::string origin_label(std::int64_t v) {
  if (v == insert::origin::target_kept) return "target kept";
  if (v == insert::origin::target_modified) return "target modified";
  if (v == insert::origin::tool) return "tool";
  if (v == insert::origin::filler) return "filler";
  return fmt::format("origin {}", v);
}

// The value of `field` for every cell (cell types for cell_type_field).
std::vector<std::int64_t> field_values(const MeshArrays& mesh, const std::string& field) {
  if (field == cell_type_field) {
    std::vector<std::int64_t> v(mesh.num_cells());
    for (std::size_t c = 0; c < v.size(); ++c) v[c] = static_cast<int>(mesh.cell_types[c]);
    return v;
  }
  const auto it = mesh.cell_data.find(field);
  if (it == mesh.cell_data.end()) {
    std::string have;
    for (const auto& [name, values] : mesh.cell_data) have += fmt::format("{}'{}'", have.empty() ? "" : ", ", name);
    throw UsageError(fmt::format("the mesh has no integer cell array '{}' (it has: {}; or '{}' to colour by cell type)",
                                 field, have.empty() ? "none" : have, cell_type_field));
  }
  return it->second;
}

std::string fmt_number(double v) { return fmt::format("{:.6g}", v); }
}  // namespace

Rgb field_colour(const std::string& field, std::int64_t value, std::size_t rank) {
  if (field == "origin") {
    if (value == insert::origin::target_kept) return {190, 202, 218};
    if (value == insert::origin::target_modified) return {242, 162, 60};
    if (value == insert::origin::tool) return {214, 62, 52};
    if (value == insert::origin::filler) return {96, 184, 96};
  }
  if (field == cell_type_field) return kPalette[static_cast<std::size_t>(value) % 10];
  return kPalette[rank % 10];
}

SectionPicture render_section(const MeshArrays& mesh, const SectionOptions& o) {
  if (o.axis < 0 || o.axis > 2) throw UsageError(fmt::format("section: axis {} is not 0 (x), 1 (y) or 2 (z)", o.axis));
  if (o.width < 200 || o.height < 200) throw UsageError("section: the picture must be at least 200 x 200 pixels");
  bool has_cells = false;  // 3D or 2D
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  double ulo = lo, uhi = hi, vlo = lo, vhi = hi;
  Plane plane{o.axis, 0.0};
  for (std::size_t c = 0; c < mesh.num_cells(); ++c) {
    if (dimension(mesh.cell_types[c]) < 2) continue;
    has_cells = true;
    for (index_t n : mesh.cell(c)) {
      const auto& p = mesh.points[n];
      lo = std::min(lo, p[o.axis]);
      hi = std::max(hi, p[o.axis]);
      const auto uv = plane_coordinates(plane, p);
      ulo = std::min(ulo, uv[0]), uhi = std::max(uhi, uv[0]);
      vlo = std::min(vlo, uv[1]), vhi = std::max(vhi, uv[1]);
    }
  }
  if (!has_cells) throw UsageError("section: the mesh has no 3D or 2D cells to cut");
  plane.at = o.at.value_or(0.5 * (lo + hi));
  const std::vector<std::int64_t> values = field_values(mesh, o.field);
  const std::vector<SectionPolygon> polys = section_polygons(mesh, plane);
  const std::vector<SectionSegment> segs = section_segments(mesh, plane);
  if (polys.empty() && segs.empty())
    throw UsageError(fmt::format("section: the plane {} = {} cuts no cell (the cells span {} in [{}, {}])",
                                 axis_name(o.axis), fmt_number(plane.at), axis_name(o.axis), fmt_number(lo),
                                 fmt_number(hi)));

  SectionPicture pic;
  pic.plane = plane;
  pic.field = o.field;
  pic.cells_cut = polys.size() + segs.size();

  // Colours by the rank of a value among all values of the 2D and 3D cells (stable from plane
  // to plane); legend entries for the values cut (origin: its four meanings always), in order.
  std::map<std::int64_t, std::size_t> cut_count;
  if (o.field == "origin")
    for (std::int64_t v : {insert::origin::tool, insert::origin::target_kept, insert::origin::target_modified,
                           insert::origin::filler})
      cut_count[v] = 0;
  for (std::size_t c = 0; c < mesh.num_cells(); ++c)
    if (dimension(mesh.cell_types[c]) >= 2) cut_count.emplace(values[c], 0);
  for (const auto& s : polys) ++cut_count[values[s.cell]];
  for (const auto& s : segs) ++cut_count[values[s.cell]];
  std::map<std::int64_t, Rgb> colour_of;
  {
    std::size_t r = 0;
    for (const auto& [v, n] : cut_count) colour_of[v] = field_colour(o.field, v, r++);
  }
  for (const auto& [v, n] : cut_count) {
    if (n == 0 && o.field != "origin") continue;
    LegendEntry e;
    e.value = v;
    e.cells_cut = n;
    e.colour = colour_of.at(v);
    if (o.field == "origin") e.label = origin_label(v);
    else if (o.field == cell_type_field) e.label = std::string(name(static_cast<CellType>(v)));
    else e.label = fmt::format("{} {}", o.field, v);
    pic.legend.push_back(std::move(e));
  }
  if (o.field == "origin") {  // the paper's reading order: tool, then the target, then what was made
    auto key = [](std::int64_t v) {
      if (v == insert::origin::tool) return 0;
      if (v == insert::origin::target_kept) return 1;
      if (v == insert::origin::target_modified) return 2;
      if (v == insert::origin::filler) return 3;
      return 4;
    };
    std::stable_sort(pic.legend.begin(), pic.legend.end(),
                     [&](const LegendEntry& a, const LegendEntry& b) { return key(a.value) < key(b.value); });
  }

  // Legend layout: entries left to right, wrapped, at most kMaxLegendRows rows; on the last
  // row an entry goes in only if "... N more" still fits after it (or it is the last one).
  struct Placed { int x, row; std::string text; Rgb colour; bool box; };
  std::vector<Placed> placed;
  {
    const int right = o.width - kMargin, more_w = text_width("... 9999 more", kTextScale);
    int x = kMargin, row = 0;
    for (std::size_t k = 0; k < pic.legend.size(); ++k) {
      const auto& e = pic.legend[k];
      const bool last = k + 1 == pic.legend.size();
      std::string text = fmt::format("{} ({})", e.label, e.cells_cut);
      const int w = kBox + 8 + text_width(text, kTextScale) + 24;
      const std::string more = fmt::format("... {} more", pic.legend.size() - k);
      if (x + w > right && x > kMargin) {
        if (row == kMaxLegendRows - 1) {
          placed.push_back({x, row, more, kBackground, false});
          break;
        }
        x = kMargin, ++row;
      }
      if (row == kMaxLegendRows - 1 && !last && x + w + more_w > right) {
        placed.push_back({x, row, more, kBackground, false});
        break;
      }
      placed.push_back({x, row, std::move(text), e.colour, true});
      x += w;
    }
  }
  const int legend_rows = placed.empty() ? 0 : placed.back().row + 1;

  // The drawing area, between the title row and the legend rows; the mesh's extent in the
  // plane fills it, aspect kept, centred.
  const int area_top = kMargin + kRowHeight, area_bottom = o.height - kMargin - legend_rows * kRowHeight - 8;
  const int area_left = kMargin, area_right = o.width - kMargin;
  const double du = std::max(uhi - ulo, 1e-300), dv = std::max(vhi - vlo, 1e-300);
  pic.scale = std::min((area_right - area_left) / du, (area_bottom - area_top) / dv);
  pic.u0 = ulo;
  pic.v0 = vlo;
  pic.x0 = area_left + 0.5 * ((area_right - area_left) - du * pic.scale);
  pic.y0 = area_bottom - 0.5 * ((area_bottom - area_top) - dv * pic.scale);

  double area_sum = 0;
  std::vector<std::vector<std::array<double, 2>>> pixel_polys(polys.size());
  for (std::size_t k = 0; k < polys.size(); ++k) {
    auto& q = pixel_polys[k];
    for (const auto& uv : polys[k].corners) q.push_back(pic.to_pixel(uv));
    double a = 0;
    for (std::size_t i = 0; i < q.size(); ++i) {
      const auto& p = q[i];
      const auto& r = q[(i + 1) % q.size()];
      a += p[0] * r[1] - r[0] * p[1];
    }
    area_sum += 0.5 * std::abs(a);
  }
  pic.edges_drawn = polys.empty() || area_sum / static_cast<double>(polys.size()) >= o.min_mean_cell_pixels;

  pic.image = Image(o.width, o.height, kBackground);
  Image& img = pic.image;
  for (std::size_t k = 0; k < polys.size(); ++k) img.fill_convex_polygon(pixel_polys[k], colour_of.at(values[polys[k].cell]));
  if (pic.edges_drawn)
    for (const auto& q : pixel_polys)
      for (std::size_t i = 0; i < q.size(); ++i) img.draw_line(q[i], q[(i + 1) % q.size()], kEdge);
  // 2D cells on top, as thick lines in their colour, each end marked dark (their nodes).
  for (const auto& sg : segs) {
    const auto a = pic.to_pixel(sg.a), b = pic.to_pixel(sg.b);
    img.draw_thick_line(a, b, kSegmentWidth, colour_of.at(values[sg.cell]));
  }
  if (pic.edges_drawn)
    for (const auto& sg : segs)
      for (const auto& p : {pic.to_pixel(sg.a), pic.to_pixel(sg.b)}) img.draw_thick_line(p, p, kSegmentWidth, kEdge);

  const std::string title =
      fmt::format("{} = {}   {}   {} cells cut{}", axis_name(o.axis), fmt_number(plane.at),
                  o.field == cell_type_field ? "cell type" : o.field, pic.cells_cut, pic.edges_drawn ? "" : ", edges omitted");
  draw_text(img, kMargin, kMargin, title, kTextScale, kText);
  const int legend_top = o.height - kMargin - legend_rows * kRowHeight;
  for (const auto& p : placed) {
    const int y = legend_top + p.row * kRowHeight;
    int x = p.x;
    if (p.box) {
      img.fill_rect(x, y, x + kBox, y + kBox, p.colour);
      img.draw_rect(x, y, x + kBox, y + kBox, kEdge);
      x += kBox + 8;
    }
    draw_text(img, x, y, p.text, kTextScale, kText);
  }
  return pic;
}

}  // namespace nhmd::render
