// Cross-section pictures (src/render): the plane section of each cell type, the fill rule,
// the PNG bytes decoded by an independent reader (tests/render/png_pixels.py: Python's zlib,
// CRCs checked), the colour at known cells' centres, determinism, and `nhmd section`.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <sstream>

#include "generators/box.hpp"
#include "insert/origin.hpp"
#include "mesh/error.hpp"
#include "render/image.hpp"
#include "render/plane_section.hpp"
#include "render/png.hpp"
#include "render/section_picture.hpp"
#include "support/files.hpp"

namespace nhmd::render {
namespace {

using test::run_command;
using test::shell_quote;
using test::TempDir;

double area(const std::vector<std::array<double, 2>>& p) {
  double a = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const auto& q = p[i];
    const auto& r = p[(i + 1) % p.size()];
    a += q[0] * r[1] - r[0] * q[1];
  }
  return 0.5 * a;  // positive: counter-clockwise
}

MeshArrays one_cell(CellType t, std::vector<std::array<double, 3>> pts) {
  MeshArrays m;
  m.points = std::move(pts);
  std::vector<index_t> ids(m.points.size());
  for (std::size_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<index_t>(i);
  m.add_cell(t, ids);
  return m;
}

const std::vector<std::array<double, 3>> unit_hex = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0},
                                                      {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};

TEST(PlaneSection, AreaOfEachCellTypeAtMidHeight) {
  struct Case { CellType type; std::vector<std::array<double, 3>> pts; double area; std::size_t corners; };
  const std::vector<Case> cases = {
      {CellType::hexahedron, unit_hex, 1.0, 4},
      {CellType::prism, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {0, 1, 1}}, 0.5, 3},
      {CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 1}}, 0.25, 4},
      {CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}}, 0.125, 3},
  };
  for (const auto& c : cases) {
    const auto s = section_polygons(one_cell(c.type, c.pts), Plane{2, 0.5});
    ASSERT_EQ(s.size(), 1u) << name(c.type);
    EXPECT_EQ(s[0].cell, 0u);
    EXPECT_EQ(s[0].corners.size(), c.corners) << name(c.type);
    EXPECT_NEAR(area(s[0].corners), c.area, 1e-12) << name(c.type);
  }
}

TEST(PlaneSection, AxesMapToThePlanesCoordinates) {
  // A 1 x 2 x 3 box: the x-normal section is (y, z) = 2 x 3, the y-normal one (x, z) = 1 x 3.
  auto pts = unit_hex;
  for (auto& p : pts) p = {p[0], 2 * p[1], 3 * p[2]};
  const MeshArrays m = one_cell(CellType::hexahedron, pts);
  EXPECT_NEAR(area(section_polygons(m, Plane{0, 0.5})[0].corners), 6.0, 1e-12);
  EXPECT_NEAR(area(section_polygons(m, Plane{1, 1.0})[0].corners), 3.0, 1e-12);
  EXPECT_NEAR(area(section_polygons(m, Plane{2, 1.5})[0].corners), 2.0, 1e-12);
}

TEST(PlaneSection, APlaneThroughANodeLayerShowsTheCellBelowOnly) {
  gen::BoxSpec b;
  b.cells = {1, 1, 2};
  b.hi = {1, 1, 2};
  const MeshArrays m = gen::hex_box(b);  // cell 0: z in [0, 1], cell 1: z in [1, 2]
  const auto s = section_polygons(m, Plane{2, 1.0});
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].cell, 0u);
  EXPECT_NEAR(area(s[0].corners), 1.0, 1e-12);
  EXPECT_TRUE(section_polygons(m, Plane{2, 0.0}).empty());  // touches the bottom face: nothing below
  EXPECT_EQ(section_polygons(m, Plane{2, 2.0}).size(), 1u);  // the top face, of the upper cell
  EXPECT_TRUE(section_polygons(m, Plane{2, 2.5}).empty());
}

TEST(PlaneSection, ATetTouchingThePlaneInAnEdgeGivesNoPolygon) {
  const MeshArrays m = one_cell(CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, -1}, {0, 1, 1}});
  EXPECT_EQ(section_polygons(m, Plane{2, 0.0}).size(), 1u);  // crosses: a triangle
  const MeshArrays flat_top = one_cell(CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, -1}, {0, 0, -1}});
  EXPECT_TRUE(section_polygons(flat_top, Plane{2, 0.0}).empty());  // max d = 0 on an edge only
}

