// nhmd demo: the main job on a built-in example. The paper's Figure 7 case (a hex cylinder
// through two perpendicular quad planes: a non-manifold surface target) is generated, the
// cylinder is inserted (paper 3.1-3.2), and the result is judged by the independent oracles
// of reference/ when they are built. Volume targets (paper 3.3) join the demo with part 2.
#include <fmt/format.h>

#include <iostream>

#include "cli/command.hpp"
#include "cli/mesh_summary.hpp"
#include "generators/catalog.hpp"
#include "insert/insert.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#ifdef NHMD_HAVE_REFERENCE
#include "reference/check.hpp"
#endif

namespace nhmd::cli {

namespace {
std::string per_type(const std::array<std::size_t, 7>& n) {
  std::string s;
  for (CellType t : all_cell_types)
    if (n[static_cast<int>(t)] != 0) s += fmt::format("{}{} {}", s.empty() ? "" : ", ", n[static_cast<int>(t)], name(t));
  return s.empty() ? "none" : s;
}
}  // namespace

Command add_demo(CLI::App& root) {
  auto* app = root.add_subcommand(
      "demo", "Run the main job on a built-in example: insert a hex cylinder into two crossing quad planes "
              "(the paper's Figure 7), then check the result with the independent oracles");
  auto out = std::make_shared<std::string>();
  auto seed = std::make_shared<std::uint64_t>(1);
  app->add_option("-o,--output", *out, "Also write the output mesh (with cell data \"origin\") to this file");
  app->add_option("--seed", *seed, "Seed of the generated case")->default_val(1);
  return {app, [out, seed]() {
            const gen::Kind* kind = gen::find_kind("paper-fig7");
            if (kind == nullptr) throw std::logic_error("demo: generator kind paper-fig7 is missing");
            gen::Params p;
            p.seed = *seed;
            const gen::Generated g = gen::generate(*kind, p);
            std::cout << fmt::format("demo: {} (seed {})\n", kind->summary, *seed);
            std::cout << to_text(summarize(g.mesh), "target (generated)");
            std::cout << to_text(summarize(*g.tool), "tool (generated)");

            insert::InsertOptions opts;
            const insert::InsertResult r = insert::insert_mesh(g.mesh, *g.tool, opts, "demo target", "demo tool");
            const auto& rep = r.report;
            std::cout << "insertion (paper 3.1-3.2)\n";
            std::cout << fmt::format("  removed target cells  {}\n", per_type(rep.removed));
            std::cout << fmt::format("  terminal nodes/edges  {} / {} ({} non-manifold nodes)\n", rep.terminal_nodes,
                                     rep.terminal_edges, rep.non_manifold_nodes);
            std::cout << fmt::format("  filler cells added    {} (strip {}, path {})\n", per_type(rep.added),
                                     rep.strip_triangles, rep.path_triangles);
            for (const auto& t : rep.timings) std::cout << fmt::format("  {:<21} {:.3f} s\n", t.phase, t.seconds);
            if (!rep.ok()) {
              std::cout << "  self-check FAILED:\n";
              for (const auto& f : rep.failures) std::cout << "    " << f << "\n";
              return static_cast<int>(ExitCode::check_failed);
            }
            std::cout << to_text(summarize(r.mesh), "output");
            if (!out->empty()) {
              io::write_mesh(*out, r.mesh);
              std::cout << "  written to " << *out << "\n";
            }
#ifdef NHMD_HAVE_REFERENCE
            const ref::CheckReport c = ref::check_insertion_output(r.mesh, g.mesh, *g.tool);
            std::cout << "independent check (reference/: CGAL, TetGen)\n" << ref::summary_text(c);
            return c.passed() ? 0 : static_cast<int>(ExitCode::check_failed);
#else
            std::cout << "independent check: skipped (built without reference/)\n";
            return 0;
#endif
          }};
}

}  // namespace nhmd::cli
