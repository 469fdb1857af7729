// The surfaces of data/surfaces (libigl's cube.off and the stand-ins made with Gmsh and
// parametric.py), and the original libigl-tutorial-data files where NHMD_TEST_DATA is set
// (tests/test_data.hpp; skipped, naming the file, otherwise), read correctly: vertex and cell
// counts against an independent count of the file's own lines, closedness and boundary edge
// counts as the data READMEs state (through the Nhmd boundary_edges query), and coordinates
// against OpenMesh.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh/nhmd.hpp"
#include "test_data.hpp"

namespace nhmd {
namespace {


struct Counts {
  std::size_t vertices = 0, polygons = 0, triangles = 0, quads = 0, big_polygon_triangles = 0;
  std::map<std::size_t, std::size_t> by_size;
};

// Counts straight from the text: the OFF header and face lines, or OBJ 'v' and 'f' lines.
Counts count_lines(const std::string& path) {
  std::ifstream in(path);
  Counts c;
  std::string line;
  auto face = [&](std::size_t k) {
    ++c.polygons;
    ++c.by_size[k];
    if (k == 3) ++c.triangles;
    else if (k == 4) ++c.quads;
    else c.big_polygon_triangles += k - 2;
  };
  if (path.ends_with(".obj")) {
    while (std::getline(in, line)) {
      std::istringstream ss(line);
      std::string key;
      ss >> key;
      if (key == "v") ++c.vertices;
      if (key == "f") {
        std::size_t k = 0;
        for (std::string t; ss >> t;) ++k;
        face(k);
      }
    }
    return c;
  }
  std::string head;
  in >> head;
  std::size_t nf = 0, ne = 0;
  in >> c.vertices >> nf >> ne;
  std::getline(in, line);
  for (std::size_t i = 0; i < c.vertices; ++i) std::getline(in, line);
  for (std::size_t i = 0; i < nf; ++i) {
    std::size_t k = 0;
    in >> k;
    std::getline(in, line);
    face(k);
  }
  return c;
}

struct Expected {
  const char* file;
  std::size_t boundary_edges;  // 0: closed
  bool original = false;       // in NHMD_TEST_DATA, not in the repository
};
// Names the case in test listings (otherwise gtest prints the struct's bytes, a pointer among them).
void PrintTo(const Expected& e, std::ostream* os) { *os << e.file << " (" << e.boundary_edges << " boundary edges)"; }

class RealSurface : public ::testing::TestWithParam<Expected> {};

TEST_P(RealSurface, CountsClosednessAndCoordinates) {
  const auto [file, boundary, original] = GetParam();
  const std::string path = original ? test::original_surface(file) : test::data_surface(file);
  if (path.empty()) GTEST_SKIP() << test::missing_original(file);
  const Counts c = count_lines(path);
  ASSERT_GT(c.polygons, 0u) << path;
  const MeshArrays m = io::read_mesh(path);
  EXPECT_EQ(m.num_points(), c.vertices);
  const auto by_type = m.count_by_type();
  EXPECT_EQ(by_type[static_cast<int>(CellType::quadrilateral)], c.quads);
  EXPECT_EQ(by_type[static_cast<int>(CellType::triangle)], c.triangles + c.big_polygon_triangles);
  EXPECT_EQ(m.num_cells(), c.triangles + c.quads + c.big_polygon_triangles);

  const Nhmd n(m);
  EXPECT_EQ(n.boundary_edges().size(), boundary) << file;
  EXPECT_TRUE(n.non_manifold_edges().empty()) << file;
  EXPECT_TRUE(n.isolated_nodes().empty()) << file;

  // OpenMesh's own reader: the same vertex and polygon counts, coordinates equal after
  // rounding ours to float (OpenMesh 9 reads through float).
  OpenMesh::PolyMesh_ArrayKernelT<> om;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(om, path));
  EXPECT_EQ(om.n_vertices(), m.num_points());
  EXPECT_EQ(om.n_faces(), c.polygons);
  std::size_t mismatches = 0;
  for (auto v : om.vertices()) {
    const auto& p = om.point(v);
    const auto& q = m.points[static_cast<std::size_t>(v.idx())];
    for (int k = 0; k < 3; ++k)
      mismatches += std::fabs(p[k] - q[k]) > 1e-6 * std::max(1.0, std::fabs(q[k]));
  }
  EXPECT_EQ(mismatches, 0u);
}

std::string param_name(const ::testing::TestParamInfo<Expected>& info) {
  std::string s = info.param.file;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

// The repository's files: boundary edge counts from data/README.md (the stand-in open shells
// have 56 and 36 open edges like the originals; the stand-in half tunnel is a 28 x 28 grid of
// quads, boundary 4 * 28).
INSTANTIATE_TEST_SUITE_P(Data, RealSurface,
                         ::testing::Values(Expected{"3holes-standin.off", 0}, Expected{"bumpy-standin.off", 0},
                                           Expected{"screwdriver-standin.off", 0},
                                           Expected{"decimated-max-standin.obj", 0}, Expected{"sphere-standin.obj", 0},
                                           Expected{"cube.off", 0}, Expected{"cylinder-standin.obj", 0},
                                           Expected{"camelhead-standin.off", 56}, Expected{"lion-standin.off", 36},
                                           Expected{"halftunnel-standin.off", 112}),
                         param_name);

// The originals (NHMD_TEST_DATA). Boundary edge counts from libigl-tutorial-data as
// data/README.md gives them (camelhead 56, lion 36); halftunnel is an open quad surface of 784
// quads whose boundary has 96 edges (by the same count done with a plain std::map in
// HalftunnelBoundaryByHand below).
INSTANTIATE_TEST_SUITE_P(Original, RealSurface,
                         ::testing::Values(Expected{"3holes.off", 0, true}, Expected{"bumpy.off", 0, true},
                                           Expected{"screwdriver.off", 0, true}, Expected{"decimated-max.obj", 0, true},
                                           Expected{"sphere.obj", 0, true}, Expected{"cube.off", 0, true},
                                           Expected{"cylinder.obj", 0, true}, Expected{"camelhead.off", 56, true},
                                           Expected{"lion.off", 36, true}, Expected{"halftunnel.off", 96, true}),
                         param_name);

TEST(RealSurfaceFacts, ReadmeFaceCounts) {
  NHMD_ORIGINAL_SURFACE_OR_SKIP(holes, "3holes.off");
  NHMD_ORIGINAL_SURFACE_OR_SKIP(camel, "camelhead.off");
  NHMD_ORIGINAL_SURFACE_OR_SKIP(lion, "lion.off");
  NHMD_ORIGINAL_SURFACE_OR_SKIP(tunnel, "halftunnel.off");
  NHMD_ORIGINAL_SURFACE_OR_SKIP(cube, "cube.off");
  NHMD_ORIGINAL_SURFACE_OR_SKIP(cylinder, "cylinder.obj");
  EXPECT_EQ(count_lines(holes).triangles, 7200u);
  EXPECT_EQ(count_lines(camel).triangles, 22704u);
  EXPECT_EQ(count_lines(lion).triangles, 16674u);
  EXPECT_EQ(count_lines(tunnel).quads, 784u);
  EXPECT_EQ(count_lines(cube).quads, 6u);
  const Counts cyl = count_lines(cylinder);
  EXPECT_EQ(cyl.quads, 200u);
  EXPECT_EQ(cyl.by_size.at(20), 2u);
  EXPECT_EQ(cyl.big_polygon_triangles, 36u);
}

// The roles data/README.md gives the stand-ins, counted from their own lines.
TEST(RealSurfaceFacts, StandinFaceCounts) {
  EXPECT_EQ(count_lines(test::data_surface("sphere-standin.obj")).triangles, 760u);
  EXPECT_EQ(count_lines(test::data_surface("halftunnel-standin.off")).quads, 784u);
  EXPECT_EQ(count_lines(test::data_surface("cube.off")).quads, 6u);
  const Counts cyl = count_lines(test::data_surface("cylinder-standin.obj"));
  EXPECT_EQ(cyl.quads, 200u);
  EXPECT_EQ(cyl.by_size.at(20), 2u);
  EXPECT_EQ(cyl.big_polygon_triangles, 36u);
  for (const char* f : {"3holes-standin.off", "bumpy-standin.off", "screwdriver-standin.off",
                        "decimated-max-standin.obj", "camelhead-standin.off", "lion-standin.off"}) {
    const Counts c = count_lines(test::data_surface(f));
    EXPECT_EQ(c.triangles, c.polygons) << f << ": triangles only";
  }
  // Genus 3: V - E + F = 2 - 2g = -4 for a closed triangle surface (E = 3F/2).
  const Counts holes = count_lines(test::data_surface("3holes-standin.off"));
  EXPECT_EQ(static_cast<long>(holes.vertices) - static_cast<long>(holes.triangles) / 2, -4);
}

// Boundary edges counted with a map over the file's own face lines, independent of Nhmd.
std::size_t off_boundary_by_hand(const std::string& path) {
  std::ifstream in(path);
  std::string head, line;
  std::size_t nv = 0, nf = 0, ne = 0;
  in >> head >> nv >> nf >> ne;
  std::getline(in, line);
  for (std::size_t i = 0; i < nv; ++i) std::getline(in, line);
  std::map<std::pair<std::size_t, std::size_t>, int> uses;
  for (std::size_t i = 0; i < nf; ++i) {
    std::size_t k = 0;
    in >> k;
    std::vector<std::size_t> f(k);
    for (auto& v : f) in >> v;
    for (std::size_t j = 0; j < k; ++j) ++uses[std::minmax(f[j], f[(j + 1) % k])];
  }
  std::size_t boundary = 0;
  for (auto [e, u] : uses) boundary += u == 1;
  return boundary;
}

TEST(RealSurfaceFacts, HalftunnelBoundaryByHand) {
  EXPECT_EQ(off_boundary_by_hand(test::data_surface("halftunnel-standin.off")), 112u);
  NHMD_ORIGINAL_SURFACE_OR_SKIP(tunnel, "halftunnel.off");
  EXPECT_EQ(off_boundary_by_hand(tunnel), 96u);
}

// The 20-gon caps are convex: 18 triangles each, all with the cap's first vertex.
void expect_caps_fanned_from_first_vertex(const std::string& path) {
  const MeshArrays m = io::read_mesh(path);
  std::ifstream in(path);
  std::vector<std::size_t> first_of_caps;
  for (std::string line; std::getline(in, line);) {
    std::istringstream ss(line);
    std::string key, t;
    ss >> key;
    if (key != "f") continue;
    std::vector<std::size_t> f;
    while (ss >> t) f.push_back(std::stoul(t.substr(0, t.find('/'))) - 1);
    if (f.size() == 20) first_of_caps.push_back(f[0]);
  }
  ASSERT_EQ(first_of_caps.size(), 2u);
  for (std::size_t cap : first_of_caps) {
    std::size_t fan = 0;
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (m.cell_types[c] == CellType::triangle && m.cell(c)[0] == cap) ++fan;
    EXPECT_EQ(fan, 18u);
  }
}

TEST(RealSurfaceFacts, CylinderCapsAreFannedFromTheirFirstVertex) {
  expect_caps_fanned_from_first_vertex(test::data_surface("cylinder-standin.obj"));
  NHMD_ORIGINAL_SURFACE_OR_SKIP(cylinder, "cylinder.obj");
  expect_caps_fanned_from_first_vertex(cylinder);
}

}  // namespace
}  // namespace nhmd
