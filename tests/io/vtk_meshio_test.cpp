// meshio cross-checks of the VTK formats, both ways:
// - every cell type written by nhmd (.vtk 4.2 ASCII/binary, .vtu ASCII/binary) is read back by
//   meshio with the right counts, cell data and positive volumes (meshio_volumes.py, VTK order);
// - files meshio writes itself (.vtu ASCII, binary raw/zlib, UInt32/UInt64 headers; .vtk 4.2
//   and 5.1, ASCII and binary) are read by nhmd with the same cells and coordinates.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <cmath>

#include "io/mesh_io.hpp"
#include "io_test_util.hpp"
#include "mesh/error.hpp"

namespace nhmd::test {
namespace {

MeshArrays test_mesh() {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data["gmsh:physical"] = {11, 12, 13, -14, 15, 16, 17};
  return m;
}

const std::map<std::string, std::size_t> kOnePerType = {{"hexahedron", 1}, {"wedge", 1}, {"pyramid", 1}, {"tetra", 1},
                                                         {"quad", 1},       {"triangle", 1}, {"line", 1}};

TEST(VtkMeshio, ReadsEveryCellTypeNhmdWritesWithPositiveVolume) {
  TempDir tmp;
  const MeshArrays m = test_mesh();
  std::vector<std::string> files;
  for (const char* ext : {"vtk", "vtu"})
    for (bool binary : {false, true}) {
      files.push_back(tmp.file(fmt::format("nhmd_{}.{}", binary ? "binary" : "ascii", ext)));
      io::write_mesh(files.back(), m, {.binary = binary});
    }
  const auto reps = meshio_reports(files);
  for (std::size_t f = 0; f < files.size(); ++f) {
    SCOPED_TRACE(files[f]);
    const MeshioReport& rep = reps[f];
    ASSERT_EQ(rep.exit_code, 0) << rep.output;
    EXPECT_EQ(rep.points, m.num_points());
    EXPECT_EQ(rep.counts(), kOnePerType) << rep.output;
    ASSERT_TRUE(rep.cell_data.count("gmsh:physical")) << rep.output;
    EXPECT_EQ(rep.cell_data.at("gmsh:physical"), m.cell_data.at("gmsh:physical"));
    for (std::size_t c = 0; c < m.num_cells(); ++c) {
      const std::string type(name(m.cell_types[c]));
      if (dimension(m.cell_types[c]) == 3) {
        // Same cell, same decomposition: meshio's volume equals ours.
        EXPECT_GT(rep.min_measure(type), 0) << type << "\n" << rep.output;
        EXPECT_NEAR(rep.min_measure(type), signed_volume(m, c), 1e-12) << type;
      } else {
        EXPECT_GT(rep.min_measure(type), 0.1) << type << "\n" << rep.output;
      }
    }
  }
}

// meshio builds the mesh from our arrays (meshio 5 keeps wedges in Gmsh order, as we do, and
// permutes them itself for VTK) and writes every variant it can; nhmd must read each back as
// the mesh we started from.
TEST(VtkMeshio, NhmdReadsWhatMeshioWrites) {
  TempDir tmp;
  const MeshArrays m = test_mesh();
  std::string pts, cells, data;
  for (const auto& p : m.points) pts += fmt::format("[{},{},{}],", p[0], p[1], p[2]);
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    cells += fmt::format("('{}', [[{}]]),", name(m.cell_types[c]), fmt::join(m.cell(c), ","));
    data += fmt::format("numpy.array([{}], dtype=numpy.int32),", m.cell_data.at("gmsh:physical")[c]);
  }
  const std::vector<std::pair<std::string, std::string>> variants = {
      {"ascii.vtu", "binary=False"},
      {"raw32.vtu", "binary=True, compression=None"},
      {"raw64.vtu", "binary=True, compression=None, header_type='UInt64'"},
      {"zlib32.vtu", "binary=True, compression='zlib'"},
      {"zlib64.vtu", "binary=True, compression='zlib', header_type='UInt64'"},
      {"lzma.vtu", "binary=True, compression='lzma'"},
      // meshio 5.0 registers "vtk42" for its 4.2 writer and "vtk" for the 5.1 one.
      {"ascii42.vtk", "binary=False, file_format='vtk42'"},
      {"binary42.vtk", "binary=True, file_format='vtk42'"},
      {"ascii51.vtk", "binary=False"},
      {"binary51.vtk", "binary=True"},
  };
  std::string py = fmt::format(
      "import meshio, numpy\n"
      "mesh = meshio.Mesh(numpy.array([{}]), [{}], cell_data={{'gmsh:physical': [{}]}})\n",
      pts, cells, data);
  for (const auto& [file, args] : variants) py += fmt::format("meshio.write('{}', mesh, {})\n", tmp.file(file), args);
  write_text_file(tmp.file("make.py"), py);
  const auto made = run_command(fmt::format("{} {} 2>&1", meshio_python, shell_quote(tmp.file("make.py"))));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  for (const auto& [file, args] : variants) {
    SCOPED_TRACE(file);
    if (file == "lzma.vtu") {
      try {
        (void)io::read_mesh(tmp.file(file));
        ADD_FAILURE() << "read an LZMA-compressed file";
      } catch (const InputError& e) {
        EXPECT_NE(std::string(e.what()).find("vtkLZMADataCompressor"), std::string::npos) << e.what();
      }
      continue;
    }
    const MeshArrays r = io::read_mesh(tmp.file(file));
    EXPECT_EQ(r.cell_types, m.cell_types);
    EXPECT_EQ(r.offsets, m.offsets);
    EXPECT_EQ(r.connectivity, m.connectivity);
    EXPECT_EQ(r.cell_data, m.cell_data);
    ASSERT_EQ(r.num_points(), m.num_points());
    // meshio writes ASCII .vtu floats with 12 significant digits; everything else exactly.
    const bool exact = file != "ascii.vtu";
    for (std::size_t i = 0; i < m.num_points(); ++i)
      for (int k = 0; k < 3; ++k) {
        if (exact) EXPECT_EQ(r.points[i][k], m.points[i][k]) << "point " << i;
        else EXPECT_NEAR(r.points[i][k], m.points[i][k], 1e-10 * std::max(1.0, std::fabs(m.points[i][k])));
      }
    for (std::size_t c = 0; c < r.num_cells(); ++c)
      if (dimension(r.cell_types[c]) == 3) {
        EXPECT_GT(signed_volume(r, c), 0) << name(r.cell_types[c]);
      }
  }
}

}  // namespace
}  // namespace nhmd::test
