// Gmsh MSH writer: 4.1 (default) or 2.2, ASCII or binary (native byte order, 8-byte size_t).
// Node tags are 1..N in point order, element tags 1..M in cell order, except for a mesh read
// from an MSH file and unchanged in size since: it keeps the file's node and element tags
// (MeshArrays::file_ids; where they are positive and distinct, and fit 32 bits in 2.2), so that
// `nhmd convert a.msh b.msh` and messages about b.msh name the same tags as a.msh. The file ids
// of other formats are their positions, so they give 1..N and 1..M. Coordinates are written
// bit-exactly: shortest round-trip decimals in ASCII, raw doubles in binary.
// Tags: the physical tag of a cell comes from cell data "gmsh:physical" (else "medit:ref", else
// none) and its elementary entity from "gmsh:geometrical". In 4.1 a physical tag belongs to an
// entity, so each (dimension, entity, physical) triple gets its own entity: the entity keeps the
// cell's "gmsh:geometrical" value when that is a positive int not already taken in its dimension
// by another physical tag, else a fresh tag above the largest one used. Without any cell data
// there is one entity per dimension (tag 1) and no physical group.
// Data: $PhysicalNames from MeshArrays::physical_names; after $Elements, one $NodeData per
// point_data array, one $ElementData per cell_fields array and per integer cell_data array other
// than the two Gmsh tags (e.g. "origin", "medit:ref"), named after the array (one time step, 0).
// 4.1 element blocks are the runs of consecutive cells with the same type and entity, so cell
// order survives a round trip exactly. In 2.2 each element carries its own (physical, elementary)
// pair, so both tags survive as they are.
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <climits>
#include <cmath>
#include <limits>
#include <map>
#include <ostream>
#include <tuple>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

struct Tagging {
  std::vector<int> entity;    // per cell: entity tag within the cell's dimension
  std::vector<int> physical;  // per cell: physical tag, 0 = none
  std::array<std::map<int, int>, 4> entities;  // per dimension: entity tag -> physical tag (0 = none)
};

// The tags written for nodes and cells (see the header).
struct FileTags {
  std::vector<std::uint64_t> node, cell;  // empty: 1..N
  [[nodiscard]] std::uint64_t node_tag(std::size_t i) const { return node.empty() ? i + 1 : node[i]; }
  [[nodiscard]] std::uint64_t cell_tag(std::size_t c) const { return cell.empty() ? c + 1 : cell[c]; }
};

std::vector<std::uint64_t> kept_tags(const Numbering& n, std::size_t count, std::uint64_t max_tag) {
  if (!n.applies(count)) return {};
  std::vector<std::uint64_t> tags(count);
  bool identity = true;
  for (std::size_t i = 0; i < count; ++i) {
    const std::int64_t id = n.id(i);
    if (id <= 0 || static_cast<std::uint64_t>(id) > max_tag) return {};
    tags[i] = static_cast<std::uint64_t>(id);
    identity = identity && tags[i] == i + 1;
  }
  if (identity) return {};
  std::vector<std::uint64_t> sorted = tags;
  std::sort(sorted.begin(), sorted.end());
  if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) return {};
  return tags;
}

FileTags file_tags(const MeshArrays& m, std::uint64_t max_tag) {
  FileTags t;
  if (m.file_ids.format != "Gmsh MSH") return t;
  t.node = kept_tags(m.file_ids.nodes, m.num_points(), max_tag);
  t.cell = kept_tags(m.file_ids.cells, m.num_cells(), max_tag);
  return t;
}

std::pair<std::uint64_t, std::uint64_t> tag_range(const std::vector<std::uint64_t>& tags, std::uint64_t n) {
  if (n == 0) return {0, 0};
  if (tags.empty()) return {1, n};
  const auto [lo, hi] = std::minmax_element(tags.begin(), tags.end());
  return {*lo, *hi};
}

