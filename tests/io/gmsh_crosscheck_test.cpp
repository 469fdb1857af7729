// MSH files checked against the independent readers: every cell type nhmd writes (2.2 and 4.1,
// ASCII and binary) is read by Gmsh 4.8 with the same counts and no negative volume
// (`gmsh -check`), re-saved by Gmsh with the same cells and physical tags, and read by meshio
// with positive volumes; and files Gmsh writes itself from small .geo models (hex, prism, tet,
// pyramid, quad, triangle and line cells, boundary cells through physical groups) are read by
// nhmd with the counts Gmsh reports and positive volumes in nhmd's order.
#include <gtest/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <set>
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
  const char* gmsh_format;  // for gmsh -format
};
constexpr Variant kVariants[] = {
    {"4.1", false, "msh41"}, {"4.1", true, "msh41"}, {"2.2", false, "msh22"}, {"2.2", true, "msh22"}};

std::string variant_name(const Variant& v) { return fmt::format("{} {}", v.version, v.binary ? "binary" : "ascii"); }
std::string variant_file(const Variant& v) {
  return fmt::format("v{}{}.msh", v.version[0], v.binary ? "bin" : "asc");
}

// The seven reference cells with the tags of tagged_reference_mesh() (without its extreme
// isolated nodes, which would only test Gmsh's geometric tolerances).
MeshArrays tagged_cells() {
  MeshArrays m = one_cell_of_each_type();
  m.cell_data = tagged_reference_mesh().cell_data;
  return m;
}

TEST(GmshCrossCheck, NhmdMshEveryTypePositiveInGmsh) {
  TempDir tmp;
  const MeshArrays m = tagged_cells();
  std::vector<std::string> files;
  for (const Variant& v : kVariants) {
    files.push_back(tmp.file(variant_file(v)));
    io::write_mesh(files.back(), m, {.binary = v.binary, .msh_version = v.version});
  }
  // One gmsh run for the four files: Gmsh reports the copies as duplicates of each other (an
  // "Error" line and exit code 1), which says nothing about the files; the signs are per element.
  const GmshInspection g = gmsh_inspect(files, tmp, /*check=*/true);
  ASSERT_TRUE(g.checked) << g.output;
  EXPECT_EQ(g.negative, 0u) << g.output;
  EXPECT_EQ(g.zero, 0u) << g.output;
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(variant_name(kVariants[i]));
    const GmshFileCounts& c = g.files[i];
    EXPECT_EQ(c.read_nodes, m.num_points()) << g.output;
    EXPECT_EQ(c.read_elements, 7u) << g.output;
    EXPECT_EQ(c.nodes, m.num_points());
    EXPECT_EQ(c.hexes, 1u);
    EXPECT_EQ(c.prisms, 1u);
    EXPECT_EQ(c.pyramids, 1u);
    EXPECT_EQ(c.tets, 1u);
    EXPECT_EQ(c.quads, 1u);
    EXPECT_EQ(c.triangles, 1u);
  }
}

// The check can fail: a prism in VTK order written as if it were Gmsh's is negative in Gmsh.
TEST(GmshCrossCheck, GmshCheckReportsAMirroredPrism) {
  TempDir tmp;
  MeshArrays m = one_cell_of_each_type();
  const index_t b = m.offsets[1];
  std::array<index_t, 6> p{};
  for (int i = 0; i < 6; ++i) p[i] = m.connectivity[b + prism_vtk_permutation[i]];
  std::copy(p.begin(), p.end(), m.connectivity.begin() + b);
  const std::string path = tmp.file("mirrored.msh");
  io::write_mesh(path, m);
  const GmshInspection g = gmsh_inspect({path}, tmp, /*check=*/true);
  EXPECT_TRUE(g.checked) << g.output;
  EXPECT_EQ(g.negative, 1u) << g.output;
  const auto rep = meshio_read({path}, tmp);
  ASSERT_EQ(rep.size(), 1u);
  ASSERT_TRUE(rep[0].ok) << rep[0].error;
  EXPECT_LT(rep[0].min_measure.at("wedge"), 0);
  EXPECT_GT(rep[0].min_measure.at("hexahedron"), 0);
}

