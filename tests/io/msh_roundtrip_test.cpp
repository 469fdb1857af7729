// MSH read/write without external programs: every cell type round-trips through 2.2 and 4.1,
// ASCII and binary, with bit-exact coordinates and tags; hand-written files pin the reading of
// sparse node tags, parametric nodes, entities/physical tags, point elements, skipped sections,
// CRLF/tabs, the other byte order and 4-byte size_t.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>
#include <sstream>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "io_test_util.hpp"
#include "msh_test_util.hpp"

namespace nhmd::test {
namespace {

struct Variant {
  const char* version;
  bool binary;
};
constexpr Variant kVariants[] = {{"4.1", false}, {"4.1", true}, {"2.2", false}, {"2.2", true}};

std::string variant_name(const Variant& v) { return fmt::format("{} {}", v.version, v.binary ? "binary" : "ascii"); }

std::string to_msh(const MeshArrays& m, const Variant& v) {
  std::ostringstream os;
  io::format_msh(os, m, v.version, v.binary);
  return os.str();
}

void expect_same_points(const MeshArrays& a, const MeshArrays& b) {
  ASSERT_EQ(a.points.size(), b.points.size());
  for (std::size_t i = 0; i < a.points.size(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(a.points[i][k]), std::bit_cast<std::uint64_t>(b.points[i][k]))
          << "node " << i << " coordinate " << k << ": " << a.points[i][k] << " vs " << b.points[i][k];
}

void expect_same_cells(const MeshArrays& a, const MeshArrays& b) {
  EXPECT_EQ(a.cell_types, b.cell_types);
  EXPECT_EQ(a.offsets, b.offsets);
  EXPECT_EQ(a.connectivity, b.connectivity);
}

TEST(MshRoundTrip, EveryTypeBitExactWithTags) {
  const MeshArrays m = tagged_reference_mesh();
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const MeshArrays r = io::parse_msh(to_msh(m, v), "roundtrip.msh");
    validate_arrays(r, "read back");
    expect_same_points(m, r);
    expect_same_cells(m, r);
    EXPECT_EQ(r.cell_data.at("gmsh:geometrical"), m.cell_data.at("gmsh:geometrical"));
    EXPECT_EQ(r.cell_data.at("gmsh:physical"), m.cell_data.at("gmsh:physical"));
  }
}

TEST(MshRoundTrip, SecondPassIsByteIdentical) {
  const MeshArrays m = tagged_reference_mesh();
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const std::string once = to_msh(m, v);
    EXPECT_EQ(to_msh(io::parse_msh(once, "a.msh"), v), once);
  }
}

TEST(MshRoundTrip, WithoutCellDataOneEntityPerDimension) {
  const MeshArrays m = one_cell_of_each_type();
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const MeshArrays r = io::parse_msh(to_msh(m, v), "plain.msh");
    expect_same_points(m, r);
    expect_same_cells(m, r);
    EXPECT_EQ(r.cell_data.at("gmsh:geometrical"), std::vector<std::int64_t>(7, 1));
    EXPECT_EQ(r.cell_data.at("gmsh:physical"), std::vector<std::int64_t>(7, 0));
  }
  std::ostringstream os;
  io::format_msh(os, m, "4.1", false);
  EXPECT_NE(os.str().find("$Entities\n0 1 1 1\n"), std::string::npos) << os.str();
}

// 4.1 ties a physical tag to an entity: one entity with two physical tags is split, the physical
// tags survive and the second group's cells get a fresh entity tag. 2.2 keeps both as they are.
TEST(MshRoundTrip, EntityWithTwoPhysicalTagsIsSplitIn41) {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data["gmsh:geometrical"] = {5, 5, 5, 5, 7, 7, 3};
  m.cell_data["gmsh:physical"] = {1, 2, 1, 2, 0, 9, 4};
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const MeshArrays r = io::parse_msh(to_msh(m, v), "split.msh");
    EXPECT_EQ(r.cell_data.at("gmsh:physical"), m.cell_data.at("gmsh:physical"));
    if (std::string(v.version) == "2.2") {
      EXPECT_EQ(r.cell_data.at("gmsh:geometrical"), m.cell_data.at("gmsh:geometrical"));
    } else {
      EXPECT_EQ(r.cell_data.at("gmsh:geometrical"), (std::vector<std::int64_t>{5, 6, 5, 6, 7, 8, 3}));
    }
  }
}

