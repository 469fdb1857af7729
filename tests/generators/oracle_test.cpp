// Every generator kind, over many seeds and the three transforms, passes the reference
// oracles (reference/check.hpp: validity, conformity, overlap), except folded-hex, which must
// fail whole-cell validity alone. Built only with the reference.
#include <fmt/format.h>
#include <gtest/gtest.h>

#if defined(NHMD_HAVE_REFERENCE)
#include "../geometry/validity_cells.hpp"
#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "generators/folded_hex.hpp"
#include "reference/check.hpp"

namespace nhmd::gen {
namespace {

void expect_oracles_pass(const MeshArrays& m, const std::string& where) {
  const ref::CheckReport r = ref::check_mesh(m);
  EXPECT_TRUE(r.passed()) << where << "\n" << ref::summary_text(r);
}

TEST(GeneratorOracles, EveryKindPassesOverSeeds) {
  for (const Kind& kind : all_kinds()) {
    // TetGen output does not depend on the seed, and the overlap oracle takes about a second
    // on a tet ball: one run for the kinds that call TetGen, 6 seeds (2 per transform) else.
    // volume-case draws a new case per seed (often a tet ball): one run here, its tools over
    // every pair in volume_case_test.cpp.
    const bool tetgen = kind.name == "tet-ball" || kind.name == "paper-fig11" ||
                        kind.name == "case-partly-outside" || kind.name == "case-finer-tool" ||
                        kind.name == "volume-case";
    const int seeds = tetgen ? 1 : 6;
    for (int seed = 1; seed <= seeds; ++seed)
      for (const char* transform : {"none", "rotate", "translate"}) {
        if ((seed > 2 || tetgen) && transform[0] != 'n') continue;
        Params p;
        p.seed = static_cast<std::uint64_t>(seed);
        p.transform = transform;
        const Generated g = generate(kind, p);
        const std::string where = fmt::format("kind {} seed {} transform {}", kind.name, seed, transform);
        if (kind.name == "folded-hex") {  // made to fail whole-cell validity, and only that
          const ref::CheckReport r = ref::check_mesh(g.mesh);
          EXPECT_EQ(r.verdicts[0].violations, 1u) << where << "\n" << ref::summary_text(r);
          EXPECT_EQ(r.verdicts[0].counts.count("negative_jacobian"), 1u) << where;
          for (std::size_t i = 1; i < r.verdicts.size(); ++i) EXPECT_TRUE(r.verdicts[i].passed()) << where;
          EXPECT_TRUE(ref::check_mesh(g.mesh, ref::ValidityRule::corners).passed()) << where;
          continue;
        }
        expect_oracles_pass(g.mesh, where);
        if (g.tool) expect_oracles_pass(*g.tool, where + " (tool)");
      }
  }
}

TEST(GeneratorOracles, FoldedHexSeed1IsTheCorpusCell) {
  // corpus/cases/folded-hex.vtk and tests/geometry/validity_cells.hpp hold this cell.
  EXPECT_EQ(folded_hex(1).points, test::corpus_folded_hex());
}

TEST(GeneratorOracles, JitteredTargetsPass) {
  for (const char* name : {"hex-box", "tet-box", "prism-box", "hybrid-box"})
    for (int seed = 1; seed <= 10; ++seed) {
      Params p;
      p.seed = static_cast<std::uint64_t>(seed);
      p.jitter = std::string_view(name) == "hybrid-box" ? max_hybrid_jitter : max_box_jitter;  // box.hpp
      expect_oracles_pass(generate(*find_kind(name), p).mesh, fmt::format("{} jitter {} seed {}", name, *p.jitter, seed));
    }
}

}  // namespace
}  // namespace nhmd::gen
#endif