// Gmsh reads our file and writes it again; nhmd reads Gmsh's copy. Gmsh regroups nodes and
// elements by entity, so cells are matched by type (one of each): same node coordinates in the
// same order (Gmsh prints 16 significant digits: equal to 1e-14) and the same physical tag.
TEST(GmshCrossCheck, GmshResavesNhmdMshWithSameCellsAndTags) {
  TempDir tmp;
  const MeshArrays m = tagged_cells();
  for (std::size_t i = 0; i < std::size(kVariants); ++i) {
    const Variant& v = kVariants[i];
    {
      const char* out_format = i % 2 == 0 ? "msh22" : "msh41";  // each writer variant once, both Gmsh outputs
      SCOPED_TRACE(fmt::format("{} -> gmsh {}", variant_name(v), out_format));
      const std::string path = tmp.file(variant_file(v));
      const std::string copy = tmp.file(std::string("gmsh_") + out_format + ".msh");
      io::write_mesh(path, m, {.binary = v.binary, .msh_version = v.version});
      const CommandResult r =
          run_command(fmt::format("gmsh {} -save -format {} -o {} 2>&1", shell_quote(path), out_format, shell_quote(copy)));
      ASSERT_EQ(r.exit_code, 0) << r.output;
      const MeshArrays g = io::read_mesh(copy);
      ASSERT_EQ(g.num_points(), m.num_points());
      ASSERT_EQ(g.num_cells(), m.num_cells());
      for (std::size_t gc = 0; gc < g.num_cells(); ++gc) {
        const std::size_t mc = static_cast<std::size_t>(g.cell_types[gc]);  // m has cell t = type t
        ASSERT_EQ(m.cell_types[mc], g.cell_types[gc]);
        EXPECT_EQ(g.cell_data.at("gmsh:physical")[gc], m.cell_data.at("gmsh:physical")[mc]) << name(g.cell_types[gc]);
        const auto gn = g.cell(gc);
        const auto mn = m.cell(mc);
        for (std::size_t j = 0; j < gn.size(); ++j)
          for (int k = 0; k < 3; ++k)
            EXPECT_NEAR(g.points[gn[j]][k], m.points[mn[j]][k], 1e-14) << name(g.cell_types[gc]) << " node " << j;
      }
    }
  }
}

// meshio 5.0 reads every variant with positive volumes in its own (Gmsh-like) order and the
// same tags.
TEST(GmshCrossCheck, NhmdMshEveryTypePositiveInMeshio) {
  TempDir tmp;
  const MeshArrays m = tagged_cells();
  std::vector<std::string> files;
  for (const Variant& v : kVariants) {
    files.push_back(tmp.file(variant_file(v)));
    io::write_mesh(files.back(), m, {.binary = v.binary, .msh_version = v.version});
  }
  std::string raw;
  const auto reps = meshio_read(files, tmp, &raw);
  ASSERT_EQ(reps.size(), files.size()) << raw;
  const std::map<std::string, std::size_t> one_each = {{"hexahedron", 1}, {"wedge", 1}, {"pyramid", 1}, {"tetra", 1},
                                                       {"quad", 1},       {"triangle", 1}, {"line", 1}};
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(variant_name(kVariants[i]));
    const MeshioFile& r = reps[i];
    ASSERT_TRUE(r.ok) << r.error;
    EXPECT_EQ(r.points, m.num_points());
    EXPECT_EQ(r.counts, one_each) << raw;
    for (const auto& [type, v] : r.min_measure) EXPECT_GT(v, 0) << type << "\n" << raw;
    EXPECT_EQ(r.cell_data.count("gmsh:physical") ? r.cell_data.at("gmsh:physical") : std::vector<std::int64_t>{},
              m.cell_data.at("gmsh:physical"));
    EXPECT_EQ(r.cell_data.count("gmsh:geometrical") ? r.cell_data.at("gmsh:geometrical") : std::vector<std::int64_t>{},
              m.cell_data.at("gmsh:geometrical"));
  }
}

// Each cell as "type|x,y,z;...|physical|geometrical" (exact coordinates), sorted.
std::vector<std::string> canonical_cells(const MeshArrays& m) {
  std::vector<std::string> out;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    std::string s(name(m.cell_types[c]));
    s += "|";
    for (index_t v : m.cell(c)) s += fmt::format("{},{},{};", m.points[v][0], m.points[v][1], m.points[v][2]);
    s += fmt::format("|{}|{}", m.cell_data.at("gmsh:physical")[c], m.cell_data.at("gmsh:geometrical")[c]);
    out.push_back(std::move(s));
  }
  std::sort(out.begin(), out.end());
  return out;
}

