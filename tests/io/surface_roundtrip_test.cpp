// Surface formats (OFF, OBJ, ASCII STL, PLY ASCII/binary; binary STL stores floats): nhmd writes and reads back
// the same mesh with bit-identical coordinates, OpenMesh reads what nhmd writes, and polygons
// with more than four sides are triangulated as documented in src/io/polygon_triangulate.hpp.
#include <gtest/gtest.h>

#include <OpenMesh/Core/IO/MeshIO.hh>
#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fmt/format.h>
#include <random>

#include "io/mesh_io.hpp"
#include "io_test_util.hpp"
#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd {
namespace {

// A perturbed grid of quads and triangles with awkward doubles (0.1-like, tiny, huge, -0).
// `extremes` adds values OpenMesh's float reader cannot take (subnormal, near DBL_MAX).
MeshArrays awkward_surface(bool triangles_only, bool extremes = true) {
  std::mt19937_64 rng(20261213);
  MeshArrays m;
  const int n = 5;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i)
      m.points.push_back({i * 0.1 + static_cast<double>(rng() >> 11) * 0x1.0p-60, j / 3.0,
                          static_cast<double>(rng() >> 11) * 0x1.0p-53 - 0.5});
  m.points[1] = {0.1, -0.0, 6.02214076e23};
  if (extremes) {
    m.points[1][0] = 1e-300;
    m.points[2] = {-1.7976931348623157e308, 4.9406564584124654e-324, 1.0 / 7.0};
  }
  auto id = [&](int i, int j) { return static_cast<index_t>(i + (n + 1) * j); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const index_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      if (!triangles_only && (i + j) % 2 == 0) {
        m.add_cell(CellType::quadrilateral, {a, b, c, d});
      } else {
        m.add_cell(CellType::triangle, {a, b, c});
        m.add_cell(CellType::triangle, {a, c, d});
      }
    }
  return m;
}

std::string bits(double x) { return fmt::format("{:a}", x); }

::testing::AssertionResult same_points(const MeshArrays& a, const MeshArrays& b) {
  if (a.num_points() != b.num_points())
    return ::testing::AssertionFailure() << a.num_points() << " vs " << b.num_points() << " points";
  for (std::size_t i = 0; i < a.num_points(); ++i)
    for (int k = 0; k < 3; ++k)
      if (std::memcmp(&a.points[i][k], &b.points[i][k], sizeof(double)) != 0)
        return ::testing::AssertionFailure() << "point " << i << "[" << k << "]: " << bits(a.points[i][k]) << " vs "
                                             << bits(b.points[i][k]);
  return ::testing::AssertionSuccess();
}

struct Case {
  const char* ext;
  bool binary;
};
class SurfaceRoundTrip : public ::testing::TestWithParam<Case> {};

TEST_P(SurfaceRoundTrip, BitExactAndReadableByOpenMesh) {
  const auto [ext, binary] = GetParam();
  const std::string e = ext;
  const MeshArrays m = awkward_surface(e == "stl");
  test::TempDir dir;
  const std::string path = dir.file(std::string("s.") + ext);
  io::write_mesh(path, m, {.binary = binary});
  const MeshArrays r = io::read_mesh(path);
  if (e == "stl") {
    // STL has no shared vertices: nodes come back merged by coordinates in first-use order.
    EXPECT_EQ(r.num_cells(), m.num_cells());
    EXPECT_EQ(r.num_points(), m.num_points());
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      for (int k = 0; k < 3; ++k)
        EXPECT_EQ(std::memcmp(&r.points[r.cell(c)[k]], &m.points[m.cell(c)[k]], 24), 0) << "cell " << c;
  } else {
    EXPECT_TRUE(test::same_mesh(m, r));
    EXPECT_TRUE(same_points(m, r));
  }
  // OpenMesh, an independent reader, sees the same polygons (PLY doubles included) in a file
  // without the values its float parser cannot take.
  const MeshArrays tame = awkward_surface(e == "stl", false);
  const std::string tame_path = dir.file(std::string("tame.") + ext);
  io::write_mesh(tame_path, tame, {.binary = binary});
  OpenMesh::PolyMesh_ArrayKernelT<> om;
  OpenMesh::IO::Options opt;
  if (binary) opt += OpenMesh::IO::Options::Binary;
  ASSERT_TRUE(OpenMesh::IO::read_mesh(om, tame_path, opt)) << tame_path;
  EXPECT_EQ(om.n_faces(), tame.num_cells());
  EXPECT_EQ(om.n_vertices(), tame.num_points());
}

INSTANTIATE_TEST_SUITE_P(Formats, SurfaceRoundTrip,
                         ::testing::Values(Case{"off", false}, Case{"obj", false}, Case{"stl", false},
                                           Case{"ply", false}, Case{"ply", true}),
                         [](const auto& info) { return std::string(info.param.ext) + (info.param.binary ? "_binary" : "_ascii"); });