int checked_tag(std::int64_t v, const std::string& key, std::size_t cell) {
  if (v < INT_MIN || v > INT_MAX)
    throw InputError(fmt::format("cell data '{}' of cell {}: {} does not fit a Gmsh tag (32-bit int)", key, cell, v));
  return static_cast<int>(v);
}

const std::vector<std::int64_t>* find_data(const MeshArrays& m, const std::string& key) {
  auto it = m.cell_data.find(key);
  return it == m.cell_data.end() ? nullptr : &it->second;
}

Tagging assign_tags(const MeshArrays& m) {
  Tagging t;
  const std::size_t n = m.num_cells();
  t.entity.resize(n);
  t.physical.resize(n);
  const auto* geo = find_data(m, "gmsh:geometrical");
  std::string phys_key = "gmsh:physical";
  const auto* phys = find_data(m, phys_key);
  if (phys == nullptr) {
    phys_key = "medit:ref";
    phys = find_data(m, phys_key);
  }
  std::array<std::int64_t, 4> next{};  // fresh tags start above every positive geometrical tag
  if (geo != nullptr)
    for (std::size_t c = 0; c < n; ++c) {
      auto& x = next[dimension(m.cell_types[c])];
      if ((*geo)[c] > 0 && (*geo)[c] <= INT_MAX) x = std::max(x, (*geo)[c]);
    }
  std::map<std::tuple<int, std::int64_t, int>, int> assigned;
  for (std::size_t c = 0; c < n; ++c) {
    const int d = dimension(m.cell_types[c]);
    const int p = phys != nullptr ? checked_tag((*phys)[c], phys_key, c) : 0;
    const std::int64_t g = geo != nullptr ? (*geo)[c] : 0;
    t.physical[c] = p;
    auto [it, fresh] = assigned.try_emplace({d, g, p}, 0);
    if (fresh) {
      int tag = 0;
      if (g > 0 && g <= INT_MAX && !t.entities[d].contains(static_cast<int>(g))) {
        tag = static_cast<int>(g);
      } else if (next[d] < INT_MAX) {
        tag = static_cast<int>(++next[d]);
      } else {  // a geometrical tag of INT_MAX leaves none above it (fuzz/regressions/msh): the smallest free one
        tag = 1;
        for (const auto& entry : t.entities[d]) {
          if (entry.first > tag) break;
          if (entry.first == tag) ++tag;
        }
      }
      t.entities[d][tag] = p;
      it->second = tag;
    }
    t.entity[c] = it->second;
  }
  return t;
}

// Output buffer: text through fmt, raw values as their bytes; flushed in 1 MB pieces.
class Out {
 public:
  explicit Out(std::ostream& os) : os_(os) {}
  ~Out() = default;
  template <class... A>
  void text(fmt::format_string<A...> f, A&&... a) {
    fmt::format_to(std::back_inserter(buf_), f, std::forward<A>(a)...);
    maybe_flush();
  }
  template <class T>
  void raw(T v) {
    const char* p = reinterpret_cast<const char*>(&v);
    buf_.append(p, p + sizeof(T));
    maybe_flush();
  }
  void flush() {
    os_.write(buf_.data(), static_cast<std::streamsize>(buf_.size()));
    buf_.clear();
  }

 private:
  void maybe_flush() {
    if (buf_.size() > (1u << 20)) flush();
  }
  std::ostream& os_;
  fmt::memory_buffer buf_;
};

void write_format(Out& o, const char* version, bool binary) {
  o.text("$MeshFormat\n{} {} 8\n", version, binary ? 1 : 0);
  if (binary) {
    o.raw(std::int32_t{1});
    o.text("\n");
  }
  o.text("$EndMeshFormat\n");
}

// A name as a Gmsh string tag (double quotes would end it early).
std::string quoted(const std::string& name) {
  std::string s = name;
  std::replace(s.begin(), s.end(), '"', '\'');
  return "\"" + s + "\"";
}