// ---- files written by Gmsh ---------------------------------------------------------------

struct GeoModel {
  const char* name;
  const char* geo;
  std::set<std::int64_t> physical;  // the physical group ids the model defines
};

const GeoModel kModels[] = {
    {"hex",
     R"(SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 0.5};
Transfinite Curve{:} = 4;
Transfinite Surface{:};
Recombine Surface{:};
Transfinite Volume{1};
Physical Volume(1) = {1};
Physical Surface(2) = {1, 2, 3, 4, 5, 6};
Physical Curve(3) = {1, 2};
)",
     {1, 2, 3}},
    {"prism",
     R"(lc = 0.4;
Point(1) = {0, 0, 0, lc}; Point(2) = {1, 0, 0, lc}; Point(3) = {0, 1, 0, lc};
Line(1) = {1, 2}; Line(2) = {2, 3}; Line(3) = {3, 1};
Curve Loop(1) = {1, 2, 3}; Plane Surface(1) = {1};
out[] = Extrude {0, 0, 0.6} { Surface{1}; Layers{3}; Recombine; };
Physical Volume(10) = {out[1]};
Physical Surface(20) = {1, out[0]};
Physical Surface(21) = {out[2], out[3], out[4]};
Physical Curve(30) = {1, 2, 3};
)",
     {10, 20, 21, 30}},
    {"tet_pyramid",
     R"(SetFactory("OpenCASCADE");
Box(1) = {0, 0, 0, 1, 1, 1};
MeshSize{:} = 0.5;
Recombine Surface{1};
Physical Volume(1) = {1};
Physical Surface(2) = {1};
Physical Surface(3) = {2};
Physical Curve(4) = {1};
)",
     {1, 2, 3, 4}},
};

// File suffixes of save_all_formats(), in kVariants order.
constexpr const char* kSaved[] = {"_41a.msh", "_41b.msh", "_22a.msh", "_22b.msh"};

TEST(GmshWrittenMsh, ReadWithTheCountsGmshReports) {
  TempDir tmp;
  std::vector<std::string> files;
  for (const GeoModel& model : kModels) {
    const std::string base = tmp.file(model.name);
    const CommandResult made = gmsh_run_geo(tmp, model.name, std::string(model.geo) + save_all_formats(base));
    ASSERT_EQ(made.exit_code, 0) << made.output;
    for (const char* suffix : kSaved) files.push_back(base + suffix);
  }
  const GmshInspection g = gmsh_inspect(files, tmp, /*check=*/false);
  ASSERT_EQ(g.exit_code, 0) << g.output;
  std::array<std::size_t, 7> total{};
  for (std::size_t mi = 0; mi < std::size(kModels); ++mi) {
    const GeoModel& model = kModels[mi];
    std::vector<MeshArrays> readings;
    for (std::size_t vi = 0; vi < 4; ++vi) {
      SCOPED_TRACE(fmt::format("{} as {}", model.name, variant_name(kVariants[vi])));
      const GmshFileCounts& c = g.files[mi * 4 + vi];
      ASSERT_GT(c.read_elements, 0u) << g.output;
      const MeshArrays m = io::read_mesh(files[mi * 4 + vi]);
      const auto n = m.count_by_type();
      EXPECT_EQ(m.num_points(), c.read_nodes);
      EXPECT_EQ(m.num_points(), c.nodes);
      EXPECT_EQ(n[static_cast<int>(CellType::hexahedron)], c.hexes);
      EXPECT_EQ(n[static_cast<int>(CellType::prism)], c.prisms);
      EXPECT_EQ(n[static_cast<int>(CellType::pyramid)], c.pyramids);
      EXPECT_EQ(n[static_cast<int>(CellType::tetrahedron)], c.tets);
      EXPECT_EQ(n[static_cast<int>(CellType::quadrilateral)], c.quads);
      EXPECT_EQ(n[static_cast<int>(CellType::triangle)], c.triangles);
      // Physical groups only (no physical points): the file has no point elements, and the
      // lines are what Gmsh's element count leaves after the six types it reports.
      EXPECT_EQ(m.num_cells(), c.read_elements);
      EXPECT_EQ(n[static_cast<int>(CellType::line)], c.read_elements - c.six_types());
      // Every cell carries one of the model's physical groups; boundary cells are there.
      const auto& phys = m.cell_data.at("gmsh:physical");
      EXPECT_EQ(std::set<std::int64_t>(phys.begin(), phys.end()), model.physical);
      EXPECT_GT(n[static_cast<int>(CellType::line)], 0u);
      EXPECT_GT(n[static_cast<int>(CellType::quadrilateral)] + n[static_cast<int>(CellType::triangle)], 0u);
      // Gmsh's node order is nhmd's: every volume cell Gmsh made is positive here too.
      for (std::size_t cell = 0; cell < m.num_cells(); ++cell)
        if (dimension(m.cell_types[cell]) == 3) {
          ASSERT_GT(signed_volume(m, cell), 0) << name(m.cell_types[cell]) << " " << cell;
        }
      if (vi == 0)
        for (int t = 0; t < 7; ++t) total[t] += n[t];
      readings.push_back(m);
    }
    // The four files hold one mesh. ASCII and binary of one version list it in the same order
    // (nodes equal up to Gmsh's 16 printed digits); 2.2 and 4.1 order nodes differently, so
    // their binary files (exact doubles) are compared cell by cell through coordinates.
    SCOPED_TRACE(model.name);
    ASSERT_EQ(readings.size(), 4u);
    for (const auto& [a, b] : {std::pair{0, 1}, std::pair{2, 3}}) {
      EXPECT_EQ(readings[a].cell_types, readings[b].cell_types);
      EXPECT_EQ(readings[a].connectivity, readings[b].connectivity);
      EXPECT_EQ(readings[a].cell_data, readings[b].cell_data);
      ASSERT_EQ(readings[a].num_points(), readings[b].num_points());
      for (std::size_t p = 0; p < readings[a].num_points(); ++p)
        for (int k = 0; k < 3; ++k) EXPECT_NEAR(readings[a].points[p][k], readings[b].points[p][k], 1e-14);
    }
    EXPECT_EQ(canonical_cells(readings[1]), canonical_cells(readings[3]));
  }
  // The models together produce all seven types.
  for (CellType t : all_cell_types) EXPECT_GT(total[static_cast<int>(t)], 0u) << name(t);
}

