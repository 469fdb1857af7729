// MSH data sections: $NodeData / $ElementData / $ElementNodeData read in 2.2 and 4.1, ASCII and
// binary, from files Gmsh writes (a quality view of Plugin(AnalyseMeshQuality), saved with its
// mesh; one component per tet), compared with the values Gmsh printed in its ASCII file, parsed here on their own;
// $PhysicalNames kept; nhmd's own point and cell arrays (names, 1-3 components, integer cell
// data such as "origin") through a write/read round trip in every MSH variant, and read back by
// meshio (single-type mesh: meshio 5 fails on mixed-type $ElementData).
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

namespace nhmd {
namespace {

using test::TempDir;

// Gmsh meshes a unit box (tets), runs AnalyseMeshQuality (an $ElementData view, one value per
// element: minJ/maxJ) and saves the view with its mesh.
std::string make_gmsh_quality_file(const TempDir& d, const std::string& version, bool binary) {
  const std::string out = d.file("q" + version + (binary ? "b" : "a") + ".msh");
  test::write_text_file(d.file("q.geo"),
                        "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 1, 1, 1};\nMesh.MeshSizeMax = 0.5;\n"
                        "Mesh 3;\nPlugin(AnalyseMeshQuality).JacobianDeterminant = 1;\n"
                        "Plugin(AnalyseMeshQuality).CreateView = 1;\nPlugin(AnalyseMeshQuality).Run;\n"
                        "Mesh.MshFileVersion = " + version + ";\nMesh.Binary = " + (binary ? "1" : "0") +
                            ";\nPostProcessing.SaveMesh = 1;\nSave View[0] \"" + out + "\";\n");
  const auto r = test::run_command("gmsh " + test::shell_quote(d.file("q.geo")) + " -0 -v 2 2>&1");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  return out;
}


TEST(MshData, GmshQualityViewIsReadInEveryVariant) {
  const TempDir d;
  const std::string ascii22 = make_gmsh_quality_file(d, "2.2", false);
  const auto expected = test::ascii_msh_data(ascii22, "ElementData");
  ASSERT_GT(expected.size(), 10u);
  for (const auto& [version, binary] : std::vector<std::pair<std::string, bool>>{
           {"2.2", false}, {"2.2", true}, {"4.1", false}, {"4.1", true}}) {
    const std::string f = make_gmsh_quality_file(d, version, binary);
    MeshArrays m;
    ASSERT_NO_THROW(m = io::read_mesh(f)) << f;
    // One component (minJ/maxJ); all 1 for linear tets, so it is read back as integer cell data
    // (the rule for integral one-component $ElementData); a cell field otherwise.
    std::vector<double> values;
    if (m.cell_fields.count("minJ/maxJ 3D")) {
      EXPECT_EQ(m.cell_fields.at("minJ/maxJ 3D").components, 1) << f;
      values = m.cell_fields.at("minJ/maxJ 3D").values;
    } else {
      ASSERT_EQ(m.cell_data.count("minJ/maxJ 3D"), 1u) << f;
      for (std::int64_t v : m.cell_data.at("minJ/maxJ 3D")) values.push_back(static_cast<double>(v));
    }
    ASSERT_EQ(values.size(), m.num_cells()) << f;
    // Gmsh numbers the tets after the lower-dimensional elements; nhmd keeps file order, so
    // the tets are the last expected.size() cells, in tag order.
    std::size_t tets = 0;
    for (CellType t : m.cell_types) tets += t == CellType::tetrahedron;
    ASSERT_EQ(tets, expected.size()) << f;
    std::size_t c = m.num_cells() - tets, bad = 0;
    for (const auto& [tag, v] : expected) {
      bad += std::fabs(values[c] - v[0]) > 1e-15 * std::max(1.0, std::fabs(v[0]));
      ++c;
    }
    EXPECT_EQ(bad, 0u) << f;
  }
}

MeshArrays tets_with_data() {
  MeshArrays m;
  m.points = {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {1, 1, 1}};
  m.add_cell(CellType::tetrahedron, {0, 1, 2, 3});
  m.add_cell(CellType::tetrahedron, {1, 2, 3, 4});
  m.point_data["temperature"] = DataArray{1, {0.1, 0.2, 0.30000000000000004, -4e-300, 1e300}};
  m.point_data["displacement"] = DataArray{3, {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 1.0 / 3}};
  m.cell_fields["quality"] = DataArray{1, {0.5, 0.25}};
  m.cell_fields["stress xy"] = DataArray{2, {1.5, -2.5, 3.5, 1e-7}};
  m.cell_data["gmsh:physical"] = {7, 8};
  m.cell_data["gmsh:geometrical"] = {1, 1};
  m.cell_data["origin"] = {2, 3};
  m.physical_names[{3, 7}] = "part a";
  m.physical_names[{3, 8}] = "part \"b\"";
  return m;
}

TEST(MshData, ArraysAndPhysicalNamesSurviveEveryVariant) {
  const TempDir d;
  const MeshArrays m = tets_with_data();
  for (const std::string version : {"2.2", "4.1"})
    for (bool binary : {false, true}) {
      const std::string f = d.file("t" + version + (binary ? "b" : "a") + ".msh");
      io::write_mesh(f, m, {binary, version});
      const MeshArrays r = io::read_mesh(f);
      for (const auto& [name, a] : m.point_data) {
        ASSERT_EQ(r.point_data.count(name), 1u) << f << " " << name;
        EXPECT_EQ(r.point_data.at(name).components, a.components) << f << " " << name;
        EXPECT_EQ(r.point_data.at(name).values, a.values) << f << " " << name;  // bit for bit
      }
      for (const auto& [name, a] : m.cell_fields) {
        ASSERT_EQ(r.cell_fields.count(name), 1u) << f << " " << name;
        EXPECT_EQ(r.cell_fields.at(name).components, a.components) << f << " " << name;
        EXPECT_EQ(r.cell_fields.at(name).values, a.values) << f << " " << name;
      }
      // The physical tags and "origin" as integers; the elementary tags too in 2.2 (4.1 gives each
      // (entity, physical) pair its own entity: msh_write.cpp).
      EXPECT_EQ(r.cell_data.at("gmsh:physical"), m.cell_data.at("gmsh:physical")) << f;
      EXPECT_EQ(r.cell_data.at("origin"), m.cell_data.at("origin")) << f;
      if (version == "2.2") {
        EXPECT_EQ(r.cell_data, m.cell_data) << f;
      }
      EXPECT_EQ(r.physical_names.at({3, 7}), "part a") << f;
      EXPECT_EQ(r.physical_names.at({3, 8}), "part 'b'") << f;  // a quote cannot be written
    }
}

TEST(MshData, MeshioReadsTheArrays) {
  const TempDir d;
  const MeshArrays m = tets_with_data();
  const std::string script =
      "import sys, meshio\n"
      "m = meshio.read(sys.argv[1])\n"
      "for k in sorted(m.point_data): print('point', k, ' '.join(repr(float(x)) for x in m.point_data[k].flatten()))\n"
      "for k in sorted(m.cell_data): print('cell', k, ' '.join(repr(float(x)) for b in m.cell_data[k] for x in b.flatten()))\n"
      "print('names', sorted(m.field_data))\n";
  test::write_text_file(d.file("read.py"), script);
  for (const std::string version : {"2.2", "4.1"})
    for (bool binary : {false, true}) {
      const std::string f = d.file("t" + version + (binary ? "b" : "a") + ".msh");
      io::write_mesh(f, m, {binary, version});
      const auto r = test::run_command(std::string(test::meshio_python) + " " + test::shell_quote(d.file("read.py")) +
                                       " " + test::shell_quote(f) + " 2>&1");
      ASSERT_EQ(r.exit_code, 0) << f << "\n" << r.output;
      EXPECT_NE(r.output.find("point temperature 0.1 0.2 0.30000000000000004 -4e-300 1e+300"), std::string::npos)
          << f << "\n" << r.output;
      EXPECT_NE(r.output.find("point displacement 0.0 1.0 2.0"), std::string::npos) << f << "\n" << r.output;
      EXPECT_NE(r.output.find("0.3333333333333333"), std::string::npos) << f << "\n" << r.output;
      EXPECT_NE(r.output.find("cell quality 0.5 0.25"), std::string::npos) << f << "\n" << r.output;
      EXPECT_NE(r.output.find("cell stress xy 1.5 -2.5 3.5 1e-07"), std::string::npos) << f << "\n" << r.output;
      EXPECT_NE(r.output.find("cell origin 2.0 3.0"), std::string::npos) << f << "\n" << r.output;
      EXPECT_NE(r.output.find("'part a'"), std::string::npos) << f << "\n" << r.output;
    }
}

TEST(MshData, BadDataSectionsNameTheFileAndPlace) {
  const TempDir d;
  const std::string head =
      "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n$EndNodes\n"
      "$Elements\n1\n1 4 2 0 1 1 2 3 4\n$EndElements\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"$NodeData\n1\n\"t\"\n1\n0\n3\n0\n1\n2\n1 5\n9 6\n$EndNodeData\n", "refers to node 9"},
      {"$ElementData\n1\n\"t\"\n1\n0\n3\n0\n1\n1\n7 5\n$EndElementData\n", "refers to element 7"},
      {"$NodeData\n1\n\"t\"\n1\n0\n2\n0\n1\n$EndNodeData\n", "integer tags"},
      {"$NodeData\n1\n\"t\"\n1\n0\n3\n0\n0\n1\n1 5\n$EndNodeData\n", "components"},
      {"$NodeData\n1\n\"t\"\n1\n0\n3\n0\n1\n99999999\n1 5\n$EndNodeData\n", "cannot fit"},
  };
  for (const auto& [section, why] : cases) {
    const std::string f = d.file("bad.msh");
    test::write_text_file(f, head + section);
    try {
      (void)io::read_mesh(f);
      ADD_FAILURE() << "accepted: " << section;
    } catch (const InputError& e) {
      const std::string msg = e.what();
      EXPECT_NE(msg.find("bad.msh:"), std::string::npos) << msg;
      EXPECT_NE(msg.find(why), std::string::npos) << msg;
    }
  }
}

}  // namespace
}  // namespace nhmd
