// Volume insertion (issue 13, paper 3.3) over random cases: for every target type x tool type
// (generators/volume_case.hpp, drawn and shrunk by arbitrary_volume_case), insert_mesh either
//   inserted  succeeds and its output passes the reference oracles (reference/check.hpp:
//             validity over the whole cell, conformity, overlap, and the insertion oracle: tool
//             kept bit for bit, no node inside the tool, no cell overlapping it, boundary and
//             volume balance, the gap a closed PLC), or
//   failed    reports the failure (report.failures non-empty: nothing is written as a result).
// An output that fails an oracle, an input the input check refuses (the generator makes valid
// inputs) or an exception fails the property; the counterexample, shrunk towards a small
// simple case, prints as the `nhmd generate volume-case ...` command that remakes it (add it
// to corpus/regressions/, see its README).
// Cases per property: NHMD_PROPERTY_CASES (default 4, for CTest); seed: RC_PARAMS (CTest sets
// NHMD_RC_SEED), mixed with the pair so that each pair draws its own cases.
// While insert_mesh refuses volume targets (UsageError, before part 2's pipeline is merged)
// the properties are skipped, saying so.
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <fmt/format.h>

#include <cstdlib>
#include <sstream>

#include "generators/arbitrary_case.hpp"
#include "generators/rng.hpp"
#include "insert/insert.hpp"
#include "mesh/error.hpp"
#include "support/insert_cases.hpp"

namespace nhmd::test {
namespace {

#if defined(NHMD_HAVE_REFERENCE)

using gen::TargetType;
using gen::ToolType;

int cases_per_property() {
  const char* env = std::getenv("NHMD_PROPERTY_CASES");
  if (!env || !*env) return 4;
  const int n = std::atoi(env);
  return n > 0 ? n : 4;
}

// True while insert_mesh refuses volume targets (part 2 not merged into this build).
bool volume_insertion_refused() {
  static const bool refused = [] {
    const gen::VolumeCase c = gen::build_volume_case(gen::VolumeCaseSpec{});
    try {
      (void)insert::insert_mesh(c.target, c.tool, insert::InsertOptions{});
    } catch (const UsageError&) {
      return true;
    } catch (...) {
    }
    return false;
  }();
  return refused;
}

// Sums what the report counts as beyond the plain recipe (room rounds and the front's
// remedies), for the tags.
std::size_t remedies(const insert::InsertReport& r) { return r.room_rounds + r.removed_room; }

void volume_property(TargetType target, ToolType tool) {
  const gen::VolumeInsertionCase c = *gen::arbitrary_volume_case(target, tool);
  const std::string cmd = c.command();
  insert::InsertResult r;
  try {
    r = insert::insert_mesh(c.target, c.tool, insert::InsertOptions{});
  } catch (const std::exception& e) {
    RC_FAIL(fmt::format("{}\ninsert_mesh threw: {}", cmd, e.what()));
  }
  if (!r.report.ok()) {
    RC_TAG("failed, reported");
    return;
  }
  std::vector<std::string> bad;
  try {
    bad = reference_check(c.target, c.tool, r.mesh);
  } catch (const std::exception& e) {
    RC_FAIL(fmt::format("{}\ninserted, but the oracles could not judge the output: {}", cmd, e.what()));
  }
  if (!bad.empty()) RC_FAIL(fmt::format("{}\ninserted, but the output fails the oracles:\n{}", cmd, joined(bad)));
  RC_TAG(remedies(r.report) ? "inserted with a remedy, passes the oracles" : "inserted, passes the oracles");
}

struct Pair {
  TargetType target;
  ToolType tool;
};

class VolumeInsertion : public ::testing::TestWithParam<Pair> {};

TEST_P(VolumeInsertion, InsertsAndPassesTheOraclesOrFailsReported) {
  if (volume_insertion_refused()) GTEST_SKIP() << "insert_mesh refuses volume targets in this build (part 2 not merged)";
  const Pair p = GetParam();
  rc::detail::TestParams params = rc::detail::configuration().testParams;
  params.maxSuccess = cases_per_property();
  params.seed = gen::mix64(params.seed ^ (static_cast<std::uint64_t>(p.target) << 8 | static_cast<std::uint64_t>(p.tool)));
  rc::detail::TestMetadata meta;
  meta.id = fmt::format("VolumeInsertion/{}-{}", gen::name(p.target), gen::name(p.tool));
  meta.description = meta.id;
  const auto result = rc::detail::checkTestable([p] { volume_property(p.target, p.tool); }, meta, params);
  std::ostringstream os;
  rc::detail::printResultMessage(result, os);
  if (result.template is<rc::detail::SuccessResult>()) {
    std::cout << os.str() << "\n";
  } else {
    FAIL() << os.str() << "\n(seed " << params.seed << ")";
  }
}

std::vector<Pair> all_pairs() {
  std::vector<Pair> v;
  for (TargetType t : gen::all_target_types)
    for (ToolType u : gen::all_tool_types) v.push_back({t, u});
  return v;
}

std::string pair_name(const ::testing::TestParamInfo<Pair>& info) {
  std::string s = fmt::format("{}_{}", gen::name(info.param.target), gen::name(info.param.tool));
  for (char& ch : s)
    if (ch == '-') ch = '_';
  return s;
}

INSTANTIATE_TEST_SUITE_P(EveryTargetAndTool, VolumeInsertion, ::testing::ValuesIn(all_pairs()), pair_name);

#endif

}  // namespace
}  // namespace nhmd::test
