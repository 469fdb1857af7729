// The tool surface on the surfaces of data/surfaces (stand-ins and libigl's cube) and on the
// original libigl-tutorial-data files where NHMD_TEST_DATA is set (tests/test_data.hpp): the
// open ones (camelhead: 56 boundary edges, lion: 36, and their stand-ins, made with as many)
// are rejected with their open edges counted and named; the closed ones are accepted and
// enclose a positive volume.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "insert/tool_surface.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "test_data.hpp"

namespace nhmd::insert {
namespace {

using ::testing::HasSubstr;

void expect_open(const std::string& path, std::size_t open_edges) {
  const std::string name = path;
  const MeshArrays m = io::read_mesh(path);
  const ToolSurface s = extract_tool_surface(m, path);
  EXPECT_EQ(find_defects(s).open_edges.size(), open_edges) << name;
  try {
    validate_tool_surface(s, path);
    ADD_FAILURE() << name << " was accepted";
  } catch (const InputError& e) {
    const std::string msg = e.what();
    EXPECT_THAT(msg, HasSubstr(path));
    EXPECT_THAT(msg, HasSubstr("not closed: " + std::to_string(open_edges) + " open edges"));
    EXPECT_THAT(msg, HasSubstr("first 5:"));
    EXPECT_THAT(msg, HasSubstr("used 1x"));
  }
}

TEST(ToolSurfaceData, CamelheadStandinIsRejectedWith56OpenEdges) {
  expect_open(test::data_surface("camelhead-standin.off"), 56);
}
TEST(ToolSurfaceData, LionStandinIsRejectedWith36OpenEdges) { expect_open(test::data_surface("lion-standin.off"), 36); }
TEST(ToolSurfaceOriginalData, CamelheadIsRejectedWith56OpenEdges) {
  NHMD_ORIGINAL_SURFACE_OR_SKIP(path, "camelhead.off");
  expect_open(path, 56);
}
TEST(ToolSurfaceOriginalData, LionIsRejectedWith36OpenEdges) {
  NHMD_ORIGINAL_SURFACE_OR_SKIP(path, "lion.off");
  expect_open(path, 36);
}

void expect_closed_and_outward(const std::string& path) {
  const ToolSurface s = build_tool_surface(io::read_mesh(path), path);
  EXPECT_GT(s.triangles.size(), 0u) << path;
  EXPECT_GT(signed_volume6(s), 0.0) << path << " is oriented inward";
}

TEST(ToolSurfaceData, ClosedSurfacesAreAccepted) {
  for (const char* name : {"3holes-standin.off", "bumpy-standin.off", "screwdriver-standin.off",
                           "decimated-max-standin.obj", "sphere-standin.obj", "cube.off", "cylinder-standin.obj"})
    expect_closed_and_outward(test::data_surface(name));
}
TEST(ToolSurfaceOriginalData, ClosedSurfacesAreAccepted) {
  for (const char* name : {"3holes.off", "bumpy.off", "screwdriver.off", "decimated-max.obj", "sphere.obj", "cube.off",
                           "cylinder.obj"}) {
    NHMD_ORIGINAL_SURFACE_OR_SKIP(path, name);
    expect_closed_and_outward(path);
  }
}

TEST(ToolSurfaceData, HalftunnelStandinIsAnOpenQuadSurface) {
  const std::string path = test::data_surface("halftunnel-standin.off");
  EXPECT_FALSE(find_defects(extract_tool_surface(io::read_mesh(path), path)).open_edges.empty());
}
TEST(ToolSurfaceOriginalData, HalftunnelIsAnOpenQuadSurface) {
  NHMD_ORIGINAL_SURFACE_OR_SKIP(path, "halftunnel.off");
  EXPECT_FALSE(find_defects(extract_tool_surface(io::read_mesh(path), path)).open_edges.empty());
}

}  // namespace
}  // namespace nhmd::insert
