// MEDIT .mesh: round trip of every type with bit-exact coordinates and references, reading of
// versions 1-4, 2D files, skipped keywords and spellings, meshio's reading of what nhmd writes
// (positive volumes), Gmsh-written .mesh files, malformed input, and two pinned faults of the
// independent readers (Gmsh's MEDIT reader drops prisms and pyramids; meshio refuses version 3).
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <sstream>

#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "io_test_util.hpp"
#include "msh_test_util.hpp"

namespace nhmd::test {
namespace {

MeshArrays with_refs(MeshArrays m) {
  std::vector<std::int64_t> refs;
  for (std::size_t c = 0; c < m.num_cells(); ++c) refs.push_back(static_cast<std::int64_t>(c) * 3 - 4);
  m.cell_data.clear();
  m.cell_data["medit:ref"] = refs;
  return m;
}

std::string to_medit(const MeshArrays& m) {
  std::ostringstream os;
  io::format_medit(os, m);
  return os.str();
}

// MEDIT groups cells by type (Edges, Triangles, ..., Hexahedra): the order a round trip gives.
std::vector<std::size_t> medit_cell_order(const MeshArrays& m) {
  constexpr CellType order[] = {CellType::line,        CellType::triangle, CellType::quadrilateral, CellType::tetrahedron,
                                CellType::pyramid,     CellType::prism,    CellType::hexahedron};
  std::vector<std::size_t> out;
  for (CellType t : order)
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      if (m.cell_types[c] == t) out.push_back(c);
  return out;
}

TEST(MeditRoundTrip, EveryTypeBitExactWithReferences) {
  const MeshArrays m = with_refs(tagged_reference_mesh());
  const MeshArrays r = io::parse_medit(to_medit(m), "rt.mesh");
  validate_arrays(r, "read back");
  ASSERT_EQ(r.num_points(), m.num_points());
  for (std::size_t i = 0; i < m.num_points(); ++i)
    for (int k = 0; k < 3; ++k)
      EXPECT_EQ(std::bit_cast<std::uint64_t>(r.points[i][k]), std::bit_cast<std::uint64_t>(m.points[i][k])) << i;
  const auto order = medit_cell_order(m);
  ASSERT_EQ(r.num_cells(), order.size());
  for (std::size_t i = 0; i < order.size(); ++i) {
    EXPECT_EQ(r.cell_types[i], m.cell_types[order[i]]);
    const auto a = r.cell(i), b = m.cell(order[i]);
    EXPECT_TRUE(std::equal(a.begin(), a.end(), b.begin(), b.end())) << name(r.cell_types[i]);
    EXPECT_EQ(r.cell_data.at("medit:ref")[i], m.cell_data.at("medit:ref")[order[i]]);
  }
  EXPECT_EQ(to_medit(r), to_medit(io::parse_medit(to_medit(r), "again.mesh")));  // stable second pass
}

TEST(MeditRoundTrip, GmshPhysicalTagsBecomeReferences) {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data["gmsh:physical"] = {7, 6, 5, 4, 3, 2, 1};
  const MeshArrays r = io::parse_medit(to_medit(m), "phys.mesh");
  EXPECT_EQ(r.cell_data.at("medit:ref"), (std::vector<std::int64_t>{1, 2, 3, 4, 5, 6, 7}));
}

constexpr const char* kSmall =
    "MeshVersionFormatted {}\n"
    "# a comment line\n"
    "Dimension\n3\n"
    "Vertices\n5\n"
    "0 0 0 1\n1 0 0 1\n0 1 0 2\n0 0 1 2\n1 1 1 0\n"
    "Corners\n2\n1\n2\n"
    "RequiredVertices\n1\n3\n"
    "Ridges\n1\n1\n"
    "Normals\n1\n0 0 1\n"
    "NormalAtVertices\n1\n1 1\n"
    "Identifier\n\"made by hand\"\n"
    "Crack 2\n1 2 3 4\n"
    "Tetrahedra\n1\n1 2 3 4 9\n"
    "Hexaedra\n0\n"
    "Edges\n1\n1 5 -2\n"
    "End\n";

TEST(MeditRead, VersionsOneToFourAndSkippedKeywords) {
  for (int version = 1; version <= 4; ++version) {
    SCOPED_TRACE(version);
    const MeshArrays m = io::parse_medit(fmt::format(kSmall, version), "small.mesh");
    ASSERT_EQ(m.num_points(), 5u);
    EXPECT_EQ(m.points[4], (std::array<double, 3>{1, 1, 1}));
    ASSERT_EQ(m.num_cells(), 2u);
    EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::tetrahedron, CellType::line}));
    EXPECT_EQ(m.connectivity, (std::vector<index_t>{0, 1, 2, 3, 0, 4}));
    EXPECT_EQ(m.cell_data.at("medit:ref"), (std::vector<std::int64_t>{9, -2}));
  }
}

