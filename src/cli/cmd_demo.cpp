// nhmd demo: the main job on a built-in example, end to end. A case of the paper is generated,
// the tool is inserted (insert_mesh), the result is judged by the independent oracles of
// reference/ when they are built, and the inputs, the result (.vtu) and a cross-section picture
// coloured by origin (.png, the paper's figures are cross-sections) go into one folder.
// Cases: fig11 (a tet sphere in a hex box, paper 3.3) and fig7 (a hex cylinder through two
// crossing quad planes, a non-manifold surface target, paper 3.2).
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli/command.hpp"
#include "cli/mesh_summary.hpp"
#include "generators/catalog.hpp"
#include "insert/insert.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"
#include "render/png.hpp"
#include "render/section_picture.hpp"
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

struct DemoCase {
  const char* name;       // --case
  const char* kind;       // nhmd generate KIND
  const char* paper;      // what it shows
  int picture_axis;       // the section's normal; the plane goes through the tool's middle
  int subdivisions;       // of the tool's surface where the kind takes it (0: the kind's default)
};

// The default is the README's main command: fig11, the volume insertion of paper 3.3.
constexpr DemoCase kCases[] = {
    // The sphere's surface subdivided 3 times (1280 triangles, edges 0.045 long on average
    // against the box's 0.125 cells), finer than its hex neighbours as in the paper's figure;
    // the generator's default (2: 320 triangles, edges 0.090) leaves pockets that the volume
    // front of issue 13 could not fill yet when this was written (branch volume, e070eb2).
    {"fig11", "paper-fig11", "paper Fig. 11, section 3.3: a volume tool inside a volume target", 2, 3},
    {"fig7", "paper-fig7", "paper Fig. 7, section 3.2: a volume tool through a non-manifold surface target", 0, 0},
};
constexpr const char* kDefaultCase = "fig11";

double middle_of(const MeshArrays& m, int axis) {
  double lo = m.points.at(0)[axis], hi = lo;
  for (const auto& p : m.points) lo = std::min(lo, p[axis]), hi = std::max(hi, p[axis]);
  return 0.5 * (lo + hi);
}
}  // namespace

