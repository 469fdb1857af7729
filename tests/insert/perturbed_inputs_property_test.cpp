// The paper's line and surface cases (fig6, fig7, fig13 of generators/catalog.cpp) with a few
// input nodes moved at random (issue 11): each case ends in one of three ways, and the test
// asserts which ones are allowed:
//   refused   the input check (src/check) refuses, and the reference oracles (CGAL, TetGen:
//             `nhmd check` on the input alone) find the input invalid too; or every problem is
//             of a rule stricter than today's oracles, confirmed here on its own (a hex whose
//             Jacobian determinant is negative at a sample point; a cone tet from the centroid
//             inverted by CGAL's orientation);
//   inserted  the insertion succeeds and its output passes the reference oracles;
//   failed    the insertion reports a failure (its mesh is not a result: nothing is written).
// An output that fails the oracles, or a refusal nothing confirms, fails the property.
// The RapidCheck seed is printed on failure (CTest runs it from NHMD_RC_SEED).
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "check/input_check.hpp"
#include "generators/catalog.hpp"
#include "insert/insert.hpp"
#include "support/insert_cases.hpp"
#include "mesh/error.hpp"
#if defined(NHMD_HAVE_REFERENCE)
#include "reference/check.hpp"
#include "reference/validity.hpp"
#endif

namespace nhmd::test {
namespace {

#if defined(NHMD_HAVE_REFERENCE)

const gen::Generated& paper_case(int k) {
  static std::map<int, gen::Generated> cache;
  static const char* kinds[] = {"paper-fig6", "paper-fig7", "paper-fig13"};
  auto it = cache.find(k);
  if (it == cache.end()) {
    gen::Params p;
    p.seed = 1;
    it = cache.emplace(k, gen::generate(*gen::find_kind(kinds[k]), p)).first;
  }
  return it->second;
}

double extent(const MeshArrays& m) {
  double lo[3] = {1e300, 1e300, 1e300}, hi[3] = {-1e300, -1e300, -1e300};
  for (const auto& p : m.points)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], p[k]), hi[k] = std::max(hi[k], p[k]);
  return std::max({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
}

// Moves 1..4 nodes of m by up to `h` per coordinate (in 1/1000 steps); says which.
std::string perturb(MeshArrays& m, double h) {
  const int moves = *rc::gen::inRange(1, 5);
  std::string what;
  for (int i = 0; i < moves; ++i) {
    const auto v = static_cast<std::size_t>(*rc::gen::inRange<int>(0, static_cast<int>(m.num_points())));
    for (int k = 0; k < 3; ++k) m.points[v][k] += h * *rc::gen::inRange(-1000, 1001) / 1000.0;
    what += fmt::format(" node {} -> ({}, {}, {})", v, m.points[v][0], m.points[v][1], m.points[v][2]);
  }
  return what;
}

// Jacobian determinant of a trilinear hex (nhmd's node order) at (u, v, w) in [0,1]^3, double.
double hex_jacobian(const MeshArrays& m, std::size_t c, double u, double v, double w) {
  const auto n = m.cell(c);
  static constexpr int ref[8][3] = {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}};
  double J[3][3] = {};
  for (int i = 0; i < 8; ++i) {
    const double a = ref[i][0] ? u : 1 - u, b = ref[i][1] ? v : 1 - v, d = ref[i][2] ? w : 1 - w;
    const double da = ref[i][0] ? 1 : -1, db = ref[i][1] ? 1 : -1, dd = ref[i][2] ? 1 : -1;
    const double g[3] = {da * b * d, a * db * d, a * b * dd};
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < 3; ++k) J[r][k] += m.points[n[i]][r] * g[k];
  }
  return J[0][0] * (J[1][1] * J[2][2] - J[1][2] * J[2][1]) - J[0][1] * (J[1][0] * J[2][2] - J[1][2] * J[2][0]) +
         J[0][2] * (J[1][0] * J[2][1] - J[1][1] * J[2][0]);
}