TEST(MeditRead, TwoDimensionalCrlfTabsCaseAndSpacing) {
  const std::string text =
      "MeshVersionFormatted 2\r\n\r\nDimension 2\r\nvertices\r\n4\r\n0.5\t0 0 \r\n1 0 0\r\n1 1\t3\r\n0 1 0\r\n"
      "QUADRILATERALS 1\r\n1 2 3 4 11   \r\nTriangles\r\n1\r\n1 2 3 12\r\nEND\r\n";
  const MeshArrays m = io::parse_medit(text, "flat.mesh");
  ASSERT_EQ(m.num_points(), 4u);
  EXPECT_EQ(m.points[0], (std::array<double, 3>{0.5, 0, 0}));
  EXPECT_EQ(m.points[2], (std::array<double, 3>{1, 1, 0}));
  EXPECT_EQ(m.cell_types, (std::vector<CellType>{CellType::quadrilateral, CellType::triangle}));
  EXPECT_EQ(m.cell_data.at("medit:ref"), (std::vector<std::int64_t>{11, 12}));
}

struct Case {
  const char* what;
  std::string data;
  const char* expect;
  int line;
};

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  const auto p = s.find(from);
  if (p == std::string::npos) throw std::logic_error("test bug: '" + from + "' not found");
  return s.replace(p, from.size(), to);
}

TEST(MeditMalformed, TableOfCases) {
  const std::string base = fmt::format(kSmall, 2);
  // base lines: 1 version, 2 comment, 3 Dimension, 4 "3", 5 Vertices, 6 "5", 7-11 vertices, ...
  const std::vector<Case> cases = {
      {"empty", "", "missing End keyword", 1},
      {"no End", replaced(base, "End\n", ""), "missing End keyword", 40},
      {"truncated vertices", base.substr(0, base.find("0 0 1 2")), "declared 5 vertices cannot fit in the 25 bytes", 6},
      {"truncated in a vertex", "MeshVersionFormatted 2\nDimension 3\nVertices\n1\n0.5 0.25", "unexpected end of file", 5},
      {"version 0", replaced(base, "MeshVersionFormatted 2", "MeshVersionFormatted 0"), "MeshVersionFormatted 0 out of range [1, 4]", 1},
      {"version 5", replaced(base, "MeshVersionFormatted 2", "MeshVersionFormatted 5"), "out of range [1, 4]", 1},
      {"no version", replaced(base, "MeshVersionFormatted 2", ""), "Vertices before MeshVersionFormatted", 5},
      {"dimension 4", replaced(base, "Dimension\n3", "Dimension\n4"), "Dimension 4 out of range [2, 3]", 4},
      {"vertices before dimension", replaced(base, "Dimension\n3\n", ""), "Vertices before Dimension", 3},
      {"huge vertex count", replaced(base, "Vertices\n5\n", "Vertices\n50000000\n"), "declared 50000000 vertices cannot fit", 6},
      {"negative vertex count", replaced(base, "Vertices\n5\n", "Vertices\n-5\n"), "negative number of vertices", 6},
      {"huge element count", replaced(base, "Tetrahedra\n1\n", "Tetrahedra\n10000000\n"), "declared 10000000 elements", 33},
      {"huge skipped count", replaced(base, "Corners\n2\n", "Corners\n2000000\n"), "declared 2000000 items", 13},
      {"nan coordinate", replaced(base, "1 0 0 1\n", "1 nan 0 1\n"), "not finite", 8},
      {"inf coordinate", replaced(base, "1 0 0 1\n", "1 0 INF 1\n"), "not finite", 8},
      {"index 0", replaced(base, "1 2 3 4 9", "1 2 0 4 9"), "vertex index 0 is not >= 1", 34},
      {"index past vertices", replaced(base, "1 2 3 4 9", "1 2 6 4 9"), "vertex index 6 out of range (the file has 5 vertices)", 34},
      {"index past vertices, late", replaced(base, "1 5 -2", "1 50 -2"), "vertex index 50 out of range", 39},
      {"index beyond 32 bits", replaced(base, "1 2 3 4 9", "1 2 99999999999 4 9"), "out of range", 34},
      {"text in element", replaced(base, "1 2 3 4 9", "1 2 three 4 9"), "expected an integer, found 'three'", 34},
      {"missing reference", replaced(base, "1 2 3 4 9\n", "1 2 3 4\n"), "expected an integer, found 'Hexaedra'", 35},
      {"number where a keyword goes", replaced(base, "End\n", "42\nEnd\n"), "expected a MEDIT keyword, found '42'", 40},
      {"second Vertices", replaced(base, "End\n", "Vertices\n0\nEnd\n"), "second Vertices", 40},
      {"second Dimension", replaced(base, "End\n", "Dimension 3\nEnd\n"), "second Dimension", 40},
  };
  for (const Case& c : cases) {
    SCOPED_TRACE(c.what);
    std::string msg;
    try {
      (void)io::parse_medit(c.data, "bad.mesh");
    } catch (const InputError& e) {
      msg = e.what();
    }
    EXPECT_NE(msg.find(c.expect), std::string::npos) << "message: " << msg;
    EXPECT_EQ(msg.rfind(fmt::format("bad.mesh:{}: ", c.line), 0), 0u) << "message: " << msg;
  }
}