TEST(MshRoundTrip, MeditReferencesBecomePhysicalTags) {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data["medit:ref"] = {3, 3, 4, 4, 5, 6, 7};
  const MeshArrays r = io::parse_msh(to_msh(m, {"4.1", false}), "ref.msh");
  EXPECT_EQ(r.cell_data.at("gmsh:physical"), m.cell_data.at("medit:ref"));
}

TEST(MshRoundTrip, ThroughFilesWithWriteMeshAndReadMesh) {
  TempDir tmp;
  const MeshArrays m = tagged_reference_mesh();
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const std::string path = tmp.file(fmt::format("m{}{}.msh", v.version[0], v.binary ? "b" : "a"));
    io::write_mesh(path, m, {.binary = v.binary, .msh_version = v.version});
    const MeshArrays r = io::read_mesh(path);
    expect_same_points(m, r);
    expect_same_cells(m, r);
  }
  EXPECT_THROW(io::write_mesh(tmp.file("x.msh"), m, {.binary = false, .msh_version = "3.0"}), UsageError);
  EXPECT_FALSE(std::filesystem::exists(tmp.file("x.msh")));
}

TEST(MshRoundTrip, EmptyMesh) {
  for (const Variant& v : kVariants) {
    SCOPED_TRACE(variant_name(v));
    const MeshArrays r = io::parse_msh(to_msh(MeshArrays{}, v), "empty.msh");
    EXPECT_EQ(r.num_points(), 0u);
    EXPECT_EQ(r.num_cells(), 0u);
  }
}

// ---- hand-written files --------------------------------------------------------------------

// Gmsh's own documentation example shape for 4.1, with sparse unordered node tags, a parametric
// block, a point element, physical names and sections nhmd does not know.
constexpr const char* kSparse41 = R"($MeshFormat
4.1 0 8
$EndMeshFormat
$Comments
anything at all $Nodes
$EndComments
$PhysicalNames
2
2 7 "the surface"
0 8 "a corner"
$EndPhysicalNames
$Entities
1 1 1 0
4 0 0 0 1 8
3 0 0 0 1 0 0 0 0
2 0 0 0 1 1 0 2 7 99 0
$EndEntities
$Nodes
3 5 10 1000
0 4 0 1
1000
0 0 0
1 3 1 2
40
10
0 0 0 0.5
1 0 0 0.75
2 2 0 2
300
20
1 1 0
0 1 0
$EndNodes
$Elements
3 4 1 9
0 4 15 1
9 1000
1 3 1 1
1 40 10
2 2 2 2
5 40 20 300
6 1000 40 300
$EndElements
$NodeData
1
"v"
0
3
0
1
1
10 1.0
$EndNodeData
)";

TEST(MshRead, SparseTagsParametricNodesEntitiesAndSkippedSections) {
  const MeshArrays m = io::parse_msh(kSparse41, "sparse.msh");
  ASSERT_EQ(m.num_points(), 5u);
  EXPECT_EQ(m.points[0], (std::array<double, 3>{0, 0, 0}));  // tag 1000
  EXPECT_EQ(m.points[1], (std::array<double, 3>{0, 0, 0}));  // tag 40 (parametric u dropped)
  EXPECT_EQ(m.points[2], (std::array<double, 3>{1, 0, 0}));  // tag 10
  EXPECT_EQ(m.points[3], (std::array<double, 3>{1, 1, 0}));  // tag 300
  EXPECT_EQ(m.points[4], (std::array<double, 3>{0, 1, 0}));  // tag 20
  ASSERT_EQ(m.num_cells(), 3u);  // the point element is dropped
  EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::line, CellType::triangle, CellType::triangle}));
  EXPECT_EQ(m.connectivity, (std::vector<index_t>{1, 2, 1, 4, 3, 0, 1, 3}));
  EXPECT_EQ(m.cell_data.at("gmsh:geometrical"), (std::vector<std::int64_t>{3, 2, 2}));
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), (std::vector<std::int64_t>{0, 7, 7}));
}

