// Each oracle flags the mesh that breaks its property, and only that one (the others raise no
// false alarm); valid meshes pass every oracle.
#include <gtest/gtest.h>

#include "generators/box.hpp"
#include "geometry/cell_validity.hpp"
#include "mesh_cases.hpp"
#include "report_schema.hpp"
#include "reference/check.hpp"
#include "reference/conformity.hpp"
#include "reference/overlap.hpp"
#include "reference/validity.hpp"
#include "support/verdicts.hpp"

namespace nhmd::test {
namespace {
using ref::Verdict;

struct Outcome {
  Verdict validity, conformity, overlap;
};
Outcome run(const MeshArrays& m) { return {ref::check_validity(m), ref::check_conformity(m), ref::check_overlap(m)}; }

TEST(Oracles, ValidMeshesPassEverything) {
  for (const MeshArrays& m : {unit_hex(), gen::hex_box({{0, 0, 0}, {1, 2, 3}, {3, 4, 5}}), hybrid_box()}) {
    const Outcome o = run(m);
    EXPECT_TRUE(o.validity.passed()) << why(o.validity);
    EXPECT_TRUE(o.conformity.passed()) << why(o.conformity);
    EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
  }
  const Outcome o = run(hybrid_box());
  EXPECT_DOUBLE_EQ(o.validity.measures.at("min_scaled_jacobian.hexahedron"), 1.0);
  EXPECT_GT(o.validity.measures.at("min_scaled_jacobian.wedge"), 0.0);
  EXPECT_GT(o.validity.measures.at("min_scaled_jacobian.pyramid"), 0.0);
  EXPECT_GT(o.validity.measures.at("min_scaled_jacobian.tetra"), 0.0);
  EXPECT_EQ(o.conformity.tallies.at("boundary_faces"), 5 + 3 + 3 + 2 + 4);  // hex, prisms, tets, pyramids
}

TEST(Oracles, InvertedHexIsInvalidOnly) {
  Builder b;  // top and bottom swapped: every corner tet is negative
  b.cell(CellType::hexahedron, {{0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}, {0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}});
  const Outcome o = run(b.m);
  // One violation of the cell, not one per corner; mirrored it is valid: the hint says so.
  ASSERT_EQ(o.validity.violations, 1u) << why(o.validity);
  EXPECT_EQ(count(o.validity, "negative_corner"), 1u);
  EXPECT_EQ(o.validity.offenders[0].detail, "hexahedron at position 0: inverted (all 8 corner tets negative)");
  EXPECT_NE(o.validity.offenders[0].hint.find("mirrored node order ({0,3,2,1,4,7,6,5})"), std::string::npos)
      << o.validity.offenders[0].hint;
  EXPECT_TRUE(o.conformity.passed()) << why(o.conformity);
  EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
}

// Flat cells (issue 19): a tet with its four nodes in one plane and a pyramid with its apex in
// its base plane have zero corner Jacobians. They are invalid, each corner named
// `degenerate_corner` (not `negative_corner`), by the whole-cell rule and the corner rule alike;
// src's own check agrees.
TEST(Oracles, FlatTetAndPyramidWithItsApexInItsBaseAreDegenerate) {
  Builder tet;
  tet.cell(CellType::tetrahedron, {{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0.3, 0.3, 0}});
  Builder pyramid;
  pyramid.cell(CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0}});
  for (const MeshArrays* m : {&tet.m, &pyramid.m})
    for (const ref::ValidityRule rule : {ref::ValidityRule::whole_cell, ref::ValidityRule::corners}) {
      const Verdict v = ref::check_validity(*m, rule);
      EXPECT_FALSE(v.passed()) << name(m->cell_types[0]) << "\n" << why(v);
      EXPECT_GE(count(v, "degenerate_corner"), 1u) << name(m->cell_types[0]) << "\n" << why(v);
      EXPECT_EQ(count(v, "negative_corner"), 0u) << why(v);
      EXPECT_EQ(v.violations, count(v, "degenerate_corner")) << why(v);
      std::vector<geo::Vec3> p(m->points.begin(), m->points.end());
      EXPECT_EQ(geo::whole_cell_validity(m->cell_types[0], p), geo::CellValidity::invalid);
      EXPECT_EQ(geo::corner_validity(m->cell_types[0], p), geo::CellValidity::invalid);
    }
  // A pyramid whose apex is only just above the base is valid: the rule is the sign, exactly.
  Builder low;
  low.cell(CellType::pyramid, {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0.5, 0.5, 0x1p-40}});
  EXPECT_TRUE(ref::check_validity(low.m).passed()) << why(ref::check_validity(low.m));
}

