// Pins two known faults of Gmsh 4.8's legacy VTK reader (README.md, "Independent readers"), so a
// Gmsh upgrade that fixes them shows up here instead of silently changing what tests mean:
// it does not undo the VTK wedge permutation (a correct VTK wedge comes back mirrored), and it
// cannot read version 5.1 (it prints an error, still exits 0 and writes a mesh without cells).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include "io/mesh_io.hpp"
#include "io_test_util.hpp"

namespace nhmd::test {
namespace {

TEST(VtkGmshPin, GmshReadsVtk42ButMirrorsTheWedge) {
  TempDir tmp;
  const MeshArrays m = one_cell_of_each_type();
  for (bool binary : {false, true}) {
    SCOPED_TRACE(binary ? "binary" : "ascii");
    const std::string vtk = tmp.file(binary ? "b.vtk" : "a.vtk"), msh = tmp.file(binary ? "b.msh" : "a.msh");
    io::write_mesh(vtk, m, {.binary = binary});
    const auto r = run_command(fmt::format("gmsh {} -0 -o {} 2>&1", shell_quote(vtk), shell_quote(msh)));
    ASSERT_EQ(r.exit_code, 0) << r.output;
    const MeshArrays g = io::read_mesh(msh);
    EXPECT_EQ(g.count_by_type(), m.count_by_type()) << r.output;
    for (std::size_t c = 0; c < g.num_cells(); ++c) {
      if (dimension(g.cell_types[c]) != 3) continue;
      if (g.cell_types[c] == CellType::prism) {
        EXPECT_LT(signed_volume(g, c), 0) << "Gmsh now undoes the wedge permutation";
      } else {
        EXPECT_GT(signed_volume(g, c), 0) << name(g.cell_types[c]);
      }
    }
  }
}

TEST(VtkGmshPin, GmshCannotReadVtk51) {
  TempDir tmp;
  write_text_file(tmp.file("t.vtk"),
                  "# vtk DataFile Version 5.1\nt\nASCII\nDATASET UNSTRUCTURED_GRID\nPOINTS 4 double\n"
                  "0 0 0 1 0 0 0 1 0 0 0 1\nCELLS 2 4\nOFFSETS vtktypeint64\n0 4\nCONNECTIVITY vtktypeint64\n0 1 2 3\n"
                  "CELL_TYPES 1\n10\n");
  EXPECT_EQ(io::read_mesh(tmp.file("t.vtk")).num_cells(), 1u);  // nhmd reads it
  const auto r = run_command(fmt::format("gmsh {} -0 -o {} 2>&1", shell_quote(tmp.file("t.vtk")), shell_quote(tmp.file("t.msh"))));
  EXPECT_NE(r.output.find("Error"), std::string::npos) << "Gmsh now reads VTK 5.1:\n" << r.output;
  if (std::filesystem::exists(tmp.file("t.msh"))) {
    EXPECT_EQ(io::read_mesh(tmp.file("t.msh")).num_cells(), 0u);
  }
}

}  // namespace
}  // namespace nhmd::test