Command add_demo(CLI::App& root) {
  auto* app = root.add_subcommand(
      "demo", "Run the main job on a built-in example of the paper (--case), check the result with the independent "
              "oracles, and write it with a cross-section picture coloured by origin");
  auto dir = std::make_shared<std::string>("nhmd-demo");
  auto seed = std::make_shared<std::uint64_t>(1);
  auto which = std::make_shared<std::string>(kDefaultCase);
  app->add_option("-o,--output", *dir,
                  "Folder for target.vtu, tool.vtu, result.vtu and section.png (created if missing; those four files "
                  "are replaced)")
      ->default_val("nhmd-demo");
  app->add_option("--seed", *seed, "Seed of the generated case")->default_val(1);
  app->add_option("--case", *which, "fig11 (a tet sphere in a hex box) or fig7 (a hex cylinder through two quad planes)")
      ->check(CLI::IsMember({"fig11", "fig7"}))
      ->default_val(kDefaultCase);
  return {app, [dir, seed, which]() {
            const DemoCase* dc = nullptr;
            for (const auto& c : kCases)
              if (*which == c.name) dc = &c;
            if (dc == nullptr) throw UsageError(fmt::format("demo: unknown case '{}'", *which));
            const gen::Kind* kind = gen::find_kind(dc->kind);
            if (kind == nullptr) throw std::logic_error(fmt::format("demo: generator kind {} is missing", dc->kind));
            gen::Params p;
            p.seed = *seed;
            if (dc->subdivisions > 0) p.subdivisions = dc->subdivisions;
            const gen::Generated g = gen::generate(*kind, p);
            std::cout << fmt::format("demo: {} ({})\n  nhmd generate {} --seed {}{}\n", kind->summary, dc->paper, dc->kind,
                                     *seed, dc->subdivisions > 0 ? fmt::format(" --subdivisions {}", dc->subdivisions) : "");
            std::cout << to_text(summarize(g.mesh), "target (generated)");
            std::cout << to_text(summarize(*g.tool), "tool (generated)");

            namespace fs = std::filesystem;
            std::error_code ec;
            fs::create_directories(*dir, ec);
            if (ec || !fs::is_directory(*dir))
              throw UsageError(fmt::format("demo: cannot create the output folder '{}': {}", *dir, ec.message()));
            const fs::path folder(*dir);
            const std::string target_file = (folder / "target.vtu").string(), tool_file = (folder / "tool.vtu").string();
            const std::string result_file = (folder / "result.vtu").string(), png_file = (folder / "section.png").string();
            // A result from an earlier run must not stand beside this run's inputs.
            fs::remove(result_file, ec);
            fs::remove(png_file, ec);
            const std::string violations_file = (folder / "violations.vtu").string();
            fs::remove(violations_file, ec);
            io::write_mesh(target_file, g.mesh);
            io::write_mesh(tool_file, *g.tool);

            insert::InsertOptions opts;
            const insert::InsertResult r = insert::insert_mesh(g.mesh, *g.tool, opts, target_file, tool_file);
            const auto& rep = r.report;
            std::cout << "insertion (nhmd insert)\n";
            std::cout << fmt::format("  removed target cells  {}\n", per_type(rep.removed));
            std::cout << fmt::format("  modified target cells {}\n", per_type(rep.modified));
            std::cout << fmt::format("  terminal nodes/edges/faces  {} / {} / {}\n", rep.terminal_nodes, rep.terminal_edges,
                                     rep.terminal_faces);
            std::cout << fmt::format("  filler cells added    {}\n", per_type(rep.added));
            if (rep.volume_target) {  // paper 3.3: S', S'', the front, and what went beyond the paper
              std::cout << fmt::format("  offset S'             {} node(s) halved ({} halvings), {} sharp-corner repair(s)\n",
                                       rep.offset_halved_nodes, rep.offset_halvings, rep.offset_sharp_repairs);
              std::cout << fmt::format("  extraction S''        {} node(s) moved onto S' ({} full, {} shortened, {} dropped)\n",
                                       rep.moved_nodes, rep.moves_full, rep.moves_shortened, rep.moves_dropped);
              std::cout << fmt::format("  front                 {} side triangle(s), {} side quad(s); pockets: {} one cell, {} "
                                       "star(s), {} over S'''; {} added point(s)\n",
                                       rep.side_triangles, rep.side_quads, rep.pockets_primitive, rep.pockets_star,
                                       rep.pockets_s3, rep.added_points);
              std::cout << fmt::format("  remedies              {} other point(s), {} split pocket(s), {} side face(s) off "
                                       "the shortest path, {} merged pocket(s), {} move-less round(s), {} move-back round(s), {} room round(s), {} thicker-gap "
                                       "run(s)\n",
                                       rep.remedy_point, rep.remedy_split, rep.remedy_side, rep.remedy_merge, rep.remedy_move_less, rep.remedy_move_back,
                                       rep.room_rounds, rep.remedy_offset);
              for (CellType t : all_cell_types) {
                const auto& q = rep.filler_quality[static_cast<int>(t)];
                if (q.cells != 0)
                  std::cout << fmt::format("  filler {:<14} {} cells, scaled Jacobian min {:.4f} mean {:.4f}\n", name(t),
                                           q.cells, q.min, q.mean);
              }
            }
            for (const auto& t : rep.timings) std::cout << fmt::format("  {:<21} {:.3f} s\n", t.phase, t.seconds);
            if (!rep.ok()) {
              std::cout << "  self-check FAILED (nothing written as a result):\n";
              for (const auto& f : rep.failures) std::cout << "    " << f << "\n";
              if (r.violations.num_cells() > 0) {
                io::write_mesh(violations_file, r.violations);
                std::cout << fmt::format("  {}  the failing pockets and cells (cell data \"pocket\"), for ParaView\n",
                                         violations_file);
              }
              return static_cast<int>(ExitCode::check_failed);
            }
            std::cout << to_text(summarize(r.mesh), "output");
#ifdef NHMD_HAVE_REFERENCE
            const ref::CheckReport c = ref::check_insertion_output(r.mesh, g.mesh, *g.tool);
            std::cout << "independent check (reference/: CGAL, TetGen)\n" << ref::summary_text(c);
            if (!c.passed()) {
              std::cout << fmt::format("demo: the oracles found violations; nothing written as a result (inputs in {})\n",
                                       *dir);
              return static_cast<int>(ExitCode::check_failed);
            }
#else
            std::cout << "independent check: skipped (built without reference/)\n";
#endif
            // The picture first (in memory), so that an error there leaves neither file.
            render::SectionOptions so;
            so.axis = dc->picture_axis;
            so.at = middle_of(*g.tool, so.axis);
            const render::SectionPicture pic = render::render_section(r.mesh, so);
            io::write_mesh(result_file, r.mesh);
            render::write_png(png_file, pic.image);
            std::cout << fmt::format("written:\n  {}  the inputs (nhmd insert {} {} -o OUT reproduces the result)\n",
                                     fmt::format("{}, {}", target_file, tool_file), target_file, tool_file);
            std::cout << fmt::format("  {}  the result, cell data \"origin\" (0 target kept, 1 target modified, 2 tool, "
                                     "3 filler)\n",
                                     result_file);
            std::cout << fmt::format("  {}  the cross-section {} = {} coloured by origin ({} cells cut; nhmd section "
                                     "draws others)\n",
                                     png_file, "xyz"[so.axis], *so.at, pic.cells_cut);
            return 0;
          }};
}

}  // namespace nhmd::cli
