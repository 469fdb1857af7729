// The tool surface on the real meshes of ../shared/data/surfaces: the open ones (camelhead:
// 56 boundary edges, lion: 36) are rejected with their open edges counted and named; the
// closed ones are accepted and enclose a positive volume.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <string>

#include "insert/tool_surface.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::insert {
namespace {

using ::testing::HasSubstr;

std::string surface_path(const std::string& name) { return std::string(NHMD_SHARED_DIR) + "/data/surfaces/" + name; }

void expect_open(const std::string& name, std::size_t open_edges) {
  const std::string path = surface_path(name);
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

TEST(ToolSurfaceSharedData, CamelheadIsRejectedWith56OpenEdges) { expect_open("camelhead.off", 56); }
TEST(ToolSurfaceSharedData, LionIsRejectedWith36OpenEdges) { expect_open("lion.off", 36); }

TEST(ToolSurfaceSharedData, ClosedSurfacesAreAccepted) {
  for (const char* name : {"3holes.off", "bumpy.off", "screwdriver.off", "decimated-max.obj", "sphere.obj", "cube.off",
                           "cylinder.obj"}) {
    const std::string path = surface_path(name);
    const ToolSurface s = build_tool_surface(io::read_mesh(path), path);
    EXPECT_GT(s.triangles.size(), 0u) << name;
    EXPECT_GT(signed_volume6(s), 0.0) << name << " is oriented inward";
  }
}

TEST(ToolSurfaceSharedData, HalftunnelIsAnOpenQuadSurface) {
  const std::string path = surface_path("halftunnel.off");
  const ToolSurface s = extract_tool_surface(io::read_mesh(path), path);
  EXPECT_FALSE(find_defects(s).open_edges.empty());
}

}  // namespace
}  // namespace nhmd::insert