void write_physical_names(Out& o, const MeshArrays& m) {
  if (m.physical_names.empty()) return;
  o.text("$PhysicalNames\n{}\n", m.physical_names.size());
  for (const auto& [key, name] : m.physical_names) o.text("{} {} {}\n", key.first, key.second, quoted(name));
  o.text("$EndPhysicalNames\n");
}

// One data section: `n` entries (tags from tag(i)), `components` values each from value(i, k).
template <class Tag, class Value>
void write_data(Out& o, const char* section, const std::string& name, std::size_t n, int components, bool binary,
                Tag tag, Value value) {
  // An entry with a NaN (no value: e.g. a CGNS cell-centred field on a boundary face) is left
  // out, as Gmsh views leave out elements without data; the reader gives absent entries NaN.
  auto has_nan = [&](std::size_t i) {
    for (int k = 0; k < components; ++k)
      if (std::isnan(static_cast<double>(value(i, k)))) return true;
    return false;
  };
  std::size_t entries = 0;
  for (std::size_t i = 0; i < n; ++i) entries += has_nan(i) ? 0 : 1;
  o.text("${}\n1\n{}\n1\n0\n3\n0\n{}\n{}\n", section, quoted(name), components, entries);
  for (std::size_t i = 0; i < n; ++i) {
    if (has_nan(i)) continue;
    if (binary) {
      o.raw(static_cast<std::int32_t>(tag(i)));
      for (int k = 0; k < components; ++k) o.raw(value(i, k));
    } else {
      o.text("{}", tag(i));
      for (int k = 0; k < components; ++k) o.text(" {}", value(i, k));
      o.text("\n");
    }
  }
  if (binary) o.text("\n");
  o.text("$End{}\n", section);
}

void write_all_data(Out& o, const MeshArrays& m, bool binary, const FileTags& ft) {
  const bool any = !m.point_data.empty() || !m.cell_fields.empty() ||
                   std::any_of(m.cell_data.begin(), m.cell_data.end(), [](const auto& kv) {
                     return kv.first != "gmsh:physical" && kv.first != "gmsh:geometrical";
                   });
  if (any && binary && (tag_range(ft.node, m.num_points()).second > static_cast<std::uint64_t>(INT_MAX) ||
                        tag_range(ft.cell, m.num_cells()).second > static_cast<std::uint64_t>(INT_MAX)))
    throw InputError("MSH data sections store tags as 32-bit ints: mesh too large for its point or cell data");
  const auto node_tag = [&ft](std::size_t i) { return ft.node_tag(i); };
  const auto cell_tag = [&ft](std::size_t c) { return ft.cell_tag(c); };
  for (const auto& [name, a] : m.point_data)
    write_data(o, "NodeData", name, m.num_points(), a.components, binary, node_tag,
               [&a = a](std::size_t i, int k) { return a.values[i * static_cast<std::size_t>(a.components) + k]; });
  for (const auto& [name, a] : m.cell_fields)
    write_data(o, "ElementData", name, m.num_cells(), a.components, binary, cell_tag,
               [&a = a](std::size_t i, int k) { return a.values[i * static_cast<std::size_t>(a.components) + k]; });
  for (const auto& [name, v] : m.cell_data) {
    if (name == "gmsh:physical" || name == "gmsh:geometrical") continue;
    write_data(o, "ElementData", name, m.num_cells(), 1, binary, cell_tag,
               [&v = v](std::size_t i, int) { return static_cast<double>(v[i]); });
  }
}