TEST(Oracles, SingleFoldedCornerIsInvalidOnly) {
  MeshArrays m = unit_hex();
  m.points[m.cell(0)[0]] = {0.6, 0.6, 0.6};  // beyond the plane of its three neighbours
  const Outcome o = run(m);
  ASSERT_EQ(o.validity.violations, 1u) << why(o.validity);
  EXPECT_EQ(o.validity.offenders[0].nodes[0], m.cell(0)[0]);
  EXPECT_EQ(o.validity.offenders[0].hint, "");  // folded: no node order makes it valid
  EXPECT_LT(o.validity.measures.at("min_scaled_jacobian.hexahedron"), 0.0);
  EXPECT_TRUE(o.conformity.passed()) << why(o.conformity);
  EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
}

TEST(Oracles, QuadFaceMetByTwoTrianglesIsNonConformingOnly) {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  const std::array<double, 3> apex{2, 0.5, 0.5};
  b.cell(CellType::tetrahedron, {{1, 0, 0}, {1, 1, 0}, {1, 1, 1}, apex});
  b.cell(CellType::tetrahedron, {{1, 0, 0}, {1, 1, 1}, {1, 0, 1}, apex});
  const Outcome o = run(b.m);
  EXPECT_TRUE(o.validity.passed()) << why(o.validity);
  EXPECT_EQ(o.conformity.violations, 1u) << why(o.conformity);
  EXPECT_EQ(count(o.conformity, "quad_met_by_triangles"), 1u);
  EXPECT_EQ(o.conformity.offenders.at(0).cells.size(), 3u);
  EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
}

TEST(Oracles, HangingNodesFromARefinedCell) {
  Builder b;  // [0,1]^3 refined 2x2x2 beside an unrefined [1,2]x[0,1]^2
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) b.hex({i * 0.5, j * 0.5, k * 0.5}, {i * 0.5 + 0.5, j * 0.5 + 0.5, k * 0.5 + 0.5});
  b.hex({1, 0, 0}, {2, 1, 1});
  const Outcome o = run(b.m);
  EXPECT_TRUE(o.validity.passed()) << why(o.validity);
  EXPECT_EQ(count(o.conformity, "hanging_node"), 5u) << why(o.conformity);  // 4 on edges, 1 on the face
  EXPECT_EQ(o.conformity.violations, 5u);
  EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
}

TEST(Oracles, SmallTetFloatingInsideAHexOverlapsOnly) {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::tetrahedron, {{0.4, 0.4, 0.4}, {0.6, 0.4, 0.4}, {0.4, 0.6, 0.4}, {0.4, 0.4, 0.6}});
  const Outcome o = run(b.m);
  EXPECT_TRUE(o.validity.passed()) << why(o.validity);
  EXPECT_TRUE(o.conformity.passed()) << why(o.conformity);
  ASSERT_EQ(o.overlap.violations, 1u);
  EXPECT_EQ(o.overlap.offenders[0].cells, (std::vector<index_t>{0, 1}));
}

TEST(Oracles, DuplicatedCellBreaksConformityAndOverlap) {
  MeshArrays m = gen::hex_box({{0, 0, 0}, {2, 1, 1}, {2, 1, 1}});
  m.add_cell(CellType::hexahedron, m.cell(0));
  const Outcome o = run(m);
  EXPECT_TRUE(o.validity.passed()) << why(o.validity);
  EXPECT_EQ(count(o.conformity, "face_same_orientation"), 5u) << why(o.conformity);
  EXPECT_EQ(count(o.conformity, "face_shared_by_more_than_two"), 1u);
  ASSERT_EQ(o.overlap.violations, 1u);
  EXPECT_EQ(o.overlap.offenders[0].cells, (std::vector<index_t>{0, 2}));
}