TEST(SurfaceFormats, BinaryStlRoundsToFloat) {
  MeshArrays m;
  m.points = {{0.5, 0.25, 1.0}, {0.1, 2.0, 3.0}, {1.0 / 3.0, -4.0, 1e-3}};
  m.add_cell(CellType::triangle, {0, 1, 2});
  test::TempDir dir;
  const std::string path = dir.file("b.stl");
  io::write_mesh(path, m, {.binary = true});
  EXPECT_EQ(std::filesystem::file_size(path), 84u + 50u);
  const MeshArrays r = io::read_mesh(path);
  ASSERT_EQ(r.num_points(), 3u);
  for (std::size_t i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) EXPECT_EQ(r.points[i][k], static_cast<double>(static_cast<float>(m.points[i][k])));
  EXPECT_EQ(r.points[0], m.points[0]);  // float-representable: exact
}

TEST(SurfaceFormats, StlSplitsQuads) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}};
  m.add_cell(CellType::quadrilateral, {0, 1, 2, 3});
  test::TempDir dir;
  io::write_mesh(dir.file("q.stl"), m);
  const MeshArrays r = io::read_mesh(dir.file("q.stl"));
  ASSERT_EQ(r.num_cells(), 2u);
  EXPECT_EQ(std::vector<index_t>(r.cell(0).begin(), r.cell(0).end()), (std::vector<index_t>{0, 1, 2}));
  EXPECT_EQ(std::vector<index_t>(r.cell(1).begin(), r.cell(1).end()), (std::vector<index_t>{0, 2, 3}));
}

TEST(SurfaceFormats, ObjKeepsLines) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}};
  m.add_cell(CellType::triangle, {0, 1, 2});
  m.add_cell(CellType::line, {2, 0});
  test::TempDir dir;
  io::write_mesh(dir.file("l.obj"), m);
  EXPECT_TRUE(test::same_mesh(m, io::read_mesh(dir.file("l.obj"))));
  EXPECT_THROW(io::write_mesh(dir.file("l.off"), m), UsageError);
  EXPECT_FALSE(std::filesystem::exists(dir.file("l.off")));
}

TEST(SurfaceFormats, VolumeCellsAreRefused) {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  m.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  test::TempDir dir;
  for (const char* ext : {"off", "obj", "stl", "ply"}) {
    EXPECT_THROW(io::write_mesh(dir.file(std::string("t.") + ext), m), UsageError) << ext;
    EXPECT_FALSE(std::filesystem::exists(dir.file(std::string("t.") + ext)));
  }
}

// Area of the triangles of m, as a sum of |cross|/2 (all in the z = 0 plane here).
double area(const MeshArrays& m) {
  double a = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const auto n = m.cell(c);
    const auto &p = m.points[n[0]], &q = m.points[n[1]], &r = m.points[n[2]];
    a += ((q[0] - p[0]) * (r[1] - p[1]) - (q[1] - p[1]) * (r[0] - p[0])) / 2;
  }
  return a;
}

TEST(SurfaceFormats, ConvexPolygonIsFannedFromItsFirstVertex) {
  test::TempDir dir;
  test::write_text_file(dir.file("p.off"), "OFF\n5 1 0\n0 0 0\n2 0 0\n3 1 0\n1 2 0\n-1 1 0\n5 0 1 2 3 4\n");
  const MeshArrays m = io::read_mesh(dir.file("p.off"));
  ASSERT_EQ(m.num_cells(), 3u);
  for (std::size_t c = 0; c < 3; ++c) {
    EXPECT_EQ(m.cell_types[c], CellType::triangle);
    EXPECT_EQ(m.cell(c)[0], 0u);
    EXPECT_EQ(m.cell(c)[1], c + 1);
    EXPECT_EQ(m.cell(c)[2], c + 2);
  }
  EXPECT_DOUBLE_EQ(area(m), 5.0);
}

TEST(SurfaceFormats, NonConvexPolygonIsEarClipped) {
  // An L-shaped hexagon (area 3), counter-clockwise, and the same clockwise.
  test::TempDir dir;
  test::write_text_file(dir.file("l.obj"),
                        "v 0 0 0\nv 2 0 0\nv 2 1 0\nv 1 1 0\nv 1 2 0\nv 0 2 0\nf 1 2 3 4 5 6\nf 6 5 4 3 2 1\n");
  const MeshArrays m = io::read_mesh(dir.file("l.obj"));
  ASSERT_EQ(m.num_cells(), 8u);
  MeshArrays first = m, second = m;
  first.cell_types.resize(4);
  first.offsets.resize(5);
  first.connectivity.resize(12);
  EXPECT_DOUBLE_EQ(area(first), 3.0);  // every triangle counter-clockwise: no folds
  EXPECT_DOUBLE_EQ(area(m), 0.0);      // the clockwise copy cancels it exactly
  // The triangulation covers the polygon once: its boundary edges are the hexagon's 6 sides.
  const Nhmd n(first);
  EXPECT_EQ(n.boundary_edges().size(), 6u);
  EXPECT_TRUE(n.non_manifold_edges().empty());
}