void write_v41(Out& o, const MeshArrays& m, bool binary) {
  const Tagging t = assign_tags(m);
  const FileTags ft = file_tags(m, static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max()));
  write_format(o, "4.1", binary);
  write_physical_names(o, m);

  // $Entities, with each entity's bounding box over its cells' nodes.
  using Box = std::array<double, 6>;
  std::array<std::map<int, Box>, 4> boxes;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const int d = dimension(m.cell_types[c]);
    auto [it, fresh] = boxes[d].try_emplace(t.entity[c]);
    Box& b = it->second;
    if (fresh) b = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max(),
                    std::numeric_limits<double>::max(), std::numeric_limits<double>::lowest(),
                    std::numeric_limits<double>::lowest(), std::numeric_limits<double>::lowest()};
    for (index_t v : m.cell(c))
      for (int k = 0; k < 3; ++k) {
        b[k] = std::min(b[k], m.points[v][k]);
        b[3 + k] = std::max(b[3 + k], m.points[v][k]);
      }
  }
  o.text("$Entities\n");
  if (binary) {
    for (int d = 0; d < 4; ++d) o.raw(static_cast<std::uint64_t>(t.entities[d].size()));
  } else {
    o.text("{} {} {} {}\n", t.entities[0].size(), t.entities[1].size(), t.entities[2].size(), t.entities[3].size());
  }
  for (int d = 1; d < 4; ++d) {
    for (const auto& [tag, phys] : t.entities[d]) {
      const Box& b = boxes[d].at(tag);
      const std::uint64_t np = phys != 0 ? 1 : 0;
      if (binary) {
        o.raw(std::int32_t{tag});
        for (double x : b) o.raw(x);
        o.raw(np);
        if (np) o.raw(std::int32_t{phys});
        o.raw(std::uint64_t{0});  // no bounding entities
      } else {
        o.text("{} {} {} {} {} {} {} {}", tag, b[0], b[1], b[2], b[3], b[4], b[5], np);
        if (np) o.text(" {}", phys);
        o.text(" 0\n");
      }
    }
  }
  if (binary) o.text("\n");
  o.text("$EndEntities\n");

  // $Nodes: one block, on an entity of the highest dimension present.
  const std::uint64_t n = m.num_points();
  int node_dim = 0, node_entity = 1;
  for (int d = 3; d >= 0; --d)
    if (!t.entities[d].empty()) {
      node_dim = d;
      node_entity = t.entities[d].begin()->first;
      break;
    }
  o.text("$Nodes\n");
  const std::uint64_t blocks = n > 0 ? 1 : 0;
  const auto [lo, hi] = tag_range(ft.node, n);
  if (binary) {
    for (std::uint64_t v : {blocks, n, lo, hi}) o.raw(v);
    if (n > 0) {
      o.raw(std::int32_t{node_dim});
      o.raw(std::int32_t{node_entity});
      o.raw(std::int32_t{0});
      o.raw(n);
      for (std::uint64_t i = 0; i < n; ++i) o.raw(ft.node_tag(i));
      for (const auto& p : m.points)
        for (double x : p) o.raw(x);
    }
    o.text("\n");
  } else {
    o.text("{} {} {} {}\n", blocks, n, lo, hi);
    if (n > 0) {
      o.text("{} {} 0 {}\n", node_dim, node_entity, n);
      for (std::uint64_t i = 0; i < n; ++i) o.text("{}\n", ft.node_tag(i));
      for (const auto& p : m.points) o.text("{} {} {}\n", p[0], p[1], p[2]);
    }
  }
  o.text("$EndNodes\n");

  // $Elements: runs of consecutive cells with the same type and entity.
  const std::uint64_t ncells = m.num_cells();
  std::vector<std::pair<std::size_t, std::size_t>> runs;  // [begin, end)
  for (std::size_t c = 0; c < ncells; ++c) {
    if (!runs.empty() && m.cell_types[c] == m.cell_types[c - 1] && t.entity[c] == t.entity[c - 1]) runs.back().second = c + 1;
    else runs.emplace_back(c, c + 1);
  }
  o.text("$Elements\n");
  const auto [elo, ehi] = tag_range(ft.cell, ncells);
  if (binary) {
    for (std::uint64_t v : {static_cast<std::uint64_t>(runs.size()), ncells, elo, ehi}) o.raw(v);
  } else {
    o.text("{} {} {} {}\n", runs.size(), ncells, elo, ehi);
  }
  for (const auto& [b, e] : runs) {
    const CellType type = m.cell_types[b];
    if (binary) {
      o.raw(std::int32_t{dimension(type)});
      o.raw(std::int32_t{t.entity[b]});
      o.raw(std::int32_t{gmsh_type_id(type)});
      o.raw(static_cast<std::uint64_t>(e - b));
      for (std::size_t c = b; c < e; ++c) {
        o.raw(ft.cell_tag(c));
        for (index_t v : m.cell(c)) o.raw(ft.node_tag(v));
      }
    } else {
      o.text("{} {} {} {}\n", dimension(type), t.entity[b], gmsh_type_id(type), e - b);
      for (std::size_t c = b; c < e; ++c) {
        o.text("{}", ft.cell_tag(c));
        for (index_t v : m.cell(c)) o.text(" {}", ft.node_tag(v));
        o.text("\n");
      }
    }
  }
  if (binary) o.text("\n");
  o.text("$EndElements\n");
  write_all_data(o, m, binary, ft);
}

