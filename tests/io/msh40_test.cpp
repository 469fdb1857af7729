// MSH 4.0 (issue 18): the files of data/msh40 (Gmsh 4.8.4's ASCII 4.0, the binary 4.0
// transcription of ascii40_to_binary.py in both byte orders, meshio 5.0's binary 4.0 writer; see
// its make.sh) read as the same mesh saved by Gmsh as 4.1: same points bit for bit, cells,
// tags, physical names and node/element numbers; their $NodeData/$ElementData views as the
// values of Gmsh's ASCII text, parsed here on their own. MSH 1 is refused naming "MSH 1" and the
// versions to re-save it as; malformed 4.0 files name the file and the line or byte offset.
#include <gtest/gtest.h>

#include <cmath>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include "io/io_test_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "support/msh_sections.hpp"

namespace nhmd::test {
namespace {

std::string data_file(const std::string& name) { return std::string(NHMD_SOURCE_DIR) + "/data/msh40/" + name; }

std::string read_error(const std::string& path) {
  try {
    (void)io::read_mesh(path);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

std::string read_error_of(const std::string& text, const std::string& name = "t.msh") {
  try {
    (void)io::parse_msh(text, name);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}


void expect_same_as_41(const MeshArrays& m, const MeshArrays& ref, bool tags_and_entities) {
  EXPECT_EQ(m.points, ref.points);  // bit for bit: the same decimal text, or its binary transcription
  EXPECT_EQ(m.cell_types, ref.cell_types);
  EXPECT_EQ(m.offsets, ref.offsets);
  EXPECT_EQ(m.connectivity, ref.connectivity);
  ASSERT_EQ(m.num_points(), ref.num_points());
  for (std::size_t v = 0; v < m.num_points(); ++v) ASSERT_EQ(m.node_file_id(v), ref.node_file_id(v)) << v;
  if (!tags_and_entities) return;
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), ref.cell_data.at("gmsh:physical"));
  EXPECT_EQ(m.cell_data.at("gmsh:geometrical"), ref.cell_data.at("gmsh:geometrical"));
  EXPECT_EQ(m.physical_names, ref.physical_names);
  for (std::size_t c = 0; c < m.num_cells(); ++c) ASSERT_EQ(m.cell_file_id(c), ref.cell_file_id(c)) << c;
}

TEST(Msh40, GmshsAsciiAndBinaryFilesReadAsTheSameMeshSavedAs41) {
  const MeshArrays ref = io::read_mesh(data_file("hybrid-41.msh"));
  ASSERT_EQ(ref.num_points(), 60u);
  ASSERT_EQ(ref.num_cells(), 109u);
  ASSERT_EQ(ref.physical_names.size(), 4u);
  // The reference has every 3D type (the 4.0 readers of each block kind are exercised).
  const auto counts = ref.count_by_type();
  for (const CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid, CellType::tetrahedron})
    EXPECT_GT(counts[static_cast<std::size_t>(t)], 0u) << name(t);
  for (const char* f : {"hybrid-40.msh", "hybrid-40-f.msh", "hybrid-40-icn.msh", "hybrid-40b.msh", "hybrid-40b-be.msh"}) {
    SCOPED_TRACE(f);
    MeshArrays m;
    ASSERT_NO_THROW(m = io::read_mesh(data_file(f)));
    expect_same_as_41(m, ref, true);
    for (std::size_t k = 0; k < m.num_cells(); ++k)
      if (dimension(m.cell_types[k]) == 3) {
        EXPECT_GT(signed_volume(m, k), 0) << m.typed_cell_name(k);
      }
  }
}

TEST(Msh40, MeshiosBinaryWriterIsReadToo) {
  // meshio 5.0 writes no $Entities, one entity tag and element tags from 0: the same points and
  // cells, no physical groups.
  const MeshArrays ref = io::read_mesh(data_file("hybrid-41.msh"));
  MeshArrays m;
  ASSERT_NO_THROW(m = io::read_mesh(data_file("hybrid-40b-meshio.msh")));
  expect_same_as_41(m, ref, false);
  for (const std::int64_t p : m.cell_data.at("gmsh:physical")) ASSERT_EQ(p, 0);
  for (std::size_t c = 0; c < m.num_cells(); ++c) ASSERT_EQ(m.cell_file_id(c), static_cast<std::int64_t>(c));
}

TEST(Msh40, DataViewsAreTheValuesOfGmshsText) {
  // $NodeData "f" (3 components) and $ElementData "ICN 3D" (one value per 3D element, NaN on
  // the 2D ones), in ASCII and in both binary transcriptions; the ICN view also as Gmsh saved it
  // in 4.1.
  const auto f = ascii_msh_data(data_file("hybrid-40-f.msh"), "NodeData");
  const auto icn = ascii_msh_data(data_file("hybrid-40-icn.msh"), "ElementData");
  ASSERT_EQ(f.size(), 60u);
  ASSERT_GT(icn.size(), 50u);
  const MeshArrays icn41 = io::read_mesh(data_file("hybrid-41-icn.msh"));
  ASSERT_EQ(icn41.cell_fields.count("ICN 3D"), 1u);
  for (const char* file : {"hybrid-40-f.msh", "hybrid-40-icn.msh", "hybrid-40b.msh", "hybrid-40b-be.msh"}) {
    SCOPED_TRACE(file);
    const MeshArrays m = io::read_mesh(data_file(file));
    const std::string name(file);
    if (name != "hybrid-40-icn.msh") {
      ASSERT_EQ(m.point_data.count("f"), 1u);
      const DataArray& a = m.point_data.at("f");
      ASSERT_EQ(a.components, 3);
      ASSERT_EQ(a.values.size(), 3 * m.num_points());
      for (std::size_t v = 0; v < m.num_points(); ++v) {
        const auto& want = f.at(m.node_file_id(v));
        for (int k = 0; k < 3; ++k) ASSERT_EQ(a.values[3 * v + k], want[k]) << m.node_name(v);
        // (x, 2y, x + 2y + 3z), as make.sh wrote them (Gmsh's %.16g keeps 16 digits).
        const auto& p = m.points[v];
        EXPECT_NEAR(a.values[3 * v + 2], p[0] + 2 * p[1] + 3 * p[2], 1e-14) << m.node_name(v);
      }
    }
    if (name != "hybrid-40-f.msh") {
      ASSERT_EQ(m.cell_fields.count("ICN 3D"), 1u);
      const DataArray& a = m.cell_fields.at("ICN 3D");
      ASSERT_EQ(a.components, 1);
      ASSERT_EQ(a.values.size(), m.num_cells());
      std::size_t valued = 0;
      for (std::size_t c = 0; c < m.num_cells(); ++c) {
        const auto it = icn.find(m.cell_file_id(c));
        if (it == icn.end()) {
          EXPECT_TRUE(std::isnan(a.values[c])) << m.cell_name(c);
          continue;
        }
        ++valued;
        ASSERT_EQ(a.values[c], it->second[0]) << m.cell_name(c);
        ASSERT_EQ(a.values[c], icn41.cell_fields.at("ICN 3D").values[c]) << m.cell_name(c);
      }
      EXPECT_EQ(valued, icn.size());
    }
  }
}

TEST(Msh40, Msh1IsRefusedNamingItAndTheVersionsToReSaveAs) {
  const std::string path = data_file("hybrid-msh1.msh");
  const std::string e = read_error(path);
  EXPECT_NE(e.find(path + ":1: "), std::string::npos) << e;
  EXPECT_NE(e.find("MSH 1"), std::string::npos) << e;
  EXPECT_NE(e.find("2.2 or 4.1"), std::string::npos) << e;
  // The command line: exit 2 (bad input), the message on stderr.
  const auto r = run_command(std::string(NHMD_CLI) + " info " + shell_quote(path) + " 2>&1");
  EXPECT_EQ(r.exit_code, 2) << r.output;
  EXPECT_NE(r.output.find("MSH 1"), std::string::npos) << r.output;
  // An $ELM first is MSH 1 too.
  EXPECT_NE(read_error_of("$ELM\n0\n$ENDELM\n").find("MSH 1"), std::string::npos);
}

// A small hand-written ASCII 4.0 file (one tet), and what a malformed one says.
const char* kTet40 =
    "$MeshFormat\n4 0 8\n$EndMeshFormat\n"
    "$Entities\n1 0 0 1\n5 0 0 0 0 0 0 0\n9 0 0 0 1 1 1 1 7 0\n$EndEntities\n"
    "$Nodes\n2 4\n5 0 0 1\n11 0 0 0\n9 3 0 3\n12 1 0 0\n13 0 1 0\n14 0 0 1\n$EndNodes\n"
    "$Elements\n1 1\n9 3 4 1\n70 11 12 13 14\n$EndElements\n";

TEST(Msh40, HandWrittenFileKeepsTagsAndEntityPhysicals) {
  const MeshArrays m = io::parse_msh(kTet40, "t.msh");
  ASSERT_EQ(m.num_points(), 4u);
  ASSERT_EQ(m.num_cells(), 1u);
  EXPECT_EQ(m.cell_types[0], CellType::tetrahedron);
  EXPECT_EQ(m.cell_file_id(0), 70);
  EXPECT_EQ(m.node_file_id(3), 14);
  EXPECT_EQ(m.cell_data.at("gmsh:geometrical"), std::vector<std::int64_t>{9});
  EXPECT_EQ(m.cell_data.at("gmsh:physical"), std::vector<std::int64_t>{7});  // volume 9's physical group
  EXPECT_EQ(m.points[1], (std::array<double, 3>{1, 0, 0}));
}

TEST(Msh40, MalformedFilesNameTheFileAndThePlace) {
  const std::string good = kTet40;
  const auto swap = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t p = s.find(from);
    EXPECT_NE(p, std::string::npos) << from;
    return s.replace(p, from.size(), to);
  };
  struct Bad {
    std::string text;
    const char* place;
    const char* says;
  };
  const Bad cases[] = {
      {swap("4 0 8", "4 0 4"), "t.msh:2: ", "data-size 4"},
      {swap("9 3 0 3", "9 4 0 3"), "t.msh:13: ", "entity dimension 4"},  // 4.0: the tag comes first
      {swap("70 11 12 13 14", "70 11 12 13 15"), "t.msh:21: ", "node 15"},
      {swap("1 1\n9 3 4 1", "1 2\n9 3 4 1"), "t.msh:", "declares 2 elements"},
      {swap("2 4\n", "2 5\n"), "t.msh:", "declares 5 nodes"},
      {good.substr(0, good.find("$EndNodes")), "t.msh:", "$EndNodes"},
  };
  for (const Bad& b : cases) {
    const std::string e = read_error_of(b.text);
    EXPECT_NE(e.find(b.place), std::string::npos) << e << "\n" << b.text;
    EXPECT_NE(e.find(b.says), std::string::npos) << e << "\n" << b.text;
  }
  // Binary 4.0 cut in its $Elements: the byte offset.
  std::ifstream in(data_file("hybrid-40b.msh"), std::ios::binary);
  const std::string bin((std::istreambuf_iterator<char>(in)), {});
  const std::size_t at = bin.find("$Elements\n");
  ASSERT_NE(at, std::string::npos);
  const std::string e = read_error_of(bin.substr(0, at + 200), "b.msh");
  EXPECT_NE(e.find("b.msh: byte "), std::string::npos) << e;
}

}  // namespace
}  // namespace nhmd::test
