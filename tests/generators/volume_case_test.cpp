// The random volume-case generator (generators/volume_case.hpp, arbitrary_case.hpp): every
// drawn case has a valid, conforming target and a valid closed tool strictly inside it, clear
// of the target's boundary layer (checked here on the meshes with the tests' own code); the
// draw is deterministic and draws every type; the command remakes the case byte for byte; the
// shrinks stay placeable and end at the simplest case.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <rapidcheck/gtest.h>

#include <algorithm>
#include <map>
#include <set>

#include "generators/arbitrary_case.hpp"
#include "check/input_check.hpp"
#include "generators/rng.hpp"
#include "generators/shells.hpp"
#include "io/mesh_io.hpp"
#include "support/files.hpp"
#include "support/mesh_checks.hpp"
#if defined(NHMD_HAVE_REFERENCE)
#include "reference/check.hpp"
#endif

namespace nhmd::gen {
namespace {

using namespace nhmd::gen_test;

// The tests' own statement of "inside, one target cell from the boundary": no tool node lies
// in the box (grown by the tool's longest edge over 2) of a target cell that has a node on the
// target's boundary, and every tool node is strictly inside [0, 1]^3. Longest edge: the
// largest distance between two nodes of one tool cell, computed here.
std::string inside_problem(const MeshArrays& target, const MeshArrays& tool) {
  double longest2 = 0;
  for (std::size_t c = 0; c < tool.num_cells(); ++c)
    for (index_t u : tool.cell(c))
      for (index_t v : tool.cell(c)) {
        double d = 0;
        for (int k = 0; k < 3; ++k) d += (tool.points[u][k] - tool.points[v][k]) * (tool.points[u][k] - tool.points[v][k]);
        longest2 = std::max(longest2, d);
      }
  const double grow = 0.5 * std::sqrt(longest2);
  for (const auto& p : tool.points)
    for (int k = 0; k < 3; ++k)
      if (!(p[k] > 0 && p[k] < 1)) return fmt::format("tool node ({}, {}, {}) not strictly inside", p[0], p[1], p[2]);
  for (std::size_t c = 0; c < target.num_cells(); ++c) {
    bool on_boundary = false;
    std::array<double, 3> lo{1e300, 1e300, 1e300}, hi{-1e300, -1e300, -1e300};
    for (index_t v : target.cell(c))
      for (int k = 0; k < 3; ++k) {
        const double x = target.points[v][k];
        on_boundary |= x == 0 || x == 1;
        lo[k] = std::min(lo[k], x);
        hi[k] = std::max(hi[k], x);
      }
    if (!on_boundary) continue;
    for (const auto& p : tool.points) {
      bool in = true;
      for (int k = 0; k < 3; ++k) in = in && p[k] >= lo[k] - grow && p[k] <= hi[k] + grow;
      if (in) return fmt::format("tool node ({}, {}, {}) within {} of boundary cell {}", p[0], p[1], p[2], grow, c);
    }
  }
  return "";
}

std::string check_case(const VolumeCaseSpec& s, const VolumeCase& c) {
  for (auto f : {check_positive_cells, check_conforming_volume, check_closed_boundary})
    if (auto e = f(c.target); !e.empty()) return "target: " + e;
  if (auto e = check_boundary_on_box(c.target, {0, 0, 0}, {1, 1, 1}); !e.empty()) return "target: " + e;
  if (is_shell(s.tool)) {
    if (c.tool.dimension() != 2) return "shell tool with 3D cells";
    if (auto e = check_closed_shell(c.tool); !e.empty()) return "tool: " + e;
    if (!(enclosed_volume(c.tool) > 0)) return "tool shell encloses no positive volume";
  } else {
    if (c.tool.dimension() != 3) return "volume tool without 3D cells";
    for (auto f : {check_positive_cells, check_conforming_volume, check_closed_boundary})
      if (auto e = f(c.tool); !e.empty()) return "tool: " + e;
  }
  return inside_problem(c.target, c.tool);
}

TEST(VolumeCase, DrawnCasesAreValidAndTheToolIsClearOfTheBoundary) {
  for (std::uint64_t seed = 1; seed <= 48; ++seed) {
    const VolumeCaseSpec s = draw_volume_case(seed);
    const VolumeCase c = build_volume_case(s);
    EXPECT_EQ(check_case(s, c), "") << s.command();
    EXPECT_EQ(placement_problem(s, c.tool), "") << s.command();
  }
}

TEST(VolumeCase, EveryTargetTypeWithEveryToolType) {
  // The pairs the properties run: each drawn with its types fixed, valid and inside.
  for (TargetType t : all_target_types)
    for (ToolType u : all_tool_types) {
      VolumeCaseConstraints f;
      f.target = t;
      f.tool = u;
      const VolumeCaseSpec s = draw_volume_case(7, f);
      EXPECT_EQ(s.target, t);
      EXPECT_EQ(s.tool, u);
      const VolumeCase c = build_volume_case(s);
      EXPECT_EQ(check_case(s, c), "") << s.command();
#if defined(NHMD_HAVE_REFERENCE)
      // The placed tool passes the reference oracles too (validity over the whole cell,
      // conformity, overlap); the boxes are judged in oracle_test.cpp.
      const ref::CheckReport rep = ref::check_mesh(c.tool);
      EXPECT_TRUE(rep.passed()) << s.command() << "\n" << ref::summary_text(rep);
#endif
      // The types show in the meshes.
      const auto n = c.target.count_by_type();
      const std::size_t cells = c.target.num_cells();
      if (t == TargetType::hex) {
        EXPECT_EQ(n[0], cells);
      } else if (t == TargetType::tet) {
        EXPECT_EQ(n[3], cells);
      } else if (t == TargetType::prism) {
        EXPECT_EQ(n[1], cells);
      } else {
        EXPECT_GT(n[0], 0u) << s.command();
        EXPECT_GT(n[1], 0u) << s.command();
      }
      const auto m = c.tool.count_by_type();
      const std::size_t all = c.tool.num_cells();
      switch (u) {
        case ToolType::tet_ball: EXPECT_EQ(m[3], all); break;
        case ToolType::hex_block:
        case ToolType::hex_cylinder: EXPECT_EQ(m[0], all); break;
        case ToolType::prism_cylinder: EXPECT_EQ(m[1], all); break;
        case ToolType::pyramid_tet_cylinder: EXPECT_EQ(m[2] + m[3], all); EXPECT_GT(m[2], 0u); break;
        case ToolType::tri_shell: EXPECT_EQ(m[5], all); break;
        case ToolType::quad_shell: EXPECT_EQ(m[4], all); break;
        case ToolType::mixed_shell: EXPECT_GT(m[4], 0u); EXPECT_GT(m[5], 0u); EXPECT_EQ(m[4] + m[5], all); break;
      }
    }
}

TEST(VolumeCase, InputsPassTheInputCheckOfInsert) {
  // What nhmd insert checks first (src/check): a generated case is never refused.
  for (std::uint64_t seed = 1; seed <= 24; ++seed) {
    const VolumeCaseSpec s = draw_volume_case(seed);
    const VolumeCase c = build_volume_case(s);
    const check::InputCheck t = check::check_target(c.target, "target"), u = check::check_tool(c.tool, "tool");
    EXPECT_TRUE(t.ok()) << s.command() << "\n" << check::describe(t, c.target);
    EXPECT_TRUE(u.ok()) << s.command() << "\n" << check::describe(u, c.tool);
  }
}

TEST(VolumeCase, TheDrawIsDeterministicAndDependsOnTheSeed) {
  for (std::uint64_t seed : {1u, 2u, 99u}) {
    const VolumeCaseSpec a = draw_volume_case(seed), b = draw_volume_case(seed);
    EXPECT_EQ(a, b);
    const VolumeCase ca = build_volume_case(a), cb = build_volume_case(b);
    EXPECT_TRUE(same_arrays(ca.target, cb.target) && same_arrays(ca.tool, cb.tool)) << a.command();
  }
  std::set<std::string> commands;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) commands.insert(draw_volume_case(seed).command());
  EXPECT_EQ(commands.size(), 20u);
}

TEST(VolumeCase, TheDrawCoversEveryTypeAndTheRangesOfTheHeader) {
  std::map<TargetType, int> targets;
  std::map<ToolType, int> tools;
  int identity = 0, jittered = 0, elongated = 0, split5 = 0;
  int min_size = 1000, max_size = 0, min_cells = 100, max_cells = 0;
  const int n = 400;
  for (std::uint64_t seed = 1; seed <= n; ++seed) {
    const VolumeCaseSpec s = draw_volume_case(seed);
    ++targets[s.target];
    ++tools[s.tool];
    identity += s.rotation == std::array<int, 4>{1, 0, 0, 0};
    jittered += s.jitter > 0;
    elongated += s.elongation > 1000;
    split5 += s.split == 5;
    min_size = std::min(min_size, s.size);
    max_size = std::max(max_size, s.size);
    for (int c : s.cells) min_cells = std::min(min_cells, c), max_cells = std::max(max_cells, c);
    ASSERT_EQ(s.validate(), "") << s.command();
  }
  // Uniform types: n/4 and n/8 expected; a binomial 5 sigma below is far above these bounds.
  for (TargetType t : all_target_types) EXPECT_GT(targets[t], n / 4 - 45) << name(t);
  for (ToolType t : all_tool_types) EXPECT_GT(tools[t], n / 8 - 33) << name(t);
  EXPECT_GT(identity, n / 8);
  EXPECT_LT(identity, n / 2);
  EXPECT_GT(jittered, n / 4);
  EXPECT_GT(elongated, n / 4);
  EXPECT_GT(split5, n / 4);
  EXPECT_GE(min_size, 150);
  EXPECT_LE(max_size, 600);
  EXPECT_LT(min_size, 200);
  EXPECT_GT(max_size, 500);  // large tools survive the placement with fine targets
  EXPECT_EQ(min_cells, 4);
  EXPECT_EQ(max_cells, 10);
}

TEST(VolumeCase, FixedFieldsAreKeptAndAFullSpecRemakesItself) {
  const VolumeCaseSpec s = draw_volume_case(12);
  VolumeCaseConstraints f = volume_constraints_from_params(s.params());
  // Every field fixed: any seed gives back this spec (the jitter and split choices follow
  // spec.seed, so the same seed gives the same meshes).
  VolumeCaseSpec t = draw_volume_case(12, f);
  EXPECT_EQ(t, s);
  t = draw_volume_case(5, f);
  t.seed = s.seed;
  EXPECT_EQ(t, s);
  // A partly fixed draw keeps what is fixed.
  VolumeCaseConstraints g;
  g.cells = std::array<int, 3>{9, 8, 7};
  g.size = 200;
  const VolumeCaseSpec u = draw_volume_case(3, g);
  EXPECT_EQ(u.cells, (std::array<int, 3>{9, 8, 7}));
  EXPECT_EQ(u.size, 200);
}

TEST(VolumeCase, BadParametersAndPlacementsAreRefused) {
  EXPECT_THROW((void)volume_constraints_from_params({{"shape", "x"}}), std::invalid_argument);
  EXPECT_THROW((void)volume_constraints_from_params({{"cells", "4,4"}}), std::invalid_argument);
  EXPECT_THROW((void)volume_constraints_from_params({{"cells", "4,4,4,4"}}), std::invalid_argument);
  EXPECT_THROW((void)volume_constraints_from_params({{"size", "3x"}}), std::invalid_argument);
  EXPECT_THROW((void)volume_constraints_from_params({{"target", "pyramid"}}), std::invalid_argument);
  EXPECT_THROW((void)volume_constraints_from_params({{"tool", "torus"}}), std::invalid_argument);
  VolumeCaseSpec s;
  s.size = 600;
  s.cells = {4, 4, 4};  // 0.6 of the box cannot keep a 0.25 clearance on both sides
  EXPECT_THROW((void)build_volume_case(s), std::invalid_argument);
  EXPECT_THROW((void)draw_volume_case(1, volume_constraints_from_params(s.params())), std::invalid_argument);
  s.cells = {4, 4, 2};
  EXPECT_NE(s.validate(), "");
  // A tool moved onto the boundary layer is caught by the check of the built meshes.
  VolumeCaseSpec ok;
  MeshArrays tool = build_volume_tool(ok);
  EXPECT_EQ(placement_problem(ok, tool), "");
  for (auto& p : tool.points) p[2] -= 0.2;
  EXPECT_NE(placement_problem(ok, tool), "");
}

TEST(VolumeCase, TheCommandRemakesTheCaseByteForByte) {
  test::TempDir dir;
  for (std::uint64_t seed : {4u, 31u}) {
    const VolumeCaseSpec s = draw_volume_case(seed);
    const VolumeCase c = build_volume_case(s);
    io::write_mesh(dir / "mine.target.vtk", c.target);
    io::write_mesh(dir / "mine.tool.vtk", c.tool);
    std::string cmd = s.command();
    ASSERT_EQ(cmd.rfind("nhmd ", 0), 0u);
    const auto r = test::run_command("cd " + test::shell_quote(dir.path().string()) + " && " + NHMD_CLI + " " +
                                     cmd.substr(5) + " 2>&1");
    ASSERT_EQ(r.exit_code, 0) << cmd << "\n" << r.output;
    EXPECT_EQ(test::read_text_file(dir / "target.vtk"), test::read_text_file(dir / "mine.target.vtk")) << cmd;
    EXPECT_EQ(test::read_text_file(dir / "tool.vtk"), test::read_text_file(dir / "mine.tool.vtk")) << cmd;
    // --seed alone draws the same case.
    const auto r2 = test::run_command("cd " + test::shell_quote(dir.path().string()) + " && " + NHMD_CLI +
                                      fmt::format(" generate volume-case --seed {} -o t2.vtk --tool-output s2.vtk 2>&1", seed));
    ASSERT_EQ(r2.exit_code, 0) << r2.output;
    EXPECT_EQ(test::read_text_file(dir / "t2.vtk"), test::read_text_file(dir / "mine.target.vtk"));
    EXPECT_EQ(test::read_text_file(dir / "s2.vtk"), test::read_text_file(dir / "mine.tool.vtk"));
  }
  // Usage errors exit 3.
  const auto bad = test::run_command(std::string(NHMD_CLI) + " generate volume-case --param size=900 cells=4,4,4 -o " +
                                     (dir / "x.vtk") + " --tool-output " + (dir / "y.vtk") + " 2>&1");
  EXPECT_EQ(bad.exit_code, 3) << bad.output;
  const auto bad2 = test::run_command(std::string(NHMD_CLI) + " generate volume-case --param sizes -o " + (dir / "x.vtk") +
                                      " --tool-output " + (dir / "y.vtk") + " 2>&1");
  EXPECT_EQ(bad2.exit_code, 3) << bad2.output;
}

// Complexity of a spec, for the shrink tests: every simplification lowers it.
long complexity(const VolumeCaseSpec& s) {
  long c = 1000L * (s.res - 1) + 100L * (s.cells[0] + s.cells[1] + s.cells[2]) + s.jitter + (s.elongation - 1000) +
           std::abs(s.size - 150) + (s.split != 6) + (s.seed != 0);
  for (int a : s.at) c += std::abs(a - 500);
  if (s.rotation != std::array<int, 4>{1, 0, 0, 0}) c += 10000;
  return c;
}

TEST(VolumeCase, ShrinksArePlaceableSimplerAndEndAtTheSimplestCase) {
  for (std::uint64_t seed : {3u, 8u, 21u}) {
    VolumeCaseConstraints f;
    f.tool = ToolType::hex_block;  // fast to build: the shrink builds every candidate
    VolumeCaseSpec s = draw_volume_case(seed, f);
    int steps = 0;
    for (;;) {
      auto seq = shrink_volume_spec(s, false);
      auto next = seq.next();
      if (!next) break;
      ASSERT_TRUE(volume_spec_placeable(*next)) << next->command();
      ASSERT_LT(complexity(*next), complexity(s)) << s.command() << " -> " << next->command();
      EXPECT_EQ(next->tool, s.tool);
      EXPECT_EQ(next->target, s.target);
      s = *next;
      ASSERT_LT(++steps, 2000);
    }
    // Always taking the first shrink ends at the simplest placeable case.
    EXPECT_EQ(s.res, 1) << s.command();
    EXPECT_EQ(s.cells, (std::array<int, 3>{4, 4, 4})) << s.command();
    EXPECT_EQ(s.rotation, (std::array<int, 4>{1, 0, 0, 0})) << s.command();
    EXPECT_EQ(s.jitter, 0);
    EXPECT_EQ(s.elongation, 1000);
    EXPECT_EQ(s.at, (std::array<int, 3>{500, 500, 500}));
    EXPECT_EQ(s.size, 150);
    EXPECT_EQ(s.seed, 0u);
  }
}

// RapidCheck's own shrinking: a property that fails on cases with more than 5 cells along x
// must shrink to 6 cells along x with everything else simplest, and print the command.
TEST(VolumeCase, RapidCheckShrinksACounterexampleToAMinimalCase) {
  const auto gen = arbitrary_volume_case(TargetType::prism, ToolType::hex_block);
  std::optional<VolumeCaseSpec> minimal;
  for (int attempt = 0; attempt < 50 && !minimal; ++attempt) {
    const auto shrinkable = gen(rc::Random(static_cast<std::uint64_t>(attempt) + 1), 50);
    if (shrinkable.value().spec.cells[0] <= 5) continue;
    // Walk the shrink tree as RapidCheck does: take the first shrink that still fails.
    auto current = shrinkable;
    for (bool shrunk = true; shrunk;) {
      shrunk = false;
      auto shrinks = current.shrinks();
      while (auto next = shrinks.next()) {
        if (next->value().spec.cells[0] > 5) {
          current = *next;
          shrunk = true;
          break;
        }
      }
    }
    minimal = current.value().spec;
    EXPECT_NE(current.value().command().find("cells=6,4,4"), std::string::npos) << current.value().command();
  }
  ASSERT_TRUE(minimal.has_value());
  EXPECT_EQ(minimal->cells, (std::array<int, 3>{6, 4, 4}));
  EXPECT_EQ(minimal->res, 1);
  EXPECT_EQ(minimal->size, 150);
  EXPECT_EQ(minimal->target, TargetType::prism);
}

TEST(VolumeCase, BytesMakeAPlaceableCaseForFuzzers) {
  // Structure-aware fuzzing: any bytes give a spec that builds, is valid and clear of the
  // boundary (the worst corners of the ranges included), the same bytes the same spec.
  Rng rng(77);
  std::vector<std::vector<std::uint8_t>> inputs = {{}, std::vector<std::uint8_t>(40, 0xff), {3, 6, 0, 0, 0, 1, 10, 2, 1, 244}};
  for (int i = 0; i < 16; ++i) {
    std::vector<std::uint8_t> b(rng.below(40));
    for (auto& x : b) x = static_cast<std::uint8_t>(rng.below(256));
    inputs.push_back(b);
  }
  std::set<std::string> seen;
  for (const auto& b : inputs) {
    const VolumeCaseSpec s = volume_case_from_bytes(b);
    EXPECT_EQ(s, volume_case_from_bytes(b));
    ASSERT_EQ(s.validate(), "") << s.command();
    const VolumeCase c = build_volume_case(s);
    EXPECT_EQ(check_case(s, c), "") << s.command();
    seen.insert(s.command());
  }
  EXPECT_GT(seen.size(), inputs.size() - 2);
  // Byte 0 picks the target type, byte 1 the tool type.
  const std::uint8_t pick[] = {2, 6};
  const VolumeCaseSpec p = volume_case_from_bytes(pick);
  EXPECT_EQ(p.target, TargetType::prism);
  EXPECT_EQ(p.tool, ToolType::quad_shell);
}

TEST(VolumeCase, NewShellsAreClosedAndOutward) {
  for (int n : {1, 2, 4}) {
    const MeshArrays q = quad_sphere({0.1, 0.2, 0.3}, 0.5, n);
    EXPECT_EQ(q.num_cells(), static_cast<std::size_t>(6 * n * n));
    EXPECT_EQ(check_closed_shell(q), "") << n;
    EXPECT_GT(enclosed_volume(q), 0) << n;
    EXPECT_LT(enclosed_volume(q), 4.0 / 3 * 3.1416 * 0.125) << n;  // inside the sphere
  }
  SubmarineSpec sp;
  sp.along = 8;
  sp.around = 6;
  const MeshArrays m = mixed_submarine(sp);
  EXPECT_EQ(check_closed_shell(m), "");
  EXPECT_GT(enclosed_volume(m), 0);
  EXPECT_EQ(m.count_by_type()[4], static_cast<std::size_t>(6 * 6));
  EXPECT_EQ(m.count_by_type()[5], static_cast<std::size_t>(2 * 6));
  // The same body as the triangle submarine: the same enclosed volume, up to the quads' split.
  EXPECT_NEAR(enclosed_volume(m), enclosed_volume(tri_submarine(sp)), 1e-12);
}

}  // namespace
}  // namespace nhmd::gen
