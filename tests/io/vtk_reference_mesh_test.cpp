// Pins the shared test fixtures of tests/io: the one-cell-of-each-type mesh is positive in
// nhmd's order, and meshio_volumes.py tells a correct VTK wedge from a mirrored one.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "io_test_util.hpp"

namespace nhmd::test {
namespace {

TEST(ReferenceMesh, OneCellOfEachTypeIsPositive) {
  const MeshArrays m = one_cell_of_each_type();
  validate_arrays(m, "reference mesh");
  ASSERT_EQ(m.num_cells(), 7u);
  EXPECT_EQ(m.num_points(), 32u);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    EXPECT_EQ(m.cell_types[c], all_cell_types[c]);
    if (dimension(m.cell_types[c]) == 3) {
      EXPECT_GT(signed_volume(m, c), 0.1) << name(m.cell_types[c]);
    }
  }
  bool non_integer = false;
  for (const auto& p : m.points)
    for (double x : p) non_integer |= (x != std::floor(x));
  EXPECT_TRUE(non_integer);
}

// meshio writes the file itself from our arrays. meshio 5 keeps wedges in Gmsh order (ours)
// and permutes them for VTK itself, so our arrays as they are give positive volumes; with the
// wedge permuted first, the file holds a mirrored wedge and the script must say so.
std::string python_vtu(const MeshArrays& m, bool permute_wedge, const std::string& out) {
  std::string pts, cells;
  for (const auto& p : m.points) pts += fmt::format("[{},{},{}],", p[0], p[1], p[2]);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    auto nodes = m.cell(c);
    std::vector<index_t> v(nodes.begin(), nodes.end());
    if (m.cell_types[c] == CellType::prism && permute_wedge)
      for (int i = 0; i < 6; ++i) v[i] = nodes[prism_vtk_permutation[i]];
    cells += fmt::format("('{}', [[{}]]),", name(m.cell_types[c]), fmt::join(v, ","));
  }
  return fmt::format("meshio.write_points_cells('{}', numpy.array([{}]), [{}])\n", out, pts, cells);
}

TEST(MeshioVolumes, TellsAPositiveWedgeFromAMirroredOne) {
  TempDir tmp;
  const MeshArrays m = one_cell_of_each_type();
  const std::vector<std::string> files = {tmp.file("good.vtu"), tmp.file("mirrored.vtu")};
  write_text_file(tmp.file("make.py"),
                  "import meshio, numpy\n" + python_vtu(m, false, files[0]) + python_vtu(m, true, files[1]));
  ASSERT_EQ(run_command(fmt::format("{} {}", meshio_python, shell_quote(tmp.file("make.py")))).exit_code, 0);
  const auto reps = meshio_reports(files);
  for (std::size_t f = 0; f < files.size(); ++f) {
    const MeshioReport& rep = reps[f];
    ASSERT_EQ(rep.exit_code, 0) << rep.output;
    EXPECT_EQ(rep.points, 32u);
    ASSERT_EQ(rep.blocks.size(), 7u) << rep.output;
    for (const auto& b : rep.blocks) {
      EXPECT_EQ(b.count, 1u);
      if (b.type == "wedge" && f == 1) EXPECT_LT(b.min_measure, 0) << rep.output;
      else EXPECT_GT(b.min_measure, 0.1) << b.type << "\n" << rep.output;
    }
  }
}

}  // namespace
}  // namespace nhmd::test
