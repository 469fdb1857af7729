#include "insert/assemble.hpp"

#include <algorithm>
#include <map>
#include <set>
#include <string>

#include "insert/origin.hpp"

namespace nhmd::insert {

MeshArrays assemble_output(const InsertionContext& ctx, std::span<const FillerCell> fillers,
                           std::span<const TargetCell> modified) {
  const MeshArrays& target = ctx.target;
  const MeshArrays& tool = ctx.tool;
  const Detection& det = ctx.detection;
  MeshArrays out;
  out.points = tool.points;
  // Kept target nodes: those the kept cells or the fillers use, in target order; then the
  // added points the fillers use, in order.
  std::vector<index_t> new_id(target.num_points(), invalid_index);
  std::vector<index_t> added_id(ctx.added_points.size(), invalid_index);
  for (index_t c = 0; c < target.num_cells(); ++c)
    if (!det.removed(TargetCell(c)))
      for (index_t v : target.cell(c)) new_id[v] = 0;
  for (const FillerCell& f : fillers)
    for (int i = 0; i < num_nodes(f.type); ++i) {
      const WorkNode w = f.nodes[i];
      if (ctx.work.is_target(w)) new_id[ctx.work.target_id(w)] = 0;
      if (ctx.work.is_added(w)) added_id[ctx.work.added_id(w)] = 0;
    }
  for (index_t v = 0; v < target.num_points(); ++v)
    if (new_id[v] == 0) {
      new_id[v] = static_cast<index_t>(out.points.size());
      out.points.push_back(ctx.target_points[v]);
    }
  for (index_t k = 0; k < added_id.size(); ++k)
    if (added_id[k] == 0) {
      added_id[k] = static_cast<index_t>(out.points.size());
      out.points.push_back(ctx.added_points[k]);
    }
  auto work = [&](WorkNode w) {
    if (ctx.work.is_tool(w)) return ctx.work.tool_id(w);
    if (ctx.work.is_added(w)) return added_id[ctx.work.added_id(w)];
    return new_id[ctx.work.target_id(w)];
  };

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
    origin.push_back(std::binary_search(modified.begin(), modified.end(), TargetCell(c)) ? origin::target_modified
                                                                                          : origin::target_kept);
    carry(target, c);
  }
  for (const FillerCell& f : fillers) {
    nodes.clear();
    for (int i = 0; i < num_nodes(f.type); ++i) nodes.push_back(work(f.nodes[i]));
    out.add_cell(f.type, nodes);
    origin.push_back(origin::filler);
    none();
  }
  out.cell_data = std::move(data);
  out.cell_data["origin"] = std::move(origin);
  return out;
}

}  // namespace nhmd::insert