TEST(Image, ConvexFillCoversPixelCentresOnceAcrossASharedEdge) {
  Image img(40, 30, {0, 0, 0});
  const Rgb a{200, 0, 0}, b{0, 200, 0};
  const std::vector<std::array<double, 2>> left = {{5.2, 4.7}, {17.3, 4.7}, {17.3, 20.1}, {5.2, 20.1}};
  const std::vector<std::array<double, 2>> right = {{17.3, 4.7}, {30.9, 4.7}, {30.9, 20.1}, {17.3, 20.1}};
  img.fill_convex_polygon(left, a);
  img.fill_convex_polygon(right, b);
  std::size_t na = 0, nb = 0;
  for (int j = 0; j < img.height(); ++j)
    for (int i = 0; i < img.width(); ++i) {
      const Rgb c = img.at(i, j);
      const bool in_y = j + 0.5 >= 4.7 && j + 0.5 < 20.1;
      if (c == a) {
        ++na;
        EXPECT_TRUE(in_y && i + 0.5 >= 5.2 && i + 0.5 < 17.3) << i << "," << j;
      } else if (c == b) {
        ++nb;
        EXPECT_TRUE(in_y && i + 0.5 >= 17.3 && i + 0.5 < 30.9) << i << "," << j;
      } else {
        EXPECT_FALSE(in_y && i + 0.5 >= 5.2 && i + 0.5 < 30.9) << i << "," << j;
      }
    }
  EXPECT_EQ(na, 12u * 15u);  // columns 5..16, rows 5..19
  EXPECT_EQ(nb, 14u * 15u);  // columns 17..30
}

// `args` are "x,y" pixels; returns the reader's lines ("W H", then "r g b" per pixel).
std::vector<std::string> decode_with_python(const std::string& png, const std::vector<std::string>& args) {
  std::string cmd = fmt::format("python3 {} {}", shell_quote(std::string(NHMD_SOURCE_DIR) + "/tests/render/png_pixels.py"),
                                shell_quote(png));
  for (const auto& a : args) cmd += " " + a;
  const auto r = run_command(cmd + " 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  std::vector<std::string> lines;
  std::istringstream in(r.output);
  for (std::string l; std::getline(in, l);) lines.push_back(l);
  return lines;
}

std::string rgb_text(Rgb c) { return fmt::format("{} {} {}", c.r, c.g, c.b); }

TEST(Png, AnIndependentReaderDecodesEveryPixel) {
  TempDir tmp;
  Image img(7, 5, {255, 255, 255});
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i) img.set(i, j, {static_cast<std::uint8_t>(30 * i), static_cast<std::uint8_t>(50 * j), 77});
  write_png(tmp / "a.png", img);
  std::vector<std::string> args;
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i) args.push_back(fmt::format("{},{}", i, j));
  const auto lines = decode_with_python(tmp / "a.png", args);
  ASSERT_EQ(lines.size(), 1u + 35u);
  EXPECT_EQ(lines[0], "7 5");
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 7; ++i) EXPECT_EQ(lines[1 + j * 7 + i], rgb_text(img.at(i, j))) << i << "," << j;
  // The bytes on disk are encode_png's, and a second encoding gives the same bytes.
  EXPECT_EQ(test::read_text_file(tmp / "a.png"), encode_png(img));
  EXPECT_EQ(encode_png(img), encode_png(Image(img)));
}

TEST(Png, ACorruptedByteFailsTheIndependentReadersCrc) {
  TempDir tmp;
  std::string bytes = encode_png(Image(10, 10, {1, 2, 3}));
  bytes[20] ^= 0x01;  // inside IHDR's data
  test::write_text_file(tmp / "bad.png", bytes);
  const auto r = run_command(fmt::format("python3 {} {} 2>&1",
                                         shell_quote(std::string(NHMD_SOURCE_DIR) + "/tests/render/png_pixels.py"),
                                         shell_quote(tmp / "bad.png")));
  EXPECT_EQ(r.exit_code, 1) << r.output;
  EXPECT_NE(r.output.find("CRC mismatch"), std::string::npos) << r.output;
}

// A row of four unit hexes along x, origin tool, target kept, target modified, filler.
MeshArrays four_hexes() {
  gen::BoxSpec b;
  b.cells = {4, 1, 1};
  b.hi = {4, 1, 1};
  MeshArrays m = gen::hex_box(b);
  m.cell_data["origin"] = {insert::origin::tool, insert::origin::target_kept, insert::origin::target_modified,
                           insert::origin::filler};
  return m;
}