TEST(MeditMalformed, EveryTruncationAndByteCorruptionIsHandled) {
  const std::string full = to_medit(with_refs(one_cell_of_each_type()));
  const std::size_t end = full.rfind("End");
  for (std::size_t n = 0; n < full.size(); ++n) {
    bool threw = false;
    try {
      (void)io::parse_medit(std::string_view(full).substr(0, n), "cut.mesh");
    } catch (const InputError&) {
      threw = true;
    }
    if (n < end + 3) {
      EXPECT_TRUE(threw) << "prefix of " << n << " bytes accepted";  // no End yet
    }
  }
  for (std::size_t i = 0; i < full.size(); ++i)
    for (char c : {'\0', '9', '-', 'x'}) {
      std::string s = full;
      s[i] = c;
      try {
        validate_arrays(io::parse_medit(s, "flip.mesh"), "corrupted read");
      } catch (const InputError&) {
      }
    }
}

// ---- independent readers -------------------------------------------------------------------

TEST(MeditCrossCheck, MeshioReadsEveryTypePositive) {
  TempDir tmp;
  const MeshArrays m = with_refs(one_cell_of_each_type());
  const std::string path = tmp.file("all.mesh");
  io::write_mesh(path, m);
  std::string raw;
  const auto reps = meshio_read({path}, tmp, &raw);
  ASSERT_EQ(reps.size(), 1u) << raw;
  ASSERT_TRUE(reps[0].ok) << reps[0].error;
  EXPECT_EQ(reps[0].points, m.num_points());
  const std::map<std::string, std::size_t> one_each = {{"hexahedron", 1}, {"wedge", 1}, {"pyramid", 1}, {"tetra", 1},
                                                       {"quad", 1},       {"triangle", 1}, {"line", 1}};
  EXPECT_EQ(reps[0].counts, one_each) << raw;
  for (const auto& [type, v] : reps[0].min_measure) EXPECT_GT(v, 0) << type << "\n" << raw;
  // meshio keeps MEDIT's section order, as nhmd does.
  std::vector<std::int64_t> expected;
  for (std::size_t c : medit_cell_order(m)) expected.push_back(m.cell_data.at("medit:ref")[c]);
  EXPECT_EQ(reps[0].cell_data.count("medit:ref") ? reps[0].cell_data.at("medit:ref") : std::vector<std::int64_t>{},
            expected);
}

// Known faults, pinned (README.md, "Independent readers"): Gmsh 4.8's MEDIT reader drops
// prisms and pyramids; meshio 5.0 refuses MeshVersionFormatted 3 (which nhmd reads). If either
// test starts failing, the fault is gone: update README.md and the cross-checks.
TEST(MeditKnownFaults, GmshDropsPrismsAndPyramidsMeshioRefusesVersion3) {
  TempDir tmp;
  const MeshArrays m = with_refs(one_cell_of_each_type());
  const std::string v2 = tmp.file("v2.mesh"), v3 = tmp.file("v3.mesh");
  io::write_mesh(v2, m);
  write_text_file(v3, replaced(to_medit(m), "MeshVersionFormatted 2", "MeshVersionFormatted 3"));
  EXPECT_EQ(io::read_mesh(v3).num_cells(), 7u);

  const GmshInspection g = gmsh_inspect({v2}, tmp, /*check=*/false);
  ASSERT_EQ(g.exit_code, 0) << g.output;
  EXPECT_EQ(g.files[0].read_nodes, m.num_points()) << g.output;
  EXPECT_EQ(g.files[0].hexes, 1u) << g.output;
  EXPECT_EQ(g.files[0].tets, 1u) << g.output;
  EXPECT_EQ(g.files[0].quads, 1u) << g.output;
  EXPECT_EQ(g.files[0].triangles, 1u) << g.output;
  EXPECT_EQ(g.files[0].prisms, 0u) << "Gmsh now reads MEDIT prisms:\n" << g.output;
  EXPECT_EQ(g.files[0].pyramids, 0u) << "Gmsh now reads MEDIT pyramids:\n" << g.output;

  std::string raw;
  const auto reps = meshio_read({v2, v3}, tmp, &raw);
  ASSERT_EQ(reps.size(), 2u) << raw;
  EXPECT_TRUE(reps[0].ok) << reps[0].error;
  EXPECT_FALSE(reps[1].ok) << "meshio now reads MEDIT version 3:\n" << raw;
}

