// isolated_nodes.hpp. Plain C++.
#include "reference/isolated_nodes.hpp"

#include <fmt/format.h>

namespace nhmd::ref {

void report_isolated_nodes(const MeshArrays& m, Verdict& v) {
  std::vector<char> used(m.num_points(), 0);
  for (index_t n : m.connectivity) used[n] = 1;
  std::size_t isolated = 0;
  for (std::size_t n = 0; n < used.size(); ++n) {
    if (used[n]) continue;
    ++isolated;
    Offender o;
    o.kind = "isolated_node";
    o.nodes = {static_cast<index_t>(n)};
    o.points = {m.points[n]};
    o.detail = fmt::format("{} is used by no cell (isolated)", m.node_name(n));
    v.warn(std::move(o));
  }
  v.tallies["isolated_nodes"] = isolated;
}

}  // namespace nhmd::ref
