// nhmd offset TOOL [-o OUT] [options]: S', the offset copy of the tool's closed surface (paper
// 3.3, insert/offset.hpp), as a debugging aid for volume insertion: prints how many nodes were
// halved, repaired or moved along a kernel direction, the distances and the time, and writes S'
// (the tool's surface faces over the moved points, quads kept; point data `offset_distance`, how
// far each node moved) to OUT. A tool with no valid S' prints each failing node and writes
// nothing (exit 1).
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include <fmt/format.h>

#include "cli/command.hpp"
#include "cli/read_input.hpp"
#include "insert/context.hpp"
#include "insert/offset.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::cli {

Command add_offset(CLI::App& root) {
  auto* app = root.add_subcommand(
      "offset",
      "Make S', the offset copy of a tool's closed surface (paper 3.3: each node 0.5 d_m along its normal, halved "
      "where S' would cross S or itself, the sharp-corner repair); print what it took and write S'");
  struct Args {
    std::string tool, output;
    insert::OffsetOptions options;
    bool no_repair = false, paper_only = false;
  };
  auto a = std::make_shared<Args>();
  app->add_option("TOOL", a->tool,
                  "Tool mesh (.vtk .vtu .msh .mesh .e .exo .cgns .off .obj .stl .ply): a volume mesh or a closed surface")
      ->required();
  app->add_option("-o,--output", a->output, "Write S' here (its faces over the moved points, triangles and quads)");
  app->add_option("--fraction", a->options.fraction, "Move fraction * d_m (the paper: 0.5)")
      ->check(CLI::Range(1e-6, 1.0))
      ->capture_default_str();
  app->add_option("--max-halvings", a->options.max_halvings, "Halvings per node before it fails")
      ->check(CLI::Range(0, 60))
      ->capture_default_str();
  app->add_flag("--no-sharp-repair", a->no_repair, "Halve nodes pushed into S instead of the paper's repair");
  app->add_flag("--paper-only", a->paper_only, "The paper alone: no kernel direction for saddle nodes");
  app->footer(
      "Prints one summary line (nodes and faces of S, halved nodes, halvings, sharp repairs, kernel moves, the "
      "least and largest distance moved, time). Exit 0 with a valid S', 1 if none was found (each failing node named; OUT is not "
      "written), 2 for a bad tool (not closed, not oriented).");
  return {app, [a]() {
            const MeshArrays tool = read_input(a->tool);
            const MeshArrays no_target;  // S' reads the tool side of the context only
            const insert::InsertionContext ctx(no_target, tool, a->tool);
            insert::OffsetOptions o = a->options;
            o.sharp_corner_repair = !a->no_repair;
            o.kernel_direction = !a->paper_only;
            const auto t0 = std::chrono::steady_clock::now();
            const insert::OffsetSurface off = insert::make_offset(ctx, o);
            const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
            for (const std::string& f : off.failures) fmt::print(stderr, "nhmd offset: {}\n", f);
            double lo = 0, hi = 0;
            for (index_t v : ctx.S.surface_nodes()) {
              const double d = off.distance[v];
              if (lo == 0 || d < lo) lo = d;
              hi = std::max(hi, d);
            }
            fmt::print("{}: S has {} nodes and {} faces; S' {}: {} nodes halved ({} halvings), {} sharp repairs, {} "
                       "kernel moves; distance {:.6g} .. {:.6g}; {:.3f} s\n",
                       a->tool, ctx.S.surface_nodes().size(), ctx.S.faces().size(), off.ok() ? "valid" : "NOT FOUND",
                       off.halved_nodes, off.halvings, off.sharp_repairs, off.kernel_moves, lo, hi, seconds);
            if (!off.ok()) return static_cast<int>(ExitCode::check_failed);
            if (!a->output.empty()) {
              MeshArrays out;
              out.points = off.points;
              for (const auto& f : off.surface.faces())
                out.add_cell(f.size == 4 ? CellType::quadrilateral : CellType::triangle,
                             std::span<const index_t>(f.nodes.data(), f.size));
              DataArray dist;
              dist.values = off.distance;
              out.point_data["offset_distance"] = std::move(dist);
              io::write_mesh(a->output, out);
              fmt::print("wrote {}\n", a->output);
            }
            return 0;
          }};
}

}  // namespace nhmd::cli
