// The derived lookup tables of mesh/cell_lookup.hpp, restated from the descriptor tables by
// brute force: every pair of local nodes, every subset of them, every local node.
#include <gtest/gtest.h>

#include <bit>

#include "mesh/cell_lookup.hpp"

namespace nhmd {
namespace {

TEST(CellLookup, EdgeOfPairIsTheDescriptorsEdge) {
  for (CellType t : all_cell_types) {
    const auto& d = descriptor(t);
    const auto& lk = lookup::of(t);
    for (int i = 0; i < 8; ++i)
      for (int j = 0; j < 8; ++j) {
        int expected = lookup::none;
        for (int e = 0; e < d.num_edges; ++e)
          if ((d.edges[e][0] == i && d.edges[e][1] == j) || (d.edges[e][0] == j && d.edges[e][1] == i)) expected = e;
        EXPECT_EQ(lk.edge_of_pair[i][j], expected) << d.name << " " << i << "-" << j;
      }
  }
}

TEST(CellLookup, FaceOfMaskIsTheFaceWithExactlyThoseNodes) {
  for (CellType t : all_cell_types) {
    const auto& d = descriptor(t);
    const auto& lk = lookup::of(t);
    for (unsigned mask = 0; mask < 256; ++mask) {
      int expected = lookup::none;
      if (d.dimension >= 2)
        for (int f = 0; f < d.num_faces; ++f) {
          unsigned fm = 0;
          for (int k = 0; k < d.faces[f].size; ++k) fm |= 1u << d.faces[f].nodes[k];
          if (fm == mask) expected = f;
        }
      EXPECT_EQ(lk.face_of_mask[mask], expected) << d.name << " mask " << mask;
    }
  }
}

TEST(CellLookup, EntitiesAndNeighboursAtALocalNode) {
  for (CellType t : all_cell_types) {
    const auto& d = descriptor(t);
    const auto& lk = lookup::of(t);
    for (int i = 0; i < d.num_nodes; ++i) {
      unsigned edges = 0, neighbours = 0, faces = 0;
      for (int e = 0; e < d.num_edges; ++e) {
        if (d.edges[e][0] == i) neighbours |= 1u << d.edges[e][1];
        if (d.edges[e][1] == i) neighbours |= 1u << d.edges[e][0];
        if (d.edges[e][0] == i || d.edges[e][1] == i) edges |= 1u << e;
      }
      if (d.dimension >= 2)
        for (int f = 0; f < d.num_faces; ++f)
          for (int k = 0; k < d.faces[f].size; ++k)
            if (d.faces[f].nodes[k] == i) faces |= 1u << f;
      EXPECT_EQ(lk.edges_at[i], edges) << d.name << " node " << i;
      EXPECT_EQ(lk.neighbours[i], neighbours) << d.name << " node " << i;
      EXPECT_EQ(lk.faces_at[i], faces) << d.name << " node " << i;
    }
    // A hex corner has 3 edges, 3 faces and 3 neighbours; a pyramid apex 4 of each.
    if (t == CellType::hexahedron) {
      EXPECT_EQ(std::popcount(unsigned{lk.neighbours[0]}), 3);
    }
    if (t == CellType::pyramid) {
      EXPECT_EQ(std::popcount(unsigned{lk.faces_at[4]}), 4);
    }
  }
}

}  // namespace
}  // namespace nhmd
