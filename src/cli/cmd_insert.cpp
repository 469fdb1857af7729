// nhmd insert TARGET TOOL -o OUT [--report FILE.json] [--violations FILE] [--extra-layers N] [--room-rounds N]
// [--paper-only] [--no-extraction] [--no-merge-pockets] [--no-move-back] [--threads N] [--quiet] [--trust-inputs]: both inputs are checked first
// (check/input_check.hpp; invalid: exit 2); the insertion pipeline of insert/insert.hpp for line,
// surface and volume targets. A failed self-check writes no mesh: it prints the evidence, writes
// the report (and the failing pockets to --violations), and exits 1.
#include <fmt/format.h>

#include <chrono>
#include <cstdio>
#include <nlohmann/json.hpp>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "insert/insert.hpp"
#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {

namespace {

struct InsertArgs {
  std::string target, tool, out, report, violations;
  int extra_layers = 0;
  int room_rounds = insert::InsertOptions{}.room_rounds;
  unsigned threads = 1;
  bool quiet = false;
  bool trust_inputs = false;
  bool paper_only = false;
  bool no_extraction = false;
  bool no_merge_pockets = false;
  bool no_move_back = false;
  double offset_fraction = 0.5;
};

nlohmann::json per_type(const std::array<std::size_t, 7>& n) {
  nlohmann::json j = nlohmann::json::object();
  for (CellType t : all_cell_types)
    if (n[static_cast<int>(t)] > 0) j[std::string(name(t))] = n[static_cast<int>(t)];
  return j;
}

nlohmann::json report_json(const InsertArgs& a, const insert::InsertReport& r, double read_s, double write_s) {
  nlohmann::json j;
  j["ok"] = r.ok();
  j["target"] = a.target;
  j["tool"] = a.tool;
  j["output"] = r.ok() ? nlohmann::json(a.out) : nlohmann::json(nullptr);
  j["extra_layers"] = a.extra_layers;
  j["paper_only"] = a.paper_only;
  j["cells"] = {{"target", per_type(r.target_cells)}, {"tool", per_type(r.tool_cells)},
                {"removed", per_type(r.removed)},     {"modified", per_type(r.modified)},
                {"added", per_type(r.added)},         {"output", r.output_cells}};
  j["removal"] = {{"node_inside", r.removed_node_inside},
                  {"touching_tool", r.removed_touching},
                  {"extra_layers", r.removed_extra},
                  {"room", r.removed_room},
                  {"room_rounds", r.room_rounds}};
  j["nodes"] = {{"target_inside", r.target_nodes_inside},
                {"target_on_tool_surface", r.target_nodes_boundary},
                {"output", r.output_nodes}};
  j["terminal"] = {{"nodes", r.terminal_nodes},
                   {"edges", r.terminal_edges},
                   {"faces", r.terminal_faces},
                   {"non_manifold_nodes", r.non_manifold_nodes}};
  j["connection"] = {{"strip_triangles", r.strip_triangles},
                     {"path_triangles", r.path_triangles},
                     {"strip_apex_not_closest_node", r.apex_not_closest},
                     {"non_manifold_groups_split", r.groups_split},
                     {"lines_not_to_closest_node", r.lines_not_to_closest}};
  nlohmann::json t = nlohmann::json::array();
  t.push_back({{"phase", "read"}, {"seconds", read_s}});
  for (const auto& p : r.timings) t.push_back({{"phase", p.phase}, {"seconds", p.seconds}});
  if (r.ok()) t.push_back({{"phase", "write"}, {"seconds", write_s}});
  j["timings"] = t;
  if (r.volume_target) {
    nlohmann::json q = nlohmann::json::object();
    for (CellType ct : all_cell_types) {
      const auto& s = r.filler_quality[static_cast<int>(ct)];
      if (s.cells) q[std::string(name(ct))] = {{"cells", s.cells}, {"min_scaled_jacobian", s.min}, {"mean_scaled_jacobian", s.mean}};
    }
    j["volume"] = {{"offset", {{"halved_nodes", r.offset_halved_nodes}, {"halvings", r.offset_halvings},
                               {"sharp_corner_repairs", r.offset_sharp_repairs}, {"kernel_direction_moves", r.offset_kernel_moves}}},
                   {"extraction", {{"moved_nodes", r.moved_nodes}, {"moved_onto_offset", r.moves_full},
                                   {"moved_part_way", r.moves_shortened}, {"not_moved", r.moves_dropped}}},
                   {"front", {{"side_triangles", r.side_triangles}, {"side_quads", r.side_quads},
                              {"pockets_one_cell", r.pockets_primitive}, {"pockets_from_added_point", r.pockets_star},
                              {"pockets_over_tool_faces", r.pockets_s3}, {"added_points", r.added_points}}},
                   {"remedies", {{"other_interior_point", r.remedy_point}, {"split_pocket", r.remedy_split},
                                 {"side_off_shortest_path", r.remedy_side},
                                 {"merged_pockets", r.remedy_merge},
                                 {"move_less_rounds", r.remedy_move_less},
                                 {"move_back_rounds", r.remedy_move_back}, {"offset_runs", r.remedy_offset}, {"room_rounds", r.room_rounds},
                                 {"cells_removed_for_room", r.removed_room}}},
                   {"filler_quality", q}};
  }
  j["structures"] = {{"target_nhmd_builds", r.target_nhmd_builds}, {"nhmd_builds", r.nhmd_builds}};
  j["failures"] = r.failures;
  return j;
}

// Options that do nothing for this target or next to another option are usage errors, not
// silence (README "Exit codes": 3). Checked once the target is read (its dimension decides).
void require_options_apply(const CLI::App& app, const InsertArgs& a, const MeshArrays& target) {
  auto given = [&](const char* o) { return app.count(o) > 0; };
  const int dim = target.dimension();
  if (dim != 3) {
    const std::string kind = dim == 1 ? "line" : "surface";
    for (const char* o : {"--violations", "--no-extraction", "--no-merge-pockets", "--no-move-back", "--offset-fraction"})
      if (given(o))
        throw UsageError(fmt::format("insert: {} applies to volume targets only; {} is a {} target", o, a.target, kind));
    if (dim == 1 && given("--room-rounds"))
      throw UsageError(fmt::format("insert: --room-rounds applies to surface and volume targets; {} is a line target",
                                   a.target));
  }
  if (a.paper_only)
    for (const char* o : {"--room-rounds", "--no-merge-pockets", "--no-move-back"})
      if (given(o))
        throw UsageError(fmt::format("insert: {} has no effect with --paper-only, which has no room rounds, "
                                     "merged pockets or moves back",
                                     o));
  if (a.no_extraction && given("--no-move-back"))
    throw UsageError("insert: --no-move-back has no effect with --no-extraction (only moved nodes move back)");
}

}  // namespace

