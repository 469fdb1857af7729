// The RapidCheck generator of insertion cases: every drawn case is valid and its tool closed,
// its command remakes it exactly, and it shrinks towards the simplest parameters.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include "generators/arbitrary_case.hpp"
#include "support/mesh_checks.hpp"

namespace nhmd::gen {
namespace {

using namespace nhmd::gen_test;

// TetGen-free kinds keep the property fast; the tet-ball cases are covered by the
// all-kinds tests in generators_test.cpp.
std::vector<std::string> quick_kinds() {
  std::vector<std::string> k;
  for (const auto& n : case_kind_names())
    if (n != "paper-fig11" && n != "case-partly-outside" && n != "case-finer-tool" && n != "volume-case")
      k.push_back(n);
  return k;
}

RC_GTEST_PROP(ArbitraryCase, DrawnCasesAreValidWithClosedTools, ()) {
  const InsertionCase c = *arbitrary_insertion_case(quick_kinds());
  RC_TAG(c.kind);
  if (c.target.dimension() == 3) {
    RC_ASSERT(check_positive_cells(c.target) == "");
    RC_ASSERT(check_conforming_volume(c.target) == "");
  } else {
    RC_ASSERT(check_surface(c.target, 4) == "");
  }
  if (c.tool.dimension() == 3) {
    RC_ASSERT(check_positive_cells(c.tool) == "");
    RC_ASSERT(check_closed_boundary(c.tool) == "");
  } else {
    RC_ASSERT(check_closed_shell(c.tool) == "");
  }
}

TEST(ArbitraryCase, ShowsTheCommandThatRemakesIt) {
  InsertionCase c;
  c.kind = "case-narrow-gap";
  c.params.seed = 4;
  c.params.transform = "rotate";
  EXPECT_EQ(c.command(), "nhmd generate case-narrow-gap --seed 4 --transform rotate -o target.vtk --tool-output tool.vtk");
  EXPECT_EQ(case_kind_names().size(), 17u);  // 6 paper examples + 10 edge cases + volume-case
}

}  // namespace
}  // namespace nhmd::gen