// A problem of a rule stricter than today's oracles, confirmed without src/check.
bool confirmed_on_its_own(const MeshArrays& m, const check::InputProblem& p) {
  if (p.cells.size() != 1) return false;
  const std::size_t c = p.cells[0];
  if (p.kind == check::ProblemKind::invalid_cell && m.cell_types[c] == CellType::hexahedron) {
    for (int i = 0; i <= 16; ++i)
      for (int j = 0; j <= 16; ++j)
        for (int k = 0; k <= 16; ++k)
          if (hex_jacobian(m, c, i / 16.0, j / 16.0, k / 16.0) < 0) return true;
    return false;
  }
  if (p.kind == check::ProblemKind::cell_not_star_shaped) {
    const auto n = m.cell(c);
    double g[3] = {0, 0, 0};
    for (index_t v : n)
      for (int k = 0; k < 3; ++k) g[k] += m.points[v][k];
    for (double& x : g) x /= static_cast<double>(n.size());
    const std::array<double, 3> apex{g[0], g[1], g[2]};
    const auto& d = descriptor(m.cell_types[c]);
    for (int f = 0; f < d.num_faces; ++f) {
      const auto& lf = d.faces[f];
      std::array<index_t, 4> ids{};
      for (int i = 0; i < lf.size; ++i) ids[i] = n[lf.nodes[i]];
      std::vector<std::array<index_t, 3>> tris;
      if (lf.size == 3) {
        tris.push_back({ids[0], ids[1], ids[2]});
      } else {  // the split through the smallest node id (the oracles' one rule)
        const int mi = static_cast<int>(std::min_element(ids.begin(), ids.end()) - ids.begin());
        const index_t m0 = ids[mi], m1 = ids[(mi + 1) % 4], m2 = ids[(mi + 2) % 4], m3 = ids[(mi + 3) % 4];
        tris.push_back({m0, m1, m2});
        tris.push_back({m0, m2, m3});
      }
      for (const auto& t : tris)
        if (ref::cgal_orientation(m.points[t[0]], m.points[t[1]], m.points[t[2]], apex) > 0) return true;
    }
    return false;
  }
  return false;
}

RC_GTEST_PROP(PerturbedInputs, RefusedOrInsertedAndPassingOrFailedCleanly, ()) {
  const int k = *rc::gen::inRange(0, 3);
  const gen::Generated& base = paper_case(k);
  MeshArrays target = base.mesh, tool = *base.tool;
  const double h = (*rc::gen::inRange(0, 2) ? 0.15 : 0.04) * std::max(extent(target), extent(tool));
  const int which = *rc::gen::inRange(0, 3);  // 0 tool, 1 target, 2 both
  std::string what = fmt::format("case {} h {}:", k, h);
  if (which != 1) what += " tool" + perturb(tool, h);
  if (which != 0) what += " target" + perturb(target, h);

  const check::InputCheck tc = check::check_tool(tool, "tool");
  const check::InputCheck gc = check::check_target(target, "target");
  if (!tc.ok() || !gc.ok()) {
    const bool oracles_reject = !ref::check_mesh(tool).passed() || !ref::check_mesh(target).passed();
    if (oracles_reject) {
      RC_TAG("refused, the oracles agree");
      return;
    }
    // Stricter than today's oracles: every problem must be confirmed on its own.
    for (const auto* c : {&tc, &gc})
      for (const auto& p : c->problems)
        if (!confirmed_on_its_own(c == &tc ? tool : target, p))
          RC_FAIL(what + "\nrefused, but the oracles accept the input and nothing confirms:\n" + check::describe(*c, c == &tc ? tool : target));
    RC_TAG("refused by a stricter rule, confirmed");
    return;
  }
  insert::InsertOptions o;
  o.trust_inputs = true;  // checked above
  const insert::InsertResult r = insert::insert_mesh(target, tool, o);
  if (!r.report.ok()) {
    RC_TAG("failed cleanly (reported, nothing written)");
    return;
  }
  const auto bad = reference_check(target, tool, r.mesh);
  if (!bad.empty()) RC_FAIL(what + "\ninserted, but the output fails the oracles:\n" + joined(bad));
  RC_TAG("inserted, the output passes the oracles");
}

#endif

}  // namespace
}  // namespace nhmd::test