// Gmsh writes .mesh files itself (hexahedra and tetrahedra: its writer drops prisms and
// pyramids too); nhmd reads them with Gmsh's counts and positive volumes, and with the same
// cells, by coordinates, as the MSH file Gmsh writes from the same mesh.
TEST(MeditCrossCheck, GmshWrittenMeditFiles) {
  TempDir tmp;
  const std::string geo = tmp.file("hexes");
  const std::string model =
      "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\nTransfinite Curve{:} = 3;\n"
      "Transfinite Surface{:};\nRecombine Surface{:};\nTransfinite Volume{1};\n"
      "Box(2) = {2, 0, 0, 1, 1, 1};\nMeshSize{PointsOf{Volume{2};}} = 0.6;\n"
      "Physical Volume(1) = {1, 2};\nPhysical Surface(2) = {1, 7};\n"
      "Mesh 3;\nMesh.Binary = 0;\nSave \"" + geo + ".mesh\";\nMesh.MshFileVersion = 4.1;\nSave \"" + geo + ".msh\";\n";
  const CommandResult made = gmsh_run_geo(tmp, "hexes", model);
  ASSERT_EQ(made.exit_code, 0) << made.output;
  const GmshInspection g = gmsh_inspect({geo + ".mesh"}, tmp, /*check=*/false);
  ASSERT_EQ(g.exit_code, 0) << g.output;
  const MeshArrays m = io::read_mesh(geo + ".mesh");
  const auto n = m.count_by_type();
  EXPECT_EQ(m.num_points(), g.files[0].read_nodes);
  EXPECT_EQ(n[static_cast<int>(CellType::hexahedron)], g.files[0].hexes);
  EXPECT_EQ(n[static_cast<int>(CellType::tetrahedron)], g.files[0].tets);
  EXPECT_EQ(n[static_cast<int>(CellType::quadrilateral)], g.files[0].quads);
  EXPECT_EQ(n[static_cast<int>(CellType::triangle)], g.files[0].triangles);
  EXPECT_GT(n[static_cast<int>(CellType::hexahedron)], 0u);
  EXPECT_GT(n[static_cast<int>(CellType::tetrahedron)], 0u);
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (dimension(m.cell_types[c]) == 3) {
      ASSERT_GT(signed_volume(m, c), 0) << name(m.cell_types[c]) << " " << c;
    }
  // Same volume cells as Gmsh's MSH file (nodes numbered differently; Gmsh prints MEDIT
  // coordinates with fewer digits): each cell matched by type and node coordinates in order.
  const MeshArrays msh = io::read_mesh(geo + ".msh");
  std::vector<std::size_t> volume_cells;
  for (std::size_t c = 0; c < msh.num_cells(); ++c)
    if (dimension(msh.cell_types[c]) == 3) volume_cells.push_back(c);
  std::size_t matched = 0, volumes = 0;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    if (dimension(m.cell_types[c]) != 3) continue;
    ++volumes;
    const auto a = m.cell(c);
    for (std::size_t d : volume_cells) {
      if (msh.cell_types[d] != m.cell_types[c]) continue;
      const auto b = msh.cell(d);
      bool same = true;
      for (std::size_t j = 0; j < a.size() && same; ++j)
        for (int k = 0; k < 3; ++k) same = same && std::abs(m.points[a[j]][k] - msh.points[b[j]][k]) < 1e-9;
      if (same) {
        ++matched;
        break;
      }
    }
  }
  EXPECT_EQ(volumes, volume_cells.size());
  EXPECT_EQ(matched, volumes);
}

}  // namespace
}  // namespace nhmd::test