constexpr const char* kDoc22 =
    "$MeshFormat\r\n2.2\t0 8  \r\n$EndMeshFormat\r\n"
    "$PhysicalNames\r\n1\r\n2 1 \"a\"\r\n$EndPhysicalNames\r\n"
    "$Nodes\r\n6\r\n1 0.0 0.0 0.0\r\n2 1.0 0.0 0.0 \r\n3 1.0 1.0 0.0\r\n4 0.0 1.0 0.0\r\n"
    "5 2.0 0.0 0.0\r\n6\t2.0\t1.0\t0.0\t\r\n$EndNodes\r\n"
    "$Elements\r\n3\r\n1 3 2 99 2 1 2 3 4\r\n2 3 3 99 2 7 2 5 6 3\r\n3 15 0 5\r\n$EndElements\r\n";

TEST(MshRead, Msh22CrlfTabsTrailingBlanksAndPointsDropped) {
  const MeshArrays m = io::parse_msh(kDoc22, "doc22.msh");
  ASSERT_EQ(m.num_points(), 6u);
  EXPECT_EQ(m.points[5], (std::array<double, 3>{2, 1, 0}));
  ASSERT_EQ(m.num_cells(), 2u);
  EXPECT_EQ(m.connectivity, (std::vector<index_t>{0, 1, 2, 3, 1, 4, 5, 2}));
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), (std::vector<std::int64_t>{99, 99}));
  EXPECT_EQ(m.cell_data.at("gmsh:geometrical"), (std::vector<std::int64_t>{2, 2}));
}

// A binary 4.1 file written by hand with the other byte order and 4-byte size_t.
std::string swapped41_with_size4() {
  std::string s = "$MeshFormat\n4.1 1 4\n";
  auto put = [&](auto v) {
    char b[sizeof(v)];
    std::memcpy(b, &v, sizeof(v));
    for (std::size_t i = 0; i < sizeof(v); ++i) s += b[sizeof(v) - 1 - i];  // big-endian
  };
  put(std::int32_t{1});
  s += "\n$EndMeshFormat\n$Entities\n";
  for (std::uint32_t c : {0u, 0u, 0u, 1u}) put(c);
  put(std::int32_t{4});
  for (int i = 0; i < 6; ++i) put(0.0);
  put(std::uint32_t{1});
  put(std::int32_t{12});
  put(std::uint32_t{0});
  s += "\n$EndEntities\n$Nodes\n";
  for (std::uint32_t v : {1u, 4u, 1u, 4u}) put(v);
  put(std::int32_t{3});
  put(std::int32_t{4});
  put(std::int32_t{0});
  put(std::uint32_t{4});
  for (std::uint32_t t : {1u, 2u, 3u, 4u}) put(t);
  const double xyz[4][3] = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 0.1}};
  for (const auto& p : xyz)
    for (double x : p) put(x);
  s += "\n$EndNodes\n$Elements\n";
  for (std::uint32_t v : {1u, 1u, 1u, 1u}) put(v);
  put(std::int32_t{3});
  put(std::int32_t{4});
  put(std::int32_t{4});
  put(std::uint32_t{1});
  for (std::uint32_t v : {1u, 1u, 2u, 3u, 4u}) put(v);
  s += "\n$EndElements\n";
  return s;
}

TEST(MshRead, Binary41OtherByteOrderAnd4ByteSizeT) {
  const MeshArrays m = io::parse_msh(swapped41_with_size4(), "swapped.msh");
  ASSERT_EQ(m.num_points(), 4u);
  EXPECT_EQ(m.points[3][2], 0.1);
  ASSERT_EQ(m.num_cells(), 1u);
  EXPECT_EQ(m.cell_types[0], CellType::tetrahedron);
  EXPECT_EQ(m.connectivity, (std::vector<index_t>{0, 1, 2, 3}));
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), (std::vector<std::int64_t>{12}));
  EXPECT_EQ(m.cell_data.at("gmsh:geometrical"), (std::vector<std::int64_t>{4}));
}

}  // namespace
}  // namespace nhmd::test
