#include "insert/insert.hpp"

#include <algorithm>
#include <chrono>
#include <fmt/format.h>
#include <set>

#include "check/input_check.hpp"
#include "insert/connect_lines.hpp"
#include "insert/connect_surface.hpp"
#include "insert/context.hpp"
#include "insert/detect.hpp"
#include "insert/assemble.hpp"
#include "insert/phases.hpp"
#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {

InsertResult insert_mesh(const MeshArrays& target, const MeshArrays& tool, const InsertOptions& options,
                         const std::string& target_name, const std::string& tool_name) {
  validate_arrays(target, target_name);
  validate_arrays(tool, tool_name);
  if (target.num_cells() == 0) throw InputError(fmt::format("{}: the target has no cells", target_name));

  InsertResult result;
  InsertReport& r = result.report;
  r.target_cells = target.count_by_type();
  r.tool_cells = tool.count_by_type();
  Phases phases(r, options);
  if (!options.trust_inputs) {
    phases.start("input check");
    check::require_valid_inputs(target, tool, target_name, tool_name, options.threads);
  }

  const std::size_t builds_before = Nhmd::builds();
  InsertionContext ctx(target, tool, tool_name, [&](std::string_view name) { phases.start(std::string(name)); });
  if (ctx.surface.triangles.empty())
    throw InputError(fmt::format("{}: the tool's surface has no triangles", tool_name));
  if (target.dimension() == 3) {
    insert_volume(ctx, options, phases, result);
    r.target_nhmd_builds = ctx.target_nhmd_builds();
    r.nhmd_builds = Nhmd::builds() - builds_before;
    phases.stop();
    return result;
  }

  phases.start("detect");
  detect_undesired(ctx, options.extra_layers, options.threads);
  const Detection& det = ctx.detection;
  for (Side s : det.node_side) {
    r.target_nodes_inside += s == Side::inside;
    r.target_nodes_boundary += s == Side::boundary;
  }

  // Where the surface connection finds no valid filler, the hole grows by one local layer
  // around the nodes it names and the connection is made again, up to room_rounds times. A
  // round changes only the removal mask of the context; its structures are reused.
  LineConnection lines;
  SurfaceConnection strip;
  for (int round = 0;; ++round) {
    const std::string again = round > 0 ? fmt::format(" (room round {})", round) : "";
    phases.start("work region", again.empty() ? "" : "work region" + again);
    ctx.index_work_region();
    phases.start("connect lines", again.empty() ? "" : "connect lines" + again);
    lines = connect_lines(ctx, options.paper_only);
    phases.start("connect surface", again.empty() ? "" : "connect surface" + again);
    strip = connect_surface(ctx, options.paper_only);
    if (strip.failures.empty() || options.paper_only || round >= options.room_rounds) break;
    phases.start("make room");
    if (make_room(ctx, strip.stuck_nodes) == 0) break;
    ++r.room_rounds;
  }
  r.removed = det.removed_by_type;
  r.removed_node_inside = det.removed_node_inside;
  r.removed_touching = det.removed_touching;
  r.removed_extra = det.removed_extra;
  r.removed_room = det.removed_room;
  r.terminal_nodes = det.terminal_nodes.size();
  r.terminal_edges = det.terminal_edges.size();
  r.terminal_faces = det.terminal_faces.size();
  r.lines_not_to_closest = lines.not_closest;
  for (const auto& f : lines.failures) r.failures.push_back("connect lines: " + f);
  r.strip_triangles = strip.strip_triangles;
  r.path_triangles = strip.path_triangles;
  r.apex_not_closest = strip.apex_not_closest;
  r.groups_split = strip.groups_split;
  r.non_manifold_nodes = strip.non_manifold_nodes;
  for (const auto& f : strip.failures) r.failures.push_back("connect surface: " + f);
  r.added[static_cast<int>(CellType::line)] = lines.lines.size();
  r.added[static_cast<int>(CellType::triangle)] = strip.triangles.size();

  phases.start("assemble");
  std::vector<FillerCell> fillers;
  fillers.reserve(lines.lines.size() + strip.triangles.size());
  for (const auto& l : lines.lines) fillers.push_back({CellType::line, {ctx.work.target(l[0]), ctx.work.tool(l[1])}});
  for (const auto& t : strip.triangles) fillers.push_back({CellType::triangle, {t[0], t[1], t[2]}});
  result.mesh = assemble_output(ctx, fillers, {});
  r.output_nodes = result.mesh.num_points();
  r.output_cells = result.mesh.num_cells();
  r.target_nhmd_builds = ctx.target_nhmd_builds();
  r.nhmd_builds = Nhmd::builds() - builds_before;
  phases.stop();
  return result;
}

}  // namespace nhmd::insert