TEST(Oracles, PrismsInVtkOrderAreInvalidOnly) {
  MeshArrays m = hybrid_box();
  for (std::size_t c = 0; c < m.num_cells(); ++c)
    if (m.cell_types[c] == CellType::prism) {
      auto* n = m.connectivity.data() + m.offsets[c];
      std::swap(n[1], n[2]);  // internal -> VTK wedge order, read as if it were internal
      std::swap(n[4], n[5]);
    }
  const Outcome o = run(m);
  EXPECT_EQ(count(o.validity, "negative_corner"), 2u) << why(o.validity);  // one per prism
  EXPECT_EQ(o.validity.violations, 2u);
  for (const auto& f : o.validity.offenders)
    EXPECT_NE(f.hint.find("valid with nodes 1-2 and 4-5 swapped"), std::string::npos) << f.hint;
  EXPECT_LT(o.validity.measures.at("min_scaled_jacobian.wedge"), 0.0);
  EXPECT_GT(o.validity.measures.at("min_scaled_jacobian.hexahedron"), 0.0);
  // The swapped prisms face their neighbours the wrong way: the faces they share with the hex
  // and the pyramid keep the same orientation as those cells' faces.
  // That is the invalid prisms' fault, named by validity: not counted again here.
  EXPECT_EQ(count(o.conformity, "face_same_orientation"), 0u) << why(o.conformity);
  EXPECT_EQ(o.conformity.tallies.at("same_orientation_faces_of_invalid_cells"), 2u) << why(o.conformity);
  EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
}

TEST(Oracles, CoincidentUnmergedNodesAreACrack) {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.ids.clear();  // the second hex gets its own nodes, four of them equal to the first's
  b.hex({1, 0, 0}, {2, 1, 1});
  const Outcome o = run(b.m);
  EXPECT_TRUE(o.validity.passed()) << why(o.validity);
  EXPECT_EQ(count(o.conformity, "coincident_nodes"), 4u) << why(o.conformity);
  EXPECT_EQ(o.conformity.violations, 4u);
  EXPECT_TRUE(o.overlap.passed()) << why(o.overlap);
}

TEST(Oracles, OrientationSignConventionIsPinned) {
  // The unit tet (0, e1, e2, e3) is positive: det(b-a, c-a, d-a) = +1.
  EXPECT_EQ(ref::cgal_orientation({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}), 1);
  EXPECT_EQ(ref::cgal_orientation({0, 0, 0}, {0, 1, 0}, {1, 0, 0}, {0, 0, 1}), -1);
  EXPECT_EQ(ref::cgal_orientation({0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {1, 1, 0}), 0);
}

TEST(Oracles, CheckReportJsonAndViolationsMesh) {
  Builder b;
  b.hex({0, 0, 0}, {1, 1, 1});
  b.cell(CellType::tetrahedron, {{0.4, 0.4, 0.4}, {0.6, 0.4, 0.4}, {0.4, 0.6, 0.4}, {0.4, 0.4, 0.6}});
  const ref::CheckReport r = ref::check_mesh(b.m);
  EXPECT_FALSE(r.passed());
  const auto j = ref::to_json(r);
  expect_valid_check_report(j);
  EXPECT_EQ(j["schema_version"], ref::check_schema_version);
  EXPECT_EQ(j["oracles"][2]["oracle"], "overlap");
  EXPECT_EQ(j["oracles"][2]["violations"], 1);
  EXPECT_EQ(j["oracles"][2]["offenders"][0]["cells"][1], 1);
  const io::AnnotatedVtk v = ref::violations_mesh(b.m, r);
  EXPECT_EQ(v.num_cells(), 2u);
  EXPECT_TRUE(v.vertices.empty());
  validate_arrays(v.mesh, "violations");
  EXPECT_NE(ref::summary_text(r).find("overlap:    FAIL"), std::string::npos) << ref::summary_text(r);
}

}  // namespace
}  // namespace nhmd::test

namespace nhmd::test {
namespace {
// Counts print and serialise as integers however large (not 2.00259e+06), measures as reals.
TEST(Oracles, CountsAreIntegersMeasuresReals) {
  ref::CheckReport r;
  ref::Verdict v;
  v.oracle = "overlap";
  v.tallies["candidate_pairs"] = 2002590;
  v.measures["volume_output"] = 64;
  r.verdicts.push_back(v);
  const std::string s = ref::summary_text(r);
  EXPECT_NE(s.find("candidate_pairs 2002590"), std::string::npos) << s;
  EXPECT_EQ(s.find("e+06"), std::string::npos) << s;
  const auto j = ref::to_json(r);
  expect_valid_check_report(j);
  EXPECT_TRUE(j["oracles"][0]["tallies"]["candidate_pairs"].is_number_unsigned());
  EXPECT_EQ(j["oracles"][0]["tallies"]["candidate_pairs"], 2002590);
  EXPECT_TRUE(j["oracles"][0]["measures"]["volume_output"].is_number_float());
  EXPECT_EQ(j["oracles"][0]["tallies"].dump().find('.'), std::string::npos);
}
}  // namespace
}  // namespace nhmd::test
