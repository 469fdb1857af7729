// Valid meshes made by Gmsh in the test (hex; prism/hex; tet/pyramid/hex; tet), with their
// boundary quads, triangles and lines in the file, pass every oracle. Needs the gmsh program.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

#include "io/mesh_io.hpp"
#include "reference/check.hpp"

namespace nhmd::test {
namespace {
namespace fs = std::filesystem;

MeshArrays gmsh_mesh(const std::string& name, const std::string& geo) {
  const fs::path dir = fs::temp_directory_path() / ("nhmd_ref_gmsh_" + name + "_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  std::ofstream(dir / "m.geo") << geo;
  const std::string cmd = "cd '" + dir.string() + "' && gmsh -3 -format msh41 m.geo -o m.msh > gmsh.log 2>&1";
  EXPECT_EQ(std::system(cmd.c_str()), 0) << cmd;
  MeshArrays m = io::read_mesh((dir / "m.msh").string());
  fs::remove_all(dir);
  return m;
}

void expect_all_pass(const MeshArrays& m, std::initializer_list<CellType> types) {
  const auto n = m.count_by_type();
  for (CellType t : types) EXPECT_GT(n[static_cast<int>(t)], 0u) << name(t);
  const ref::CheckReport r = ref::check_mesh(m);
  EXPECT_TRUE(r.passed()) << ref::summary_text(r);
}

TEST(GmshValid, Hex) {
  expect_all_pass(gmsh_mesh("hex", R"(
Point(1) = {0, 0, 0, 1};
l[] = Extrude {1, 0, 0} { Point{1}; Layers{3}; };
s[] = Extrude {0, 1, 0} { Line{l[1]}; Layers{3}; Recombine; };
v[] = Extrude {0, 0, 1} { Surface{s[1]}; Layers{3}; Recombine; };
)"),
                  {CellType::hexahedron, CellType::quadrilateral, CellType::line});
}

TEST(GmshValid, PrismHex) {
  expect_all_pass(gmsh_mesh("ph", R"(
Point(1) = {0, 0, 0, 0.3}; Point(2) = {1, 0, 0, 0.3}; Point(3) = {1, 1, 0, 0.3}; Point(4) = {0, 1, 0, 0.3};
Point(5) = {2, 0, 0, 0.3}; Point(6) = {2, 1, 0, 0.3};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 4}; Line(4) = {4, 1}; Line(5) = {2, 5}; Line(6) = {5, 6};
Line(7) = {6, 3};
Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};
Curve Loop(2) = {5, 6, 7, -2}; Plane Surface(2) = {2};
Transfinite Curve{2, 5, 6, 7} = 4; Transfinite Surface{2}; Recombine Surface{2};
Extrude {0, 0, 1} { Surface{1, 2}; Layers{3}; Recombine; }
)"),
                  {CellType::hexahedron, CellType::prism, CellType::quadrilateral, CellType::triangle});
}

TEST(GmshValid, TetPyramidHex) {
  expect_all_pass(gmsh_mesh("tpy", R"(
SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
Box(2) = {1, 0, 0, 1, 1, 1};
Coherence;
s[] = Boundary{ Volume{1}; };
Transfinite Curve{:} = 4;
Transfinite Surface{s[]};
Recombine Surface{s[]};
Transfinite Volume{1};
)"),
                  {CellType::hexahedron, CellType::pyramid, CellType::tetrahedron, CellType::quadrilateral,
                   CellType::triangle});
}

TEST(GmshValid, Tet) {
  expect_all_pass(gmsh_mesh("tet", R"(
SetFactory("OpenCASCADE");
Sphere(1) = {0, 0, 0, 1};
Mesh.MeshSizeMax = 0.35;
)"),
                  {CellType::tetrahedron, CellType::triangle});
}

}  // namespace
}  // namespace nhmd::test