TEST(SurfaceFormats, SelfIntersectingPolygonIsRejected) {
  test::TempDir dir;
  const std::string path = dir.file("bow.off");
  test::write_text_file(path, "OFF\n5 1 0\n0 0 0\n2 2 0\n2 0 0\n0 2 0\n1 3 0\n5 0 1 2 3 4\n");
  try {
    (void)io::read_mesh(path);
    FAIL() << "a self-intersecting pentagon was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":8:"), std::string::npos) << e.what();  // the face line
    EXPECT_NE(std::string(e.what()).find("5-sided"), std::string::npos) << e.what();
  }
}

TEST(SurfaceFormats, PentagramIsRejectedThoughEveryTurnIsLeft) {
  // The star {5/2}: all five turns are left turns, but its sides cross (winding number 2).
  test::TempDir dir;
  const std::string path = dir.file("star.obj");
  test::write_text_file(path, "v 0 10 0\nv 6 -8 0\nv -9 3 0\nv 9 3 0\nv -6 -8 0\nf 1 2 3 4 5\n");
  EXPECT_THROW((void)io::read_mesh(path), InputError);
}

TEST(SurfaceFormats, CollinearSidesAreFine) {
  // A U shape whose two bottom sides lie on one line (y = 0) without touching.
  test::TempDir dir;
  test::write_text_file(dir.file("u.obj"), "v 0 0 0\nv 1 0 0\nv 1 2 0\nv 2 2 0\nv 2 0 0\nv 3 0 0\nv 3 3 0\nv 0 3 0\n"
                                           "f 1 2 3 4 5 6 7 8\n");
  const MeshArrays m = io::read_mesh(dir.file("u.obj"));
  EXPECT_EQ(m.num_cells(), 6u);
  EXPECT_DOUBLE_EQ(area(m), 7.0);
}

TEST(SurfaceFormats, NonManifoldAndDegenerateFacesAreKept) {
  // Three triangles on one edge and a face that repeats a vertex: OpenMesh would split or drop
  // them; nhmd keeps the file's topology.
  test::TempDir dir;
  test::write_text_file(dir.file("nm.off"),
                        "OFF\n5 4 0\n0 0 0\n1 0 0\n0 1 0\n0 -1 0\n0 0 1\n3 0 1 2\n3 1 0 3\n3 0 1 4\n3 2 2 4\n");
  const MeshArrays m = io::read_mesh(dir.file("nm.off"));
  ASSERT_EQ(m.num_cells(), 4u);
  EXPECT_EQ(m.num_points(), 5u);
  EXPECT_EQ(Nhmd(m).non_manifold_edges().size(), 1u);
}

TEST(SurfaceFormats, TextVariantsAreAccepted) {
  test::TempDir dir;
  // CRLF, tabs, trailing blanks, comments, colours after the coordinates, header counts on
  // the header line.
  test::write_text_file(dir.file("v.off"),
                        "COFF 3 1 0\r\n# a comment\r\n0\t0 0  255 0 0 \r\n1 0 0 0 255 0\r\n0 1 0 0 0 255\r\n3 0 1 2 \r\n");
  const MeshArrays off = io::read_mesh(dir.file("v.off"));
  EXPECT_EQ(off.num_points(), 3u);
  EXPECT_EQ(off.num_cells(), 1u);
  test::write_text_file(dir.file("v.obj"), "o thing\r\nv 0 0 0\r\nv 1 0 0\t\r\nv 0 1 0\nvt 0 0\nvn 0 0 1\n"
                                           "usemtl x\nf 1/1/1 2//1 -1\n");
  const MeshArrays obj = io::read_mesh(dir.file("v.obj"));
  EXPECT_EQ(obj.num_cells(), 1u);
  EXPECT_EQ(obj.cell(0)[2], 2u);  // -1: the last vertex so far
  test::write_text_file(dir.file("v.ply"),
                        "ply\r\nformat ascii 1.0\r\ncomment hi\r\nelement vertex 3\r\nproperty float x\r\nproperty float y\r\n"
                        "property float z\r\nproperty uchar red\r\nelement face 1\r\nproperty list uchar int vertex_indices\r\n"
                        "end_header\r\n0 0 0 1\r\n1 0 0 2\r\n0 1 0.5 3\r\n3 0 1 2\r\n");
  const MeshArrays ply = io::read_mesh(dir.file("v.ply"));
  EXPECT_EQ(ply.num_cells(), 1u);
  EXPECT_EQ(ply.points[2][2], 0.5);
  test::write_text_file(dir.file("v.stl"), "solid a\n facet normal 0 0 1\n  outer loop\n   vertex 0 0 0\n   vertex 1 0 0\n"
                                           "   vertex 0 1 0\n  endloop\n endfacet\n facet normal 0 0 1\n outer loop\n"
                                           " vertex 1 0 0\n vertex 1 1 0\n vertex 0 1 0\n endloop\n endfacet\nendsolid a\n");
  const MeshArrays stl = io::read_mesh(dir.file("v.stl"));
  EXPECT_EQ(stl.num_cells(), 2u);
  EXPECT_EQ(stl.num_points(), 4u);  // shared corners merged
}

}  // namespace
}  // namespace nhmd