Command add_insert(CLI::App& root) {
  auto* app = root.add_subcommand(
      "insert", "Insert a tool mesh into a line, surface or volume target mesh (paper section 3); a volume "
                "target's tool must lie inside it, away from its boundary (part 2)");
  auto a = std::make_shared<InsertArgs>();
  app->add_option("TARGET", a->target, "Target mesh (lines, triangles and quads, or 3D cells)")->required();
  app->add_option("TOOL", a->tool, "Tool mesh: a closed surface, or a volume mesh whose boundary is used")->required();
  app->add_option("-o,--output", a->out, "Output mesh (format by extension), with cell data \"origin\": "
                                         "0 target kept, 1 target modified, 2 tool, 3 filler")
      ->required();
  app->add_option("--report", a->report, "Write a JSON report: counts removed/modified/added per type, timings");
  app->add_option("--violations", a->violations,
                  "If the insertion fails, write the pockets the volume front could not fill (their faces, cell "
                  "data \"pocket\") to this mesh (.vtu, .vtk)");
  app->add_option("--extra-layers", a->extra_layers, "Remove N more layers of target cells around the tool")
      ->check(CLI::Range(0, 1000));
  app->add_option("--room-rounds", a->room_rounds,
                  "Where the surface connection finds no valid filler, grow the hole by one local layer "
                  "around the failing nodes and connect again, at most N times (0: report the failure)")
      ->check(CLI::Range(0, 1000));
  app->add_option("--threads", a->threads, "Threads for the inside classification and the input check (0: all cores); "
                                           "the output does not depend on it")
      ->check(CLI::Range(0u, 1024u));
  app->add_flag("--paper-only", a->paper_only,
                "The paper's connection alone, for comparison: closest apexes, plain shortest paths, lines to "
                "the closest node; no next-closest apex, guarded fan, local repair or room round (the self-check "
                "still decides whether the output is written)");
  app->add_flag("--no-extraction", a->no_extraction,
                "Volume targets: leave the terminal nodes where they are instead of moving them onto the offset "
                "surface S' (a wider gap; for comparison and diagnosis)");
  app->add_flag("--no-merge-pockets", a->no_merge_pockets,
                "Volume targets: do not fill the S'' faces of a failed pocket together with their neighbours "
                "as one pocket (a remedy beyond the paper; for comparison and diagnosis)");
  app->add_flag("--no-move-back", a->no_move_back,
                "Volume targets: where the hole cannot grow around a pocket the front cannot fill, do not move its "
                "nodes away from the tool into their kept cells (a remedy beyond the paper; for comparison)");
  app->add_option("--offset-fraction", a->offset_fraction,
                  "Volume targets: S' moves each node of the tool's surface this share of the shortest edge at "
                  "the node (the paper's 0.5; larger: a thicker gap)")
      ->check(CLI::Range(0.01, 100.0));
  app->add_flag("--quiet", a->quiet, "No progress messages on stderr");
  app->add_flag("--trust-inputs", a->trust_inputs,
                "Skip the check of both inputs (valid cells, a conforming tool with a closed, oriented, "
                "non-self-intersecting surface, non-overlapping target cells) for inputs checked already");
  return {app, [a, app]() {
            using clock = std::chrono::steady_clock;
            const auto start = clock::now();
            auto elapsed = [&] { return std::chrono::duration<double>(clock::now() - start).count(); };
            // Progress only once the run has lasted a second: short runs stay silent.
            auto progress = [&, quiet = a->quiet](std::string_view phase) {
              if (!quiet && elapsed() >= 1.0) fmt::print(stderr, "nhmd insert: {:.1f} s: {}\n", elapsed(), phase);
            };
            if (!io::is_supported_extension(io::extension_of(a->out)))
              throw UsageError(fmt::format("{}: unsupported output format", a->out));
            if (!a->violations.empty() && !io::is_supported_extension(io::extension_of(a->violations)))
              throw UsageError(fmt::format("{}: unsupported violations format", a->violations));
            const MeshArrays target = read_input(a->target);
            require_options_apply(*app, *a, target);
            const MeshArrays tool = read_input(a->tool);
            const double read_s = elapsed();
            insert::InsertOptions options;
            options.extra_layers = a->extra_layers;
            options.room_rounds = a->room_rounds;
            options.threads = a->threads;
            options.trust_inputs = a->trust_inputs;
            options.paper_only = a->paper_only;
            options.extract = !a->no_extraction;
            options.merge_pockets = !a->no_merge_pockets;
            options.move_back = !a->no_move_back;
            options.offset_fraction = a->offset_fraction;
            options.progress = progress;
            const insert::InsertResult result = insert::insert_mesh(target, tool, options, a->target, a->tool);
            double write_s = 0;
            if (result.report.ok()) {
              progress("write");
              const double w0 = elapsed();
              io::write_mesh(a->out, result.mesh);
              write_s = elapsed() - w0;
            }
            if (!a->report.empty()) {
              const std::string text = report_json(*a, result.report, read_s, write_s).dump(2) + "\n";
              io::write_file_atomically(a->report, [&](std::ostream& os) { os << text; });
            }
            if (!result.report.ok()) {
              fmt::print(stderr, "nhmd insert: the result breaks a guarantee; {} not written. Evidence:\n", a->out);
              for (const auto& f : result.report.failures) fmt::print(stderr, "  {}\n", f);
              if (!a->violations.empty()) {
                io::write_mesh(a->violations, result.violations);
                fmt::print(stderr, "nhmd insert: the failing pockets ({} faces) are in {}\n",
                           result.violations.num_cells(), a->violations);
              }
              return static_cast<int>(ExitCode::check_failed);
            }
            if (!a->quiet && elapsed() >= 1.0) fmt::print(stderr, "nhmd insert: done in {:.1f} s\n", elapsed());
            return 0;
          }};
}

}  // namespace nhmd::cli
