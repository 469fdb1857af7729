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
#include "insert/origin.hpp"
#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd::insert {

namespace {

class Phases {
 public:
  Phases(InsertReport& r, const InsertOptions& o) : report_(r), options_(o) {}
  ~Phases() { stop(); }
  /// Starts phase `name`; progress shows `label` if given (the phase's time goes to `name`).
  void start(std::string name, const std::string& label = {}) {
    stop();
    if (options_.progress) options_.progress(label.empty() ? name : label);
    name_ = std::move(name);
    begin_ = std::chrono::steady_clock::now();
  }
  void stop() {
    if (name_.empty()) return;
    const std::chrono::duration<double> d = std::chrono::steady_clock::now() - begin_;
    // A phase run again (a connection redone after make_room) adds to its first entry.
    auto it = std::find_if(report_.timings.begin(), report_.timings.end(),
                           [&](const PhaseTime& p) { return p.phase == name_; });
    if (it == report_.timings.end())
      report_.timings.push_back({name_, d.count()});
    else
      it->seconds += d.count();
    name_.clear();
  }

 private:
  InsertReport& report_;
  const InsertOptions& options_;
  std::string name_;
  std::chrono::steady_clock::time_point begin_;
};

MeshArrays assemble(const InsertionContext& ctx, const LineConnection& lines, const SurfaceConnection& surface) {
  const MeshArrays& target = ctx.target;
  const MeshArrays& tool = ctx.tool;
  const Detection& det = ctx.detection;
  MeshArrays out;
  out.points = tool.points;
  // Kept target nodes: those the kept cells or the new cells use, in target order.
  std::vector<index_t> new_id(target.num_points(), invalid_index);
  for (index_t c = 0; c < target.num_cells(); ++c)
    if (!det.removed(TargetCell(c)))
      for (index_t v : target.cell(c)) new_id[v] = 0;
  for (const auto& l : lines.lines) new_id[l[0]] = 0;
  for (const auto& t : surface.triangles)
    for (WorkNode w : t)
      if (!ctx.work.is_tool(w)) new_id[ctx.work.target_id(w)] = 0;
  for (index_t v = 0; v < target.num_points(); ++v)
    if (new_id[v] == 0) {
      new_id[v] = static_cast<index_t>(out.points.size());
      out.points.push_back(target.points[v]);
    }
  auto work = [&](WorkNode w) { return ctx.work.is_tool(w) ? ctx.work.tool_id(w) : new_id[ctx.work.target_id(w)]; };

  std::set<std::string> keys;
  for (const auto& [k, v] : target.cell_data) keys.insert(k);
  for (const auto& [k, v] : tool.cell_data) keys.insert(k);
  keys.erase("origin");
  std::vector<std::int64_t> origin;
  std::map<std::string, std::vector<std::int64_t>> data;
  auto carry = [&](const MeshArrays& from, index_t c) {
    for (const std::string& k : keys) {
      auto it = from.cell_data.find(k);
      data[k].push_back(it == from.cell_data.end() ? 0 : it->second[c]);
    }
  };
  auto none = [&]() {
    for (const std::string& k : keys) data[k].push_back(0);
  };

  for (index_t c = 0; c < tool.num_cells(); ++c) {
    out.add_cell(tool.cell_types[c], tool.cell(c));
    origin.push_back(origin::tool);
    carry(tool, c);
  }
  std::vector<index_t> nodes;
  for (index_t c = 0; c < target.num_cells(); ++c) {
    if (det.removed(TargetCell(c))) continue;
    nodes.clear();
    for (index_t v : target.cell(c)) nodes.push_back(new_id[v]);
    out.add_cell(target.cell_types[c], nodes);
    origin.push_back(origin::target_kept);
    carry(target, c);
  }
  for (const auto& l : lines.lines) {
    out.add_cell(CellType::line, {new_id[l[0]], l[1]});
    origin.push_back(origin::filler);
    none();
  }
  for (const auto& t : surface.triangles) {
    out.add_cell(CellType::triangle, {work(t[0]), work(t[1]), work(t[2])});
    origin.push_back(origin::filler);
    none();
  }
  out.cell_data = std::move(data);
  out.cell_data["origin"] = std::move(origin);
  return out;
}

}  // namespace

InsertResult insert_mesh(const MeshArrays& target, const MeshArrays& tool, const InsertOptions& options,
                         const std::string& target_name, const std::string& tool_name) {
  validate_arrays(target, target_name);
  validate_arrays(tool, tool_name);
  if (target.dimension() == 3)
    throw UsageError(fmt::format("{}: volume targets (3D cells) are not supported yet (insertion part 2); "
                                 "nhmd insert handles line and surface targets",
                                 target_name));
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
  result.mesh = assemble(ctx, lines, strip);
  r.output_nodes = result.mesh.num_points();
  r.output_cells = result.mesh.num_cells();
  r.target_nhmd_builds = ctx.target_nhmd_builds();
  r.nhmd_builds = Nhmd::builds() - builds_before;
  phases.stop();
  return result;
}

}  // namespace nhmd::insert