// Without physical groups Gmsh saves every element, points (type 15) included: nhmd drops the
// points, counted here independently in the MSH 2.2 ASCII file (second field of each line).
TEST(GmshWrittenMsh, PointElementsAreDropped) {
  TempDir tmp;
  std::string geo = kModels[1].geo;
  geo = geo.substr(0, geo.find("Physical"));
  const std::string base = tmp.file("nophys");
  const CommandResult made = gmsh_run_geo(tmp, "nophys", geo + save_all_formats(base));
  ASSERT_EQ(made.exit_code, 0) << made.output;
  std::ifstream in(base + "_22a.msh");
  std::string line;
  std::size_t points = 0, elements = 0;
  bool inside = false, count_line = false;
  while (std::getline(in, line)) {
    if (line.rfind("$Elements", 0) == 0) {
      inside = count_line = true;
      continue;
    }
    if (line.rfind("$EndElements", 0) == 0) inside = false;
    if (!inside) continue;
    if (count_line) {
      count_line = false;
      continue;
    }
    std::istringstream f(line);
    long tag = 0, type = 0;
    f >> tag >> type;
    ++elements;
    if (type == 15) ++points;
  }
  ASSERT_GT(points, 0u);
  std::vector<std::string> files;
  for (const char* suffix : kSaved) files.push_back(base + suffix);
  const GmshInspection g = gmsh_inspect(files, tmp, /*check=*/false);
  for (std::size_t i = 0; i < files.size(); ++i) {
    SCOPED_TRACE(variant_name(kVariants[i]));
    EXPECT_EQ(g.files[i].read_elements, elements) << g.output;
    const MeshArrays m = io::read_mesh(files[i]);
    EXPECT_EQ(m.num_cells(), elements - points);
    EXPECT_EQ(m.num_points(), g.files[i].read_nodes);
    // Without physical groups every cell has physical tag 0 and a positive elementary tag.
    for (std::int64_t p : m.cell_data.at("gmsh:physical")) EXPECT_EQ(p, 0);
    for (std::int64_t e : m.cell_data.at("gmsh:geometrical")) EXPECT_GT(e, 0);
  }
}

}  // namespace
}  // namespace nhmd::test