TEST(SectionPicture, EachCellsCentreHasItsOriginsColourThroughThePngFile) {
  TempDir tmp;
  const MeshArrays m = four_hexes();
  const SectionPicture pic = render_section(m, {});
  EXPECT_EQ(pic.plane.axis, 2);
  EXPECT_DOUBLE_EQ(pic.plane.at, 0.5);  // the middle of the extent
  EXPECT_EQ(pic.cells_cut, 4u);
  EXPECT_TRUE(pic.edges_drawn);
  ASSERT_EQ(pic.image.width(), 800);
  ASSERT_EQ(pic.image.height(), 800);
  write_png(tmp / "s.png", pic.image);
  std::vector<std::string> args;
  std::vector<Rgb> want;
  for (int c = 0; c < 4; ++c) {
    const auto px = pic.to_pixel({c + 0.5, 0.5});
    args.push_back(fmt::format("{},{}", static_cast<int>(px[0]), static_cast<int>(px[1])));
    want.push_back(field_colour("origin", m.cell_data.at("origin")[c], 0));
  }
  // The edge between cells 0 and 1 (x = 1) is dark; the picture's top-left corner is background.
  const auto edge = pic.to_pixel({1.0, 0.5});
  args.push_back(fmt::format("{},{}", static_cast<int>(std::floor(edge[0])), static_cast<int>(edge[1])));
  args.push_back("0,0");
  const auto lines = decode_with_python(tmp / "s.png", args);
  ASSERT_EQ(lines.size(), 7u);
  EXPECT_EQ(lines[0], "800 800");
  for (int c = 0; c < 4; ++c) EXPECT_EQ(lines[1 + c], rgb_text(want[c])) << "cell " << c;
  int r = 0, g = 0, b = 0;
  ASSERT_EQ(std::sscanf(lines[5].c_str(), "%d %d %d", &r, &g, &b), 3);
  EXPECT_LT(r + g + b, 150) << "edge pixel " << lines[5];
  EXPECT_EQ(lines[6], "255 255 255");
  // The four colours differ, and the legend lists the four origins with one cut cell each.
  for (int i = 0; i < 4; ++i)
    for (int j = i + 1; j < 4; ++j) EXPECT_FALSE(want[i] == want[j]) << i << " " << j;
  ASSERT_EQ(pic.legend.size(), 4u);
  for (const auto& e : pic.legend) EXPECT_EQ(e.cells_cut, 1u) << e.label;
  EXPECT_EQ(pic.legend[0].label, "tool");
}

TEST(SectionPicture, TheFrameKeepsTheAspectAndTheMeshInsideTheDrawingArea) {
  const SectionPicture pic = render_section(four_hexes(), {});
  const auto lo = pic.to_pixel({0, 0}), hi = pic.to_pixel({4, 1});
  EXPECT_NEAR((hi[0] - lo[0]) / (lo[1] - hi[1]), 4.0, 1e-9);  // 4 wide, 1 high, v up
  for (const auto& p : {lo, hi}) {
    EXPECT_GE(p[0], 0);
    EXPECT_LE(p[0], 800);
    EXPECT_GE(p[1], 0);
    EXPECT_LE(p[1], 800);
  }
}

TEST(SectionPicture, SameInputSameBytes) {
  const MeshArrays m = four_hexes();
  SectionOptions o;
  o.axis = 1;
  EXPECT_EQ(encode_png(render_section(m, o).image), encode_png(render_section(m, o).image));
}

TEST(SectionPicture, OtherFieldsAndCellTypes) {
  MeshArrays m = four_hexes();
  m.cell_data["gmsh:physical"] = {7, 7, 9, 11};
  SectionOptions o;
  o.field = "gmsh:physical";
  const SectionPicture pic = render_section(m, o);
  ASSERT_EQ(pic.legend.size(), 3u);
  EXPECT_EQ(pic.legend[0].cells_cut, 2u);
  for (int c = 0; c < 4; ++c) {
    const auto px = pic.to_pixel({c + 0.5, 0.5});
    const std::int64_t v = m.cell_data.at("gmsh:physical")[c];
    const std::size_t rank = v == 7 ? 0 : v == 9 ? 1 : 2;
    EXPECT_EQ(pic.image.at(static_cast<int>(px[0]), static_cast<int>(px[1])), field_colour(o.field, v, rank)) << c;
  }
  o.field = cell_type_field;
  const SectionPicture by_type = render_section(m, o);
  ASSERT_EQ(by_type.legend.size(), 1u);
  EXPECT_EQ(by_type.legend[0].label, "hexahedron");
}

TEST(SectionPicture, AManyValuedFieldKeepsItsLegendToFourRows) {
  gen::BoxSpec b;
  b.cells = {6, 6, 1};
  MeshArrays m = gen::hex_box(b);  // a square section
  auto& v = m.cell_data["pocket"];
  for (std::size_t c = 0; c < m.num_cells(); ++c) v.push_back(static_cast<std::int64_t>(c));
  v[0] = 99;  // a value with no other cell; all 36 are cut
  SectionOptions o;
  o.field = "pocket";
  const SectionPicture pic = render_section(m, o);
  EXPECT_EQ(pic.legend.size(), 36u);
  // Title row and at most four legend rows: the square fills 800 - 2*16 - 24 - 4*24 - 8 = 640 pixels.
  EXPECT_NEAR(pic.scale, 640.0, 1e-9);
  // The legend lists only values that are cut: a plane through the box cuts every cell here,
  // and colours follow the rank of the value among all of them.
  EXPECT_EQ(pic.legend.back().value, 99);
  EXPECT_TRUE(pic.legend.back().colour == field_colour("pocket", 99, 35));
}