void write_v22(Out& o, const MeshArrays& m, bool binary) {
  if (m.num_points() > static_cast<std::size_t>(INT_MAX) || m.num_cells() > static_cast<std::size_t>(INT_MAX))
    throw InputError("MSH 2.2 stores node and element tags as 32-bit ints: mesh too large (write 4.1)");
  const Tagging t = assign_tags(m);
  const FileTags ft = file_tags(m, static_cast<std::uint64_t>(INT_MAX));
  // 2.2 keeps a tag pair per element: the elementary tag is "gmsh:geometrical" as it is.
  std::vector<int> elementary = t.entity;
  if (const auto* geo = find_data(m, "gmsh:geometrical"))
    for (std::size_t c = 0; c < m.num_cells(); ++c) elementary[c] = checked_tag((*geo)[c], "gmsh:geometrical", c);
  write_format(o, "2.2", binary);
  write_physical_names(o, m);
  o.text("$Nodes\n{}\n", m.num_points());
  for (std::size_t i = 0; i < m.num_points(); ++i) {
    const auto& p = m.points[i];
    if (binary) {
      o.raw(static_cast<std::int32_t>(ft.node_tag(i)));
      for (double x : p) o.raw(x);
    } else {
      o.text("{} {} {} {}\n", ft.node_tag(i), p[0], p[1], p[2]);
    }
  }
  if (binary) o.text("\n");
  o.text("$EndNodes\n$Elements\n{}\n", m.num_cells());
  for (std::size_t b = 0; b < m.num_cells();) {
    const CellType type = m.cell_types[b];
    std::size_t e = b + 1;
    while (e < m.num_cells() && m.cell_types[e] == type) ++e;
    if (binary) {
      o.raw(std::int32_t{gmsh_type_id(type)});
      o.raw(static_cast<std::int32_t>(e - b));
      o.raw(std::int32_t{2});
    }
    for (std::size_t c = b; c < e; ++c) {
      if (binary) {
        o.raw(static_cast<std::int32_t>(ft.cell_tag(c)));
        o.raw(std::int32_t{t.physical[c]});
        o.raw(std::int32_t{elementary[c]});
        for (index_t v : m.cell(c)) o.raw(static_cast<std::int32_t>(ft.node_tag(v)));
      } else {
        o.text("{} {} 2 {} {}", ft.cell_tag(c), gmsh_type_id(type), t.physical[c], elementary[c]);
        for (index_t v : m.cell(c)) o.text(" {}", ft.node_tag(v));
        o.text("\n");
      }
    }
    b = e;
  }
  if (binary) o.text("\n");
  o.text("$EndElements\n");
  write_all_data(o, m, binary, ft);
}

}  // namespace

void format_msh(std::ostream& out, const MeshArrays& mesh, const std::string& version, bool binary) {
  Out o(out);
  if (version == "4.1" || version == "4") write_v41(o, mesh, binary);
  else if (version == "2.2" || version == "2") write_v22(o, mesh, binary);
  else throw UsageError(fmt::format("MSH version '{}' cannot be written (choose 4.1 or 2.2)", version));
  o.flush();
}

}  // namespace nhmd::io
