// The Gmsh-made corpus meshes (corpus/gmsh/*.msh, from the .geo files beside them): each is
// what its .geo file says it is, its boundary cells are faces of its 3D cells with physical
// tags, and every gmsh row's tool lies inside its target clear of the boundary cells.
#include <gtest/gtest.h>

#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "corpus/boundary_cells.hpp"
#include "corpus/gate.hpp"
#include "io/mesh_io.hpp"
#include "reference/cell_tables.hpp"
#include "support/mesh_checks.hpp"

namespace nhmd::corpus {
namespace {

const std::string dir = std::string(NHMD_SOURCE_DIR) + "/corpus/gmsh/";

MeshArrays read(const std::string& name) { return io::read_mesh(dir + name + ".msh"); }

std::size_t count(const MeshArrays& m, CellType t) {
  return static_cast<std::size_t>(std::count(m.cell_types.begin(), m.cell_types.end(), t));
}

// The mesh as an insertion output that kept everything (origin 0).
MeshArrays as_kept(MeshArrays m) {
  m.cell_data["origin"].assign(m.num_cells(), 0);
  return m;
}

// The boundary faces of the 3D cells (faces of one 3D cell), as sorted node ids.
std::set<std::vector<index_t>> boundary_faces(const MeshArrays& m) {
  std::map<std::vector<index_t>, int> n;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const ref::RefCell rc = ref::ref_cell(m.cell_types[c]);
    if (rc.dim != 3) continue;
    for (const ref::RefFace& f : rc.faces) {
      std::vector<index_t> k;
      for (int i = 0; i < f.size; ++i) k.push_back(m.cell(c)[f.n[i]]);
      std::sort(k.begin(), k.end());
      ++n[k];
    }
  }
  std::set<std::vector<index_t>> b;
  for (const auto& [k, v] : n)
    if (v == 1) b.insert(k);
  return b;
}

// Every boundary face of the 3D cells is a 2D cell of the file; returns how many 2D cells are
// not boundary faces (interior groups such as an interface).
std::size_t expect_boundary_covered(const MeshArrays& m, const std::string& name) {
  const auto b = boundary_faces(m);
  std::set<std::vector<index_t>> cells2d;
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (ref::ref_cell(m.cell_types[c]).dim == 2) {
      std::vector<index_t> k(m.cell(c).begin(), m.cell(c).end());
      std::sort(k.begin(), k.end());
      cells2d.insert(k);
    }
  std::size_t covered = 0;
  for (const auto& f : b) covered += cells2d.count(f);
  EXPECT_EQ(covered, b.size()) << name << ": boundary faces without a boundary cell";
  return cells2d.size() - covered;
}

// Every cell carries a physical tag that $PhysicalNames names, for its dimension.
void expect_named_groups(const MeshArrays& m, const std::string& name) {
  ASSERT_TRUE(m.cell_data.count("gmsh:physical")) << name;
  const auto& tag = m.cell_data.at("gmsh:physical");
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    ASSERT_TRUE(m.physical_names.count({ref::ref_cell(m.cell_types[c]).dim, tag[c]}))
        << name << ": cell " << c << " has physical tag " << tag[c] << " with no name";
}

void expect_target(const MeshArrays& m, const std::string& name) {
  EXPECT_EQ(m.dimension(), 3) << name;
  EXPECT_TRUE(has_boundary_cells(m)) << name;
  EXPECT_GT(count(m, CellType::line), 0u) << name << ": edge lines";
  expect_named_groups(m, name);
  EXPECT_TRUE(gen_test::check_positive_cells(m).empty()) << name << ": " << gen_test::check_positive_cells(m);
  EXPECT_TRUE(gen_test::check_conforming_volume(m).empty()) << name;
  // Its own boundary cells pass the boundary-cells property when everything is kept.
  const BoundaryCellVerdict v = check_boundary_cells(m, as_kept(m));
  EXPECT_TRUE(v.violations.empty()) << name << ": " << v.violations.front();
  EXPECT_EQ(v.required, v.target_cells) << name << ": a boundary cell that is not a face or edge of a 3D cell";
}

TEST(GmshCases, TransfiniteHexBox) {
  const MeshArrays m = read("hex-box");
  expect_target(m, "hex-box");
  EXPECT_EQ(count(m, CellType::hexahedron), 12u * 12 * 12);  // Layers{12} over 12 x 12 quads
  EXPECT_EQ(count(m, CellType::quadrilateral), 6u * 12 * 12);
  EXPECT_EQ(count(m, CellType::line), 12u * 12);
  EXPECT_EQ(m.num_cells(), count(m, CellType::hexahedron) + count(m, CellType::quadrilateral) + count(m, CellType::line));
  EXPECT_EQ(expect_boundary_covered(m, "hex-box"), 0u);
}

TEST(GmshCases, UnstructuredTetBox) {
  const MeshArrays m = read("tet-box");
  expect_target(m, "tet-box");
  EXPECT_GT(count(m, CellType::tetrahedron), 1000u);
  EXPECT_EQ(m.num_cells(), count(m, CellType::tetrahedron) + count(m, CellType::triangle) + count(m, CellType::line));
  EXPECT_EQ(expect_boundary_covered(m, "tet-box"), 0u);
  std::set<std::int64_t> faces;  // one group per face of the box
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (m.cell_types[c] == CellType::triangle) faces.insert(m.cell_data.at("gmsh:physical")[c]);
  EXPECT_EQ(faces.size(), 6u);
}

TEST(GmshCases, RecombinedPrismHexBox) {
  const MeshArrays m = read("prism-box");
  expect_target(m, "prism-box");
  const std::size_t bottom_triangles = count(m, CellType::triangle) / 2;  // bottom and top
  EXPECT_EQ(count(m, CellType::prism), 10 * bottom_triangles);            // Layers{10}
  EXPECT_EQ(count(m, CellType::hexahedron), 10u * 5 * 10);               // over 5 x 10 quads
  EXPECT_EQ(count(m, CellType::tetrahedron) + count(m, CellType::pyramid), 0u);
  EXPECT_EQ(expect_boundary_covered(m, "prism-box"), 0u);
}

TEST(GmshCases, TetPyramidHexBox) {
  const MeshArrays m = read("hybrid-box");
  expect_target(m, "hybrid-box");
  EXPECT_EQ(count(m, CellType::hexahedron), 4u * 8 * 8);
  EXPECT_GT(count(m, CellType::tetrahedron), 0u);
  // The interface x = 2: 8 x 8 quads, an interior group, each the base of one pyramid.
  EXPECT_EQ(expect_boundary_covered(m, "hybrid-box"), 8u * 8);
  EXPECT_EQ(count(m, CellType::pyramid), 8u * 8);
  EXPECT_EQ(count(m, CellType::prism), 0u);
}

TEST(GmshCases, Tools) {
  for (const char* name : {"tet-sphere", "hex-cylinder"}) {
    const MeshArrays m = read(name);
    EXPECT_EQ(m.dimension(), 3) << name;
    EXPECT_FALSE(has_boundary_cells(m)) << name << ": a volume tool holds its 3D cells alone";
    EXPECT_TRUE(gen_test::check_closed_boundary(m).empty()) << name;
    EXPECT_TRUE(gen_test::check_positive_cells(m).empty()) << name;
    expect_named_groups(m, name);
  }
  const MeshArrays cyl = read("hex-cylinder");
  EXPECT_EQ(count(cyl, CellType::hexahedron), 10u * (16 + 4 * 12));
  EXPECT_EQ(cyl.num_cells(), count(cyl, CellType::hexahedron));
  for (const char* name : {"tri-torus", "tri-ellipsoid"}) {
    const MeshArrays m = read(name);
    EXPECT_EQ(m.num_cells(), count(m, CellType::triangle)) << name;
    EXPECT_TRUE(gen_test::check_closed_shell(m).empty()) << name << ": " << gen_test::check_closed_shell(m);
    EXPECT_GT(gen_test::enclosed_volume(m), 0.0) << name << ": the shell is oriented inward";
    expect_named_groups(m, name);
  }
}

TEST(GmshCases, EveryRowsToolIsClearOfItsTargetsBoundary) {
  std::ifstream in(std::string(NHMD_SOURCE_DIR) + "/corpus/manifest");
  std::set<std::string> targets, tools;
  int rows = 0;
  for (std::string line; std::getline(in, line);) {
    if (line.rfind("gmsh-", 0) != 0) continue;
    std::vector<std::string> f;
    std::stringstream s(line);
    for (std::string x; std::getline(s, x, '|');) f.push_back(x.substr(x.find_first_not_of(' '), x.find_last_not_of(' ') - x.find_first_not_of(' ') + 1));
    ASSERT_EQ(f.size(), 7u) << line;
    ++rows;
    const std::string t = f[2].substr(5, f[2].size() - 9), u = f[3].substr(5, f[3].size() - 9);  // gmsh/NAME.msh
    targets.insert(t);
    tools.insert(u);
    const Clearance c = clearance(read(t), read(u));
    EXPECT_TRUE(c.clear && c.offset_clear) << f[0] << ": " << c.detail;
    EXPECT_EQ(f[1], "gmsh") << f[0];
  }
  EXPECT_GE(rows, 6);
  EXPECT_EQ(targets, (std::set<std::string>{"hex-box", "tet-box", "prism-box", "hybrid-box"}));
  EXPECT_EQ(tools, (std::set<std::string>{"tet-sphere", "hex-cylinder", "tri-torus", "tri-ellipsoid"}));
}

}  // namespace
}  // namespace nhmd::corpus