TEST(SectionPicture, RefusesWhatItCannotDraw) {
  const MeshArrays m = four_hexes();
  SectionOptions o;
  o.at = 3.0;
  try {
    (void)render_section(m, o);
    FAIL() << "a plane beyond the mesh was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("cuts no cell"), std::string::npos) << e.what();
  }
  o.at.reset();
  o.field = "nope";
  try {
    (void)render_section(m, o);
    FAIL() << "a missing field was accepted";
  } catch (const UsageError& e) {
    EXPECT_NE(std::string(e.what()).find("'origin'"), std::string::npos) << e.what();
  }
  MeshArrays flat;  // a quad in the plane z = 0 (the default plane) is not cut
  flat.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  flat.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
  flat.cell_data["origin"] = {0};
  EXPECT_THROW((void)render_section(flat, {}), UsageError);
  MeshArrays lines;
  lines.points = {{0, 0, 0}, {1, 1, 1}};
  lines.add_cell(CellType::line, {0, 1});
  lines.cell_data["origin"] = {0};
  EXPECT_THROW((void)render_section(lines, {}), UsageError);
}

TEST(PlaneSection, AVerticalQuadIsCutInASegment) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {2, 1, 0}, {2, 1, 1}, {0, 0, 1}};
  m.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
  const auto s = section_segments(m, Plane{2, 0.25});
  ASSERT_EQ(s.size(), 1u);
  const double len = std::hypot(s[0].a[0] - s[0].b[0], s[0].a[1] - s[0].b[1]);
  EXPECT_NEAR(len, std::sqrt(5.0), 1e-12);
  EXPECT_TRUE(section_polygons(m, Plane{2, 0.25}).empty());
}

TEST(SectionPicture, A2DCellsCutIsDrawnInItsColourBesideTheVolume) {
  // A hex tool at x in [0, 1] and a target quad standing at x = 2 (y in [0, 1], z in [0, 1]).
  MeshArrays m = gen::hex_box(gen::BoxSpec{});
  m.cell_data["origin"].assign(m.num_cells(), insert::origin::tool);
  const auto base = static_cast<index_t>(m.points.size());
  m.points.insert(m.points.end(), {{2, 0, 0}, {2, 1, 0}, {2, 1, 1}, {2, 0, 1}});
  m.add_cell(CellType::quadrilateral, {base, static_cast<index_t>(base + 1), static_cast<index_t>(base + 2),
                                       static_cast<index_t>(base + 3)});
  m.cell_data["origin"].push_back(insert::origin::target_kept);
  const SectionPicture pic = render_section(m, {});
  EXPECT_EQ(pic.cells_cut, 16u + 1u);
  const auto mid = pic.to_pixel({2.0, 0.5});
  EXPECT_EQ(pic.image.at(static_cast<int>(mid[0]), static_cast<int>(mid[1])),
            field_colour("origin", insert::origin::target_kept, 0));
  const auto gap = pic.to_pixel({1.5, 0.5});  // between them: background
  EXPECT_EQ(pic.image.at(static_cast<int>(gap[0]), static_cast<int>(gap[1])), (Rgb{255, 255, 255}));
}

TEST(SectionCli, WritesAPictureAndRefusesBadArguments) {
  TempDir tmp;
  const std::string mesh = tmp / "box.vtu", png = tmp / "box.png";
  auto r = run_command(fmt::format("{} generate hex-box --seed 1 -o {} 2>&1", NHMD_CLI, shell_quote(mesh)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  r = run_command(fmt::format("{} section {} -o {} --axis x 2>&1", NHMD_CLI, shell_quote(mesh), shell_quote(png)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("colouring by cell type"), std::string::npos) << r.output;  // a generated box has no origin
  const auto lines = decode_with_python(png, {});
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "800 800");

  const std::string none = tmp / "none.png";
  r = run_command(fmt::format("{} section {} -o {} --at 7 2>&1", NHMD_CLI, shell_quote(mesh), shell_quote(none)));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(mesh), std::string::npos) << r.output;
  r = run_command(fmt::format("{} section {} -o {} --field nope 2>&1", NHMD_CLI, shell_quote(mesh), shell_quote(none)));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  r = run_command(fmt::format("{} section {} -o {} 2>&1", NHMD_CLI, shell_quote(mesh), shell_quote(tmp / "x.jpg")));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  r = run_command(fmt::format("{} section {} -o {} 2>&1", NHMD_CLI, shell_quote(tmp / "missing.vtu"), shell_quote(none)));
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_FALSE(std::filesystem::exists(none));
}

}  // namespace
}  // namespace nhmd::render
