// For manifold triangle and quad surfaces, the NHMD queries node->faces and edge->faces (and
// the boundary / unique edge counts) agree with OpenMesh's halfedge structure built from the
// same polygons: random perturbed grids with random triangle/quad mixes, closed subdivided
// cube surfaces, and the real surfaces of shared/data/surfaces.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <OpenMesh/Core/Mesh/PolyMesh_ArrayKernelT.hh>
#include <map>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "io/mesh_io.hpp"
#include "mesh/nhmd.hpp"
#include "test_data.hpp"

namespace nhmd {
namespace {

using OMesh = OpenMesh::PolyMesh_ArrayKernelT<>;

// Compares Nhmd with OpenMesh on surface m (2D cells only, consistently oriented, manifold).
// Returns a failure message, or "" if everything agrees.
std::string compare_with_openmesh(const MeshArrays& m) {
  OMesh om;
  for (const auto& p : m.points) om.add_vertex(OMesh::Point(static_cast<float>(p[0]), static_cast<float>(p[1]),
                                                           static_cast<float>(p[2])));
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    std::vector<OMesh::VertexHandle> vh;
    for (index_t v : m.cell(c)) vh.push_back(OMesh::VertexHandle(static_cast<int>(v)));
    if (!om.add_face(vh).is_valid()) return "OpenMesh rejected face " + std::to_string(c) + ": input not manifold";
  }
  const Nhmd n(m);
  for (auto v : om.vertices()) {
    std::set<index_t> expected, got;
    for (auto f : om.vf_range(v)) expected.insert(static_cast<index_t>(f.idx()));
    for (CellId c : n.cells_around_node(NodeId(static_cast<index_t>(v.idx())))) got.insert(n.input_cell(c));
    if (expected != got) return "node->faces differ at node " + std::to_string(v.idx());
    if (n.is_isolated(NodeId(static_cast<index_t>(v.idx()))) != expected.empty()) return "isolated differs";
  }
  std::size_t om_boundary = 0;
  std::vector<EdgeId> occ;
  for (auto e : om.edges()) {
    const auto h = om.halfedge_handle(e, 0);
    const auto a = NodeId(static_cast<index_t>(om.from_vertex_handle(h).idx()));
    const auto b = NodeId(static_cast<index_t>(om.to_vertex_handle(h).idx()));
    std::set<index_t> expected, got;
    for (int i = 0; i < 2; ++i)
      if (auto f = om.face_handle(om.halfedge_handle(e, i)); f.is_valid()) expected.insert(static_cast<index_t>(f.idx()));
    om_boundary += om.is_boundary(e);
    n.edge_occurrences(a, b, occ);
    if (occ.empty()) return "edge " + std::to_string(a.value) + "-" + std::to_string(b.value) + " unknown to Nhmd";
    for (FaceId f : n.faces_around_edge(occ[0])) got.insert(n.input_cell(f.cell));
    if (expected != got) return "edge->faces differ at edge " + std::to_string(a.value) + "-" + std::to_string(b.value);
    if ((occ.size() == 1) != om.is_boundary(e)) return "boundary status differs";
  }
  if (om.n_edges() != n.unique_edges().size()) return "unique edge count differs";
  if (om_boundary != n.boundary_edges().size()) return "boundary edge count differs";
  if (!n.non_manifold_edges().empty() || !n.non_manifold_nodes().empty()) return "Nhmd reports non-manifold entities";
  return "";
}

// An nx*ny grid of quads over a perturbed plane; each quad is kept, or split along one of its
// diagonals, by the seed.
MeshArrays random_grid(int nx, int ny, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  MeshArrays m;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      m.points.push_back({i + 0.3 * ((rng() >> 11) * 0x1.0p-53), j + 0.3 * ((rng() >> 11) * 0x1.0p-53),
                          (rng() >> 11) * 0x1.0p-53});
  auto id = [&](int i, int j) { return static_cast<index_t>(i + (nx + 1) * j); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const index_t a = id(i, j), b = id(i + 1, j), c = id(i + 1, j + 1), d = id(i, j + 1);
      switch (rng() % 3) {
        case 0: m.add_cell(CellType::quadrilateral, {a, b, c, d}); break;
        case 1: m.add_cell(CellType::triangle, {a, b, c}); m.add_cell(CellType::triangle, {a, c, d}); break;
        default: m.add_cell(CellType::triangle, {a, b, d}); m.add_cell(CellType::triangle, {b, c, d}); break;
      }
    }
  return m;
}

// The closed boundary of a k*k*k cube of hexes, outward quads (optionally split at random),
// found by counting face keys in the test; node ids compacted.
MeshArrays cube_surface(int k, std::uint64_t seed, bool split) {
  std::mt19937_64 rng(seed);
  auto id = [&](int i, int j, int l) { return static_cast<index_t>(i + (k + 1) * (j + (k + 1) * l)); };
  std::map<std::vector<index_t>, std::pair<int, std::array<index_t, 4>>> faces;
  for (int l = 0; l < k; ++l)
    for (int j = 0; j < k; ++j)
      for (int i = 0; i < k; ++i) {
        const index_t h[8] = {id(i, j, l),         id(i + 1, j, l),         id(i + 1, j + 1, l),     id(i, j + 1, l),
                              id(i, j, l + 1),     id(i + 1, j, l + 1),     id(i + 1, j + 1, l + 1), id(i, j + 1, l + 1)};
        // Outward faces of a hex in Gmsh order, written out here (not taken from cell_type.hpp).
        const int f[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
        for (const auto& q : f) {
          std::array<index_t, 4> quad{h[q[0]], h[q[1]], h[q[2]], h[q[3]]};
          std::vector<index_t> key(quad.begin(), quad.end());
          std::sort(key.begin(), key.end());
          auto& e = faces[key];
          ++e.first;
          e.second = quad;
        }
      }
  MeshArrays m;
  std::map<index_t, index_t> compact;
  auto node = [&](index_t v) {
    auto [it, inserted] = compact.emplace(v, static_cast<index_t>(m.points.size()));
    if (inserted) {
      const int i = static_cast<int>(v % (k + 1)), j = static_cast<int>(v / (k + 1) % (k + 1)),
                l = static_cast<int>(v / ((k + 1) * (k + 1)));
      m.points.push_back({double(i), double(j), double(l)});
    }
    return it->second;
  };
  for (const auto& [key, e] : faces) {
    if (e.first != 1) continue;
    const auto& q = e.second;
    const index_t a = node(q[0]), b = node(q[1]), c = node(q[2]), d = node(q[3]);
    if (split && rng() % 2) {
      m.add_cell(CellType::triangle, {a, b, c});
      m.add_cell(CellType::triangle, {a, c, d});
    } else {
      m.add_cell(CellType::quadrilateral, {a, b, c, d});
    }
  }
  return m;
}

RC_GTEST_PROP(OpenMeshAgreement, RandomGrids, ()) {
  const int nx = *rc::gen::inRange(1, 12), ny = *rc::gen::inRange(1, 12);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const MeshArrays m = random_grid(nx, ny, seed);
  const std::string why = compare_with_openmesh(m);
  RC_ASSERT(why == "");
  RC_ASSERT(Nhmd(m).boundary_edges().size() == static_cast<std::size_t>(2 * (nx + ny)));
}

RC_GTEST_PROP(OpenMeshAgreement, ClosedCubeSurfaces, ()) {
  const int k = *rc::gen::inRange(1, 6);
  const auto seed = *rc::gen::arbitrary<std::uint64_t>();
  const bool split = *rc::gen::arbitrary<bool>();
  const MeshArrays m = cube_surface(k, seed, split);
  const std::string why = compare_with_openmesh(m);
  RC_ASSERT(why == "");
  RC_ASSERT(Nhmd(m).boundary_edges().empty());
  RC_ASSERT(m.num_points() == static_cast<std::size_t>(6 * k * k + 2));  // V = 6k^2 + 2 for a subdivided cube
}

TEST(OpenMeshAgreement, DataSurfaces) {
  for (const char* f : {"3holes-standin.off", "bumpy-standin.off", "screwdriver-standin.off", "decimated-max-standin.obj",
                        "sphere-standin.obj", "cube.off", "cylinder-standin.obj", "camelhead-standin.off",
                        "lion-standin.off", "halftunnel-standin.off"}) {
    const MeshArrays m = io::read_surface(test::data_surface(f));
    EXPECT_EQ(compare_with_openmesh(m), "") << f;
  }
}

TEST(OpenMeshAgreement, OriginalSurfaces) {
  for (const char* f : {"3holes.off", "bumpy.off", "screwdriver.off", "decimated-max.obj", "sphere.obj", "cube.off",
                        "cylinder.obj", "camelhead.off", "lion.off", "halftunnel.off"}) {
    NHMD_ORIGINAL_SURFACE_OR_SKIP(path, f);
    const MeshArrays m = io::read_surface(path);
    EXPECT_EQ(compare_with_openmesh(m), "") << f;
  }
}

}  // namespace
}  // namespace nhmd
