// `nhmd demo` end to end, as the README's main command runs it: exit 0, the four files in the
// output folder, where they are printed, the result holding the tool bit for bit with cell data
// origin, and section.png the picture render_section makes of result.vtu (same bytes), with the
// tool's colour at the middle of the tool.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <filesystem>

#include "io/mesh_io.hpp"
#include "insert/origin.hpp"
#include "render/png.hpp"
#include "render/section_picture.hpp"
#include "support/files.hpp"

namespace nhmd {
namespace {

using test::run_command;
using test::shell_quote;

void expect_demo_case(const std::string& which, int axis) {
  test::TempDir tmp;
  const std::string dir = tmp / "out";
  const auto r = run_command(fmt::format("{} demo --case {} -o {} 2>&1", NHMD_CLI, which, shell_quote(dir)));
  ASSERT_EQ(r.exit_code, 0) << r.output;
  for (const char* f : {"target.vtu", "tool.vtu", "result.vtu", "section.png"}) {
    const std::string path = (std::filesystem::path(dir) / f).string();
    EXPECT_TRUE(std::filesystem::exists(path)) << path;
    EXPECT_NE(r.output.find(path), std::string::npos) << "not printed: " << path << "\n" << r.output;
  }
#ifdef NHMD_HAVE_REFERENCE
  EXPECT_NE(r.output.find("check: PASS"), std::string::npos) << r.output;
#endif
  const MeshArrays tool = io::read_mesh(dir + "/tool.vtu");
  const MeshArrays result = io::read_mesh(dir + "/result.vtu");
  ASSERT_TRUE(result.cell_data.contains("origin"));
  ASSERT_GE(result.num_points(), tool.num_points());
  for (std::size_t i = 0; i < tool.num_points(); ++i) ASSERT_EQ(result.points[i], tool.points[i]) << "tool node " << i;

  // The picture is the section of the written result through the tool's middle.
  double lo = tool.points[0][axis], hi = lo;
  std::array<double, 3> mid_lo = tool.points[0], mid_hi = tool.points[0];
  for (const auto& p : tool.points)
    for (int k = 0; k < 3; ++k) mid_lo[k] = std::min(mid_lo[k], p[k]), mid_hi[k] = std::max(mid_hi[k], p[k]);
  lo = mid_lo[axis], hi = mid_hi[axis];
  render::SectionOptions o;
  o.axis = axis;
  o.at = 0.5 * (lo + hi);
  const render::SectionPicture pic = render::render_section(result, o);
  EXPECT_EQ(test::read_text_file(dir + "/section.png"), render::encode_png(pic.image));
  std::array<double, 3> centre{};
  for (int k = 0; k < 3; ++k) centre[k] = 0.5 * (mid_lo[k] + mid_hi[k]);
  const auto px = pic.to_pixel(render::plane_coordinates(pic.plane, centre));
  // Around the tool's middle (21 x 21 pixels) only the tool's colour and dark cell edges, the
  // tool's colour on most of them.
  const render::Rgb tool_colour = render::field_colour("origin", insert::origin::tool, 0);
  int tool_pixels = 0, other = 0;
  for (int dj = -10; dj <= 10; ++dj)
    for (int di = -10; di <= 10; ++di) {
      const render::Rgb c = pic.image.at(static_cast<int>(px[0]) + di, static_cast<int>(px[1]) + dj);
      if (c == tool_colour) ++tool_pixels;
      else if (c.r + c.g + c.b >= 150) ++other;
    }
  EXPECT_GT(tool_pixels, 21 * 21 / 2);
  EXPECT_EQ(other, 0);
}

TEST(DemoCli, Fig7WritesTheResultAndItsSection) { expect_demo_case("fig7", 0); }
TEST(DemoCli, Fig11WritesTheResultAndItsSection) { expect_demo_case("fig11", 2); }

TEST(DemoCli, AnUnknownCaseIsAUsageError) {
  test::TempDir tmp;
  const auto r = run_command(fmt::format("{} demo --case fig99 -o {} 2>&1", NHMD_CLI, shell_quote(tmp / "out")));
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_FALSE(std::filesystem::exists(tmp / "out"));
}

}  // namespace
}  // namespace nhmd
