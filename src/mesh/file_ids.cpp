#include "mesh/file_ids.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <limits>

namespace nhmd {
namespace {
const Numbering::Run& run_of(const Numbering& n, std::size_t p) {
  auto it = std::upper_bound(n.runs.begin(), n.runs.end(), p,
                             [](std::size_t x, const Numbering::Run& r) { return x < r.start; });
  return it == n.runs.begin() ? n.runs.front() : *(it - 1);
}
}  // namespace

std::int64_t Numbering::id(std::size_t p) const {
  if (!ids.empty()) return ids[p];
  const Run& r = run_of(*this, p);
  return r.first + static_cast<std::int64_t>(p - r.start);
}

const std::string& Numbering::word(std::size_t p) const { return run_of(*this, p).word; }

bool Numbering::is_position() const {
  if (!ids.empty()) {
    for (std::size_t p = 0; p < ids.size(); ++p)
      if (ids[p] != static_cast<std::int64_t>(p)) return false;
    return true;
  }
  return std::all_of(runs.begin(), runs.end(),
                     [](const Run& r) { return r.first == static_cast<std::int64_t>(r.start); });
}

Numbering Numbering::offset(std::string word, std::int64_t first, std::size_t count) {
  Numbering n;
  n.runs.push_back({0, first, std::move(word)});
  n.count = count;
  return n;
}

Numbering Numbering::from_ids(std::string word, std::vector<std::int64_t> ids) {
  Numbering n;
  n.count = ids.size();
  const std::size_t max_runs = ids.size() / 8 + 1;
  for (std::size_t p = 0; p < ids.size(); ++p) {
    // (no + 1 past the largest id: fuzz/regressions/msh/node-id-int64-max)
    if (p > 0 && ids[p - 1] < std::numeric_limits<std::int64_t>::max() && ids[p] == ids[p - 1] + 1) continue;
    if (n.runs.size() == max_runs) {  // too many stretches: keep the vector
      n.runs.assign(1, {0, 0, word});
      n.ids = std::move(ids);
      return n;
    }
    n.runs.push_back({p, ids[p], word});
  }
  if (n.runs.empty()) n.runs.push_back({0, 0, std::move(word)});
  return n;
}

namespace {
// The numbering is the positions themselves (VTK, OFF, PLY, STL facets): one run from 0. Where
// it is not, the position is printed even for an id that happens to equal it (MEDIT's
// "Tetrahedra 1" at position 1 is the first tetrahedron, not cell 1).
bool numbers_are_positions(const Numbering& n) {
  return n.ids.empty() && n.runs.size() == 1 && n.runs[0].start == 0 && n.runs[0].first == 0;
}
}  // namespace

std::string entity_name(const Numbering& n, std::size_t count, std::size_t p, const char* none_word) {
  if (!n.applies(count)) return fmt::format("{} at position {}", none_word, p);
  if (numbers_are_positions(n)) return fmt::format("{} {}", n.word(p), p);
  return fmt::format("{} {} (position {})", n.word(p), n.id(p), p);
}

std::int64_t entity_id(const Numbering& n, std::size_t count, std::size_t p) {
  return n.applies(count) ? n.id(p) : static_cast<std::int64_t>(p);
}

std::string node_list(const Numbering& n, std::size_t count, std::span<const index_t> nodes) {
  std::string ids, positions;
  const bool differ = n.applies(count) && !numbers_are_positions(n);
  for (index_t v : nodes) {
    const std::int64_t id = entity_id(n, count, v);
    ids += fmt::format("{}{}", ids.empty() ? "" : " ", id);
    positions += fmt::format("{}{}", positions.empty() ? "" : " ", v);
  }
  if (!differ) return ids;
  return fmt::format("{} (position{} {})", ids, nodes.size() == 1 ? "" : "s", positions);
}

std::string describe_numbering(const FileIds& f, std::size_t num_points, std::size_t num_cells) {
  const bool nodes = f.nodes.applies(num_points), cells = f.cells.applies(num_cells);
  if (f.format.empty() || (!nodes && !cells && !f.cells.runs.empty()))
    return "ids: 0-based positions in the mesh's order (the mesh was not read from a file, or changed since)";
  // A format without numbers for an entity (STL's vertices) says so in its text.
  auto what = [](const Numbering& n, bool applies, const std::string& are) {
    return applies || (n.runs.empty() && !are.empty()) ? are : std::string("0-based positions");
  };
  return fmt::format("ids: cells are {}, nodes are {} (position: the 0-based index in the file's order)",
                     what(f.cells, cells, f.cells_are), what(f.nodes, nodes, f.nodes_are));
}

}  // namespace nhmd
