// Exodus II (.e, .exo): read and written through Debian's libexodusii 6.02 (on netCDF).
//
// What is kept, both ways (the README's format table says the same):
// - element blocks of the seven linear types (HEX/HEX8, TETRA/TET4, WEDGE/WEDGE6,
//   PYRAMID/PYRAMID5, QUAD/QUAD4/SHELL/SHELL4, TRI/TRI3/TRIANGLE/TRISHELL/SHELL3,
//   BAR/BAR2/TRUSS/BEAM), cells in block order, the block id as cell data "exodus:block";
//   Exodus's node orders are nhmd's (Gmsh's) for every linear type (pinned by
//   tests/io/exodus_test.cpp against the side tables of the Exodus element-types document);
// - side sets as integer cell data "exodus:side_set:<id>": per cell, a bit mask of the
//   Exodus side numbers in the set (bit s-1 for side s); node sets as point data
//   "exodus:node_set:<id>" (1 for a member, 0 otherwise); distribution factors are dropped;
// - nodal and element variables of the LAST time step as point and cell data (an element
//   variable whose every value is an integer is read as integer cell data, so "origin" and
//   tags come back as they went); element variables absent from a block (truth table) read as
//   NaN. Global variables, attributes, names, id maps, QA and info records are not kept.
// Writing: one block per (block id, type, origin class); the block id is "exodus:block", else
// "gmsh:physical", else 1, and a group that finds its id taken gets a new one above the
// largest (write_exodus_to says how). The element order is the block order, blocks in the order
// of their first cell (so an insertion's output keeps the tool's cells first); integer cell
// data other than the block and side sets, and every cell and point field, become variables of
// one time step at time 0 (a k-component field: name_0..name_k-1).
// num_dim is 2 when every node has z == 0 and no cell is 3D, else 3. The file is written to a
// temporary name beside `path` and renamed, so a failed write leaves nothing.
#include <exodusII.h>
#include <fmt/format.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <string>
#include <vector>

#include "io/file_util.hpp"
#include "io/mesh_io.hpp"
#include "mesh/error.hpp"

namespace nhmd::io {
namespace {

constexpr const char* kBlock = "exodus:block";
constexpr const char* kSideSet = "exodus:side_set:";
constexpr const char* kNodeSet = "exodus:node_set:";
// Far above any mesh nhmd holds, far below what would overflow the sizes computed from it.
constexpr std::int64_t kMaxCount = std::int64_t(1) << 40;

struct ExoFile {
  int id = -1;
  ~ExoFile() {
    if (id >= 0) ex_close(id);
  }
};

bool starts_with(const std::string& s, const char* p) { return s.rfind(p, 0) == 0; }

struct ExoType {
  CellType type;
  int sides;  // Exodus side numbers 1..sides (shells and 3D triangles: faces and edges)
};

// The Exodus element name (case-insensitive, an optional node-count suffix) -> nhmd's type.
// num_dim decides the side count of triangles and quads (2D: edges; 3D: shells).
bool exodus_type(std::string name, std::int64_t npe, int num_dim, ExoType& out, std::string& why) {
  for (char& ch : name) ch = static_cast<char>(std::toupper(static_cast<unsigned char>(ch)));
  std::size_t k = name.size();
  while (k > 0 && std::isdigit(static_cast<unsigned char>(name[k - 1]))) --k;
  const std::string base = name.substr(0, k);
  struct Row {
    const char* base;
    CellType type;
    int sides2, sides3;
  };
  static const Row rows[] = {
      {"HEX", CellType::hexahedron, 6, 6},        {"HEXAHEDRON", CellType::hexahedron, 6, 6},
      {"TETRA", CellType::tetrahedron, 4, 4},     {"TET", CellType::tetrahedron, 4, 4},
      {"WEDGE", CellType::prism, 5, 5},           {"PYRAMID", CellType::pyramid, 5, 5},
      {"QUAD", CellType::quadrilateral, 4, 6},    {"SHELL", CellType::quadrilateral, 6, 6},
      {"TRI", CellType::triangle, 3, 5},          {"TRIANGLE", CellType::triangle, 3, 5},
      {"TRISHELL", CellType::triangle, 5, 5},     {"BAR", CellType::line, 2, 2},
      {"TRUSS", CellType::line, 2, 2},            {"BEAM", CellType::line, 2, 2},
  };
  for (const Row& r : rows) {
    if (base != r.base) continue;
    if (k < name.size() && name.size() - k <= 3 && std::stoll(name.substr(k)) != npe) {
      why = fmt::format("element type '{}' names {} nodes, the block has {} per element", name, name.substr(k), npe);
      return false;
    }
    // SHELL3 is a triangular shell.
    const CellType t = (base == "SHELL" && npe == 3) ? CellType::triangle : r.type;
    const int want = num_nodes(t);
    if (npe != want) {
      why = npe > want ? fmt::format("'{}' has {} nodes per element: a higher-order cell (nhmd holds the seven linear "
                                     "types; a {} has {} nodes)",
                                     name, npe, nhmd::name(t), want)
                       : fmt::format("'{}' has {} nodes per element, a {} has {}", name, npe, nhmd::name(t), want);
      return false;
    }
    out = {t, base == "SHELL" && npe == 3 ? 5 : (num_dim == 2 ? r.sides2 : r.sides3)};
    return true;
  }
  why = fmt::format("element type '{}' is not one nhmd reads (linear HEX, TETRA, WEDGE, PYRAMID, QUAD/SHELL, "
                    "TRI/TRISHELL, BAR/TRUSS/BEAM)",
                    name);
  return false;
}

// Every netCDF read is checked; a failure names the file and what was being read.
void check(int rc, const std::string& path, const std::string& what) {
  if (rc < 0) throw InputError(fmt::format("{}: cannot read {} (Exodus error {})", path, what, rc));
}

// A declared count whose data cannot fit in the file is refused before anything is allocated:
// on a classic netCDF file at the entries' size, on a netCDF-4 (HDF5, maybe compressed) file at
// one byte per entry.
void check_count(const std::string& path, std::int64_t count, std::int64_t bytes_each, std::uintmax_t file_size,
                 bool classic, const std::string& what) {
  if (count < 0 || count > kMaxCount)
    throw InputError(fmt::format("{}: {} declares {} entries (out of range)", path, what, count));
  // netCDF-4 (HDF5) may compress: there a declared entry must still take at least one byte.
  const std::uintmax_t need =
      static_cast<std::uintmax_t>(count) * static_cast<std::uintmax_t>(classic ? bytes_each : 1);
  if (need > file_size)
    throw InputError(
        fmt::format("{}: {} declares {} entries, more than the file's {} bytes can hold (file truncated?)", path,
                    what, count, file_size));
}

std::string var_name(const std::vector<char>& buf) { return std::string(buf.data()); }

std::vector<std::string> variable_names(int exo, ex_entity_type type, int n, const std::string& path) {
  std::vector<std::vector<char>> bufs(static_cast<std::size_t>(n), std::vector<char>(MAX_STR_LENGTH + 1, '\0'));
  std::vector<char*> ptrs;
  for (auto& b : bufs) ptrs.push_back(b.data());
  check(ex_get_variable_names(exo, type, n, ptrs.data()), path, "the variable names");
  std::vector<std::string> out;
  for (int k = 0; k < n; ++k) {
    std::string s = var_name(bufs[static_cast<std::size_t>(k)]);
    while (!s.empty() && s.back() == ' ') s.pop_back();
    if (s.empty()) s = fmt::format("variable_{}", k + 1);
    out.push_back(s);
  }
  return out;
}

// A nodal variable of the last step. Exodus 6.02 looks for the one-variable-per-array layout
// (vals_nod_var<k>) only in files marked as "large model" (file_size = 1) and otherwise for the
// combined vals_nod_var, returning a warning and no values when it is absent; meshio 5.0 writes
// vals_nod_var<k> without the mark. So where the library finds nothing, the array is read
// through netCDF by its layout's name (the Exodus id is the netCDF id).
void read_nodal(int exo, int step, int k, std::size_t n, std::vector<double>& out, const std::string& path,
                const std::string& name) {
  if (ex_get_var(exo, step, EX_NODAL, k, 1, static_cast<std::int64_t>(n), out.data()) == 0) return;
  int varid = -1;
  const std::string var = fmt::format("vals_nod_var{}", k);
  if (nc_inq_varid(exo, var.c_str(), &varid) != NC_NOERR)
    throw InputError(fmt::format("{}: nodal variable '{}' has no values (neither vals_nod_var nor {})", path, name, var));
  int ndims = 0;
  if (nc_inq_varndims(exo, varid, &ndims) != NC_NOERR || ndims != 2)
    throw InputError(fmt::format("{}: nodal variable '{}': {} is not a (time_step, node) array", path, name, var));
  int dims[2] = {0, 0};
  std::size_t len = 0;
  if (nc_inq_vardimid(exo, varid, dims) != NC_NOERR || nc_inq_dimlen(exo, dims[1], &len) != NC_NOERR || len != n)
    throw InputError(fmt::format("{}: nodal variable '{}': {} does not hold one value per node", path, name, var));
  const std::size_t start[2] = {static_cast<std::size_t>(step - 1), 0}, count[2] = {1, n};
  if (nc_get_vara_double(exo, varid, start, count, out.data()) != NC_NOERR)
    throw InputError(fmt::format("{}: cannot read nodal variable '{}' ({})", path, name, var));
}

bool all_integral(const std::vector<double>& v) {
  for (double x : v)
    if (!std::isfinite(x) || x != std::floor(x) || std::fabs(x) > 9.0e15) return false;
  return true;
}

}  // namespace

MeshArrays read_exodus(const std::string& path) {
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  if (ec) throw InputError(fmt::format("{}: cannot open ({})", path, ec.message()));
  bool classic = false;
  {
    std::ifstream f(path, std::ios::binary);
    char magic[4] = {0, 0, 0, 0};
    f.read(magic, 4);
    classic = magic[0] == 'C' && magic[1] == 'D' && magic[2] == 'F';
    const bool hdf5 = magic[0] == '\x89' && magic[1] == 'H' && magic[2] == 'D' && magic[3] == 'F';
    if (!classic && !hdf5)
      throw InputError(fmt::format("{}: not an Exodus II file (no netCDF or HDF5 signature at byte 0)", path));
  }
  ex_opts(EX_DEFAULT);  // no messages on stderr, never abort: every return code is checked here
  int cpu_ws = sizeof(double), io_ws = 0;
  float version = 0;
  ExoFile exo;
  exo.id = ex_open(path.c_str(), EX_READ, &cpu_ws, &io_ws, &version);
  if (exo.id < 0) throw InputError(fmt::format("{}: not an Exodus II file (the Exodus library cannot open it)", path));
  ex_set_int64_status(exo.id, EX_ALL_INT64_API);
  ex_init_params p{};
  check(ex_get_init_ext(exo.id, &p), path, "the header (ex_get_init)");
  const int word = io_ws == 4 ? 4 : 8;
  if (p.num_dim < 1 || p.num_dim > 3) throw InputError(fmt::format("{}: num_dim is {} (1, 2 or 3)", path, p.num_dim));
  check_count(path, p.num_nodes, static_cast<std::int64_t>(word) * p.num_dim, file_size, classic, "num_nodes");
  check_count(path, p.num_elem, 4, file_size, classic, "num_elem");
  check_count(path, p.num_elem_blk, 1, file_size, classic, "num_el_blk");
  check_count(path, p.num_node_sets, 1, file_size, classic, "num_node_sets");
  check_count(path, p.num_side_sets, 1, file_size, classic, "num_side_sets");
  if (p.num_nodes > std::int64_t(std::numeric_limits<index_t>::max()))
    throw InputError(fmt::format("{}: {} nodes are more than nhmd's {}-bit indices hold", path, p.num_nodes,
                                 8 * sizeof(index_t)));

  MeshArrays m;
  const auto nn = static_cast<std::size_t>(p.num_nodes);
  {
    std::vector<double> x(nn, 0.0), y(nn, 0.0), z(nn, 0.0);
    if (nn > 0)
      check(ex_get_coord(exo.id, x.data(), p.num_dim >= 2 ? y.data() : nullptr, p.num_dim >= 3 ? z.data() : nullptr),
            path, "the coordinates");
    m.points.resize(nn);
    for (std::size_t i = 0; i < nn; ++i) {
      m.points[i] = {x[i], y[i], z[i]};
      if (!std::isfinite(x[i]) || !std::isfinite(y[i]) || !std::isfinite(z[i]))
        throw InputError(fmt::format("{}: node {} has a coordinate that is not a finite number", path, i + 1));
    }
  }

  // Element blocks, in file order.
  struct Block {
    std::int64_t id, count;
    ExoType t;
  };
  std::vector<Block> blocks;
  std::vector<std::int64_t> block_ids(static_cast<std::size_t>(p.num_elem_blk));
  if (!block_ids.empty()) check(ex_get_ids(exo.id, EX_ELEM_BLOCK, block_ids.data()), path, "the element block ids");
  std::vector<std::int64_t>& block_of = m.cell_data[kBlock];
  std::int64_t total = 0;
  for (std::int64_t bid : block_ids) {
    char name[MAX_STR_LENGTH + 1] = {0};
    std::int64_t n = 0, npe = 0, ned = 0, nfa = 0, nat = 0;
    check(ex_get_block(exo.id, EX_ELEM_BLOCK, bid, name, &n, &npe, &ned, &nfa, &nat), path,
          fmt::format("element block {}", bid));
    check_count(path, n, 4, file_size, classic, fmt::format("element block {}'s num_el_in_blk", bid));
    if (n == 0) {
      blocks.push_back({bid, 0, {CellType::line, 0}});
      continue;
    }
    ExoType t{};
    std::string why;
    if (!exodus_type(name, npe, p.num_dim, t, why))
      throw InputError(fmt::format("{}: element block {}: {}", path, bid, why));
    total += n;
    if (total > p.num_elem)
      throw InputError(fmt::format("{}: element block {} brings the element count to {}, above num_elem {}", path,
                                   bid, total, p.num_elem));
    std::vector<std::int64_t> conn(static_cast<std::size_t>(n * npe));
    check(ex_get_conn(exo.id, EX_ELEM_BLOCK, bid, conn.data(), nullptr, nullptr), path,
          fmt::format("element block {}'s connectivity", bid));
    std::vector<index_t> nodes(static_cast<std::size_t>(npe));
    for (std::int64_t e = 0; e < n; ++e) {
      for (std::int64_t k = 0; k < npe; ++k) {
        const std::int64_t v = conn[static_cast<std::size_t>(e * npe + k)];
        if (v < 1 || v > p.num_nodes)
          throw InputError(fmt::format("{}: element block {}, element {} (global element {}): node {} is out of "
                                       "range 1..{}",
                                       path, bid, e + 1, total - n + e + 1, v, p.num_nodes));
        nodes[static_cast<std::size_t>(k)] = static_cast<index_t>(v - 1);
      }
      m.add_cell(t.type, nodes);
      block_of.push_back(bid);
    }
    blocks.push_back({bid, n, t});
  }
  if (total != p.num_elem)
    throw InputError(fmt::format("{}: the element blocks hold {} elements, num_elem says {}", path, total, p.num_elem));

  // Node sets -> point data, side sets -> cell data (bit masks of side numbers).
  auto read_sets = [&](ex_entity_type type, std::int64_t count, const char* what) {
    std::vector<std::int64_t> ids(static_cast<std::size_t>(count));
    if (ids.empty()) return;
    check(ex_get_ids(exo.id, type, ids.data()), path, fmt::format("the {} ids", what));
    for (std::int64_t sid : ids) {
      std::int64_t n = 0, ndf = 0;
      check(ex_get_set_param(exo.id, type, sid, &n, &ndf), path, fmt::format("{} {}", what, sid));
      check_count(path, n, 4, file_size, classic, fmt::format("{} {}'s size", what, sid));
      std::vector<std::int64_t> entries(static_cast<std::size_t>(n)), extra(static_cast<std::size_t>(n));
      if (n > 0)
        check(ex_get_set(exo.id, type, sid, entries.data(), type == EX_SIDE_SET ? extra.data() : nullptr), path,
              fmt::format("{} {}'s entries", what, sid));
      if (type == EX_NODE_SET) {
        DataArray a;
        a.values.assign(nn, 0.0);
        for (std::int64_t v : entries) {
          if (v < 1 || v > p.num_nodes)
            throw InputError(fmt::format("{}: node set {}: node {} is out of range 1..{}", path, sid, v, p.num_nodes));
          a.values[static_cast<std::size_t>(v - 1)] = 1.0;
        }
        m.point_data[fmt::format("{}{}", kNodeSet, sid)] = std::move(a);
      } else {
        std::vector<std::int64_t> mask(m.num_cells(), 0);
        for (std::size_t i = 0; i < entries.size(); ++i) {
          const std::int64_t e = entries[i], s = extra[i];
          if (e < 1 || e > p.num_elem)
            throw InputError(
                fmt::format("{}: side set {}: element {} is out of range 1..{}", path, sid, e, p.num_elem));
          // The element's block decides how many sides it has.
          std::int64_t before = 0;
          int sides = 0;
          for (const Block& b : blocks) {
            if (e <= before + b.count) {
              sides = b.t.sides;
              break;
            }
            before += b.count;
          }
          if (s < 1 || s > sides)
            throw InputError(fmt::format("{}: side set {}: element {} has sides 1..{}, not {}", path, sid, e, sides, s));
          mask[static_cast<std::size_t>(e - 1)] |= std::int64_t(1) << (s - 1);
        }
        m.cell_data[fmt::format("{}{}", kSideSet, sid)] = std::move(mask);
      }
    }
  };
  read_sets(EX_NODE_SET, p.num_node_sets, "node set");
  read_sets(EX_SIDE_SET, p.num_side_sets, "side set");

  // The file's numbering (messages name entities by it, mesh/file_ids.hpp): the element and node
  // number maps where the file has them, else Exodus's 1-based numbers (elements in block order).
  {
    std::vector<std::int64_t> emap(m.num_cells()), nmap(nn);
    m.file_ids.format = "Exodus II";
    const bool have_e = !emap.empty() && ex_get_id_map(exo.id, EX_ELEM_MAP, emap.data()) == 0;
    const bool have_n = !nmap.empty() && ex_get_id_map(exo.id, EX_NODE_MAP, nmap.data()) == 0;
    m.file_ids.cells = have_e ? Numbering::from_ids("element", std::move(emap))
                              : Numbering::offset("element", 1, m.num_cells());
    m.file_ids.nodes = have_n ? Numbering::from_ids("node", std::move(nmap)) : Numbering::offset("node", 1, nn);
    m.file_ids.cells_are = "Exodus element numbers (the element number map; 1-based in block order without one)";
    m.file_ids.nodes_are = "Exodus node numbers (the node number map; 1-based without one)";
  }

  // Variables of the last time step.
  const std::int64_t steps = ex_inquire_int(exo.id, EX_INQ_TIME);
  if (steps > 0) {
    int nv = 0;
    check(ex_get_variable_param(exo.id, EX_NODAL, &nv), path, "the number of nodal variables");
    if (nv > 0) {
      const auto names = variable_names(exo.id, EX_NODAL, nv, path);
      for (int k = 0; k < nv; ++k) {
        DataArray a;
        a.values.assign(nn, 0.0);
        if (nn > 0) read_nodal(exo.id, static_cast<int>(steps), k + 1, nn, a.values, path, names[static_cast<std::size_t>(k)]);
        m.point_data[names[static_cast<std::size_t>(k)]] = std::move(a);
      }
    }
    int ne = 0;
    check(ex_get_variable_param(exo.id, EX_ELEM_BLOCK, &ne), path, "the number of element variables");
    if (ne > 0 && !blocks.empty()) {
      const auto names = variable_names(exo.id, EX_ELEM_BLOCK, ne, path);
      std::vector<int> truth(blocks.size() * static_cast<std::size_t>(ne), 1);
      if (ex_get_truth_table(exo.id, EX_ELEM_BLOCK, static_cast<int>(blocks.size()), ne, truth.data()) < 0)
        std::fill(truth.begin(), truth.end(), 1);
      for (int k = 0; k < ne; ++k) {
        std::vector<double> vals;
        vals.reserve(m.num_cells());
        for (std::size_t b = 0; b < blocks.size(); ++b) {
          const std::size_t at = vals.size();
          vals.resize(at + static_cast<std::size_t>(blocks[b].count), std::numeric_limits<double>::quiet_NaN());
          if (blocks[b].count > 0 && truth[b * static_cast<std::size_t>(ne) + static_cast<std::size_t>(k)])
            check(ex_get_var(exo.id, static_cast<int>(steps), EX_ELEM_BLOCK, k + 1, blocks[b].id, blocks[b].count,
                             vals.data() + at),
                  path, fmt::format("element variable '{}' on block {}", names[static_cast<std::size_t>(k)], blocks[b].id));
        }
        const std::string& name = names[static_cast<std::size_t>(k)];
        if (all_integral(vals)) {
          std::vector<std::int64_t> iv(vals.size());
          for (std::size_t i = 0; i < vals.size(); ++i) iv[i] = static_cast<std::int64_t>(vals[i]);
          m.cell_data[name] = std::move(iv);
        } else {
          m.cell_fields[name] = DataArray{1, std::move(vals)};
        }
      }
    }
  }
  return m;
}

namespace {

const char* exodus_name(CellType t, int num_dim) {
  switch (t) {
    case CellType::hexahedron: return "HEX8";
    // The plain names: meshio 5.0 knows WEDGE, PYRAMID and TETRA but not WEDGE6, PYRAMID5 or
    // (as a tetra) TETRA4; Exodus takes the node count from the block either way.
    case CellType::prism: return "WEDGE";
    case CellType::pyramid: return "PYRAMID";
    case CellType::tetrahedron: return "TETRA";
    case CellType::quadrilateral: return num_dim == 2 ? "QUAD4" : "SHELL4";
    case CellType::triangle: return "TRI3";
    case CellType::line: return "BAR2";
  }
  return "?";
}

void put(int rc, const std::string& path, const std::string& what) {
  if (rc < 0) throw InputError(fmt::format("{}: cannot write {} (Exodus error {})", path, what, rc));
}

void write_exodus_to(const std::string& tmp, const std::string& path, const MeshArrays& m) {
  // Blocks: the cells grouped by (block id, type, source), the cells of one block in their order. The block id is "exodus:block" where that array exists, else
  // "gmsh:physical", else 1; the source is the insertion's origin (target, tool or filler; one
  // class where there is no "origin"). The first group under an id keeps it; every other group
  // (another type, or tool and filler cells that inherited the target's array with 0) gets a new
  // id above the largest.
  auto array = [&](const char* name) -> const std::vector<std::int64_t>* {
    auto it = m.cell_data.find(name);
    return it == m.cell_data.end() ? nullptr : &it->second;
  };
  const std::vector<std::int64_t>* ids = array(kBlock);
  if (!ids) ids = array("gmsh:physical");
  const std::vector<std::int64_t>* origin = array("origin");
  struct Key {
    std::int64_t id;
    int type;
    std::int64_t source;
    auto operator<=>(const Key&) const = default;
  };
  std::map<Key, std::vector<std::size_t>> groups;
  for (std::size_t c = 0; c < m.num_cells(); ++c) {
    const std::int64_t o = origin ? (*origin)[c] : 0;
    groups[{ids ? (*ids)[c] : 1, static_cast<int>(m.cell_types[c]), o == 1 ? 0 : o}].push_back(c);
  }
  std::int64_t max_id = 0;
  for (const auto& [key, cells] : groups) max_id = std::max(max_id, key.id);
  // Ids are given in (id, type, source) order, so the target's own block keeps its id; the
  // blocks are written in the order of their first cell, so a mesh whose groups are contiguous
  // (an insertion's output: the tool's cells first) keeps its cell order in the file.
  std::vector<std::pair<std::pair<std::int64_t, int>, std::vector<std::size_t>>> blocks;  // ((id, type), cells)
  std::map<std::int64_t, bool> taken;
  for (auto& [key, cells] : groups) {
    std::int64_t id = key.id;
    if (taken[id]) id = ++max_id;
    taken[id] = true;
    blocks.push_back({{id, key.type}, std::move(cells)});
  }
  std::sort(blocks.begin(), blocks.end(),
            [](const auto& a, const auto& b) { return a.second.front() < b.second.front(); });
  bool flat = true;
  for (const auto& pt : m.points) flat = flat && pt[2] == 0.0;
  const int num_dim = (flat && m.dimension() <= 2) ? 2 : 3;

  std::vector<std::string> side_sets, node_sets, elem_vars, nodal_vars;
  for (const auto& [name, v] : m.cell_data)
    if (starts_with(name, kSideSet)) side_sets.push_back(name);
  for (const auto& [name, a] : m.point_data)
    if (starts_with(name, kNodeSet) && a.components == 1) node_sets.push_back(name);
  auto set_id = [&](const std::string& name, const char* prefix) {
    std::int64_t v = 0;
    std::string error;
    if (!parse_integer(std::string_view(name).substr(std::char_traits<char>::length(prefix)), v, error) || v < 0)
      throw UsageError(fmt::format("{}: array '{}' names no set id (an integer >= 0)", path, name));
    return v;
  };

  ex_opts(EX_DEFAULT);
  int cpu_ws = sizeof(double), io_ws = sizeof(double);
  ExoFile exo;
  exo.id = ex_create(tmp.c_str(), EX_CLOBBER | EX_ALL_INT64_API, &cpu_ws, &io_ws);
  if (exo.id < 0) throw InputError(fmt::format("{}: cannot create the file (Exodus error {})", path, exo.id));
  char title[MAX_LINE_LENGTH + 1] = "nhmd";  // copied as MAX_LINE_LENGTH + 1 bytes
  put(ex_put_init(exo.id, title, num_dim, static_cast<std::int64_t>(m.num_points()),
                  static_cast<std::int64_t>(m.num_cells()), static_cast<std::int64_t>(blocks.size()),
                  static_cast<std::int64_t>(node_sets.size()), static_cast<std::int64_t>(side_sets.size())),
      path, "the header");
  {
    std::vector<double> x, y, z;
    for (const auto& pt : m.points) {
      x.push_back(pt[0]);
      y.push_back(pt[1]);
      z.push_back(pt[2]);
    }
    if (!x.empty()) put(ex_put_coord(exo.id, x.data(), y.data(), num_dim == 3 ? z.data() : nullptr), path, "coordinates");
    // Zeroed buffers of MAX_STR_LENGTH + 1: the library copies that many bytes from each.
    char xn[MAX_STR_LENGTH + 1] = "X", yn[MAX_STR_LENGTH + 1] = "Y", zn[MAX_STR_LENGTH + 1] = "Z";
    char* names[] = {xn, yn, zn};
    put(ex_put_coord_names(exo.id, names), path, "coordinate names");
  }
  std::vector<std::int64_t> element_of(m.num_cells());  // 1-based Exodus element of each cell
  std::int64_t next = 1;
  for (const auto& [key, cells] : blocks) {
    const auto t = static_cast<CellType>(key.second);
    const int npe = num_nodes(t);
    put(ex_put_block(exo.id, EX_ELEM_BLOCK, key.first, exodus_name(t, num_dim),
                     static_cast<std::int64_t>(cells.size()), npe, 0, 0, 0),
        path, fmt::format("block {}", key.first));
    std::vector<std::int64_t> conn;
    conn.reserve(cells.size() * static_cast<std::size_t>(npe));
    for (std::size_t c : cells) {
      for (index_t v : m.cell(c)) conn.push_back(static_cast<std::int64_t>(v) + 1);
      element_of[c] = next++;
    }
    put(ex_put_conn(exo.id, EX_ELEM_BLOCK, key.first, conn.data(), nullptr, nullptr), path,
        fmt::format("block {}'s connectivity", key.first));
  }
  for (const std::string& name : node_sets) {
    const std::int64_t sid = set_id(name, kNodeSet);
    std::vector<std::int64_t> nodes;
    const DataArray& a = m.point_data.at(name);
    for (std::size_t i = 0; i < a.values.size(); ++i)
      if (a.values[i] != 0.0) nodes.push_back(static_cast<std::int64_t>(i) + 1);
    put(ex_put_set_param(exo.id, EX_NODE_SET, sid, static_cast<std::int64_t>(nodes.size()), 0), path,
        fmt::format("node set {}", sid));
    if (!nodes.empty()) put(ex_put_set(exo.id, EX_NODE_SET, sid, nodes.data(), nullptr), path, fmt::format("node set {}", sid));
  }
  for (const std::string& name : side_sets) {
    const std::int64_t sid = set_id(name, kSideSet);
    std::vector<std::pair<std::int64_t, std::int64_t>> entries;  // (element, side), element order
    const auto& mask = m.cell_data.at(name);
    for (std::size_t c = 0; c < m.num_cells(); ++c)
      for (int s = 0; s < 63; ++s)
        if ((mask[c] >> s) & 1) entries.push_back({element_of[c], s + 1});
    std::sort(entries.begin(), entries.end());
    std::vector<std::int64_t> elems, sides;
    for (const auto& [e, s] : entries) {
      elems.push_back(e);
      sides.push_back(s);
    }
    put(ex_put_set_param(exo.id, EX_SIDE_SET, sid, static_cast<std::int64_t>(elems.size()), 0), path,
        fmt::format("side set {}", sid));
    if (!elems.empty()) put(ex_put_set(exo.id, EX_SIDE_SET, sid, elems.data(), sides.data()), path, fmt::format("side set {}", sid));
  }

  // Variables: one time step.
  std::vector<std::pair<std::string, std::vector<double>>> nodal, elem;  // per cell, input order
  for (const auto& [name, a] : m.point_data) {
    if (starts_with(name, kNodeSet) && a.components == 1) continue;
    for (int k = 0; k < a.components; ++k) {
      std::vector<double> v(m.num_points());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = a.values[i * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(k)];
      nodal.push_back({a.components == 1 ? name : fmt::format("{}_{}", name, k), std::move(v)});
    }
  }
  for (const auto& [name, v] : m.cell_data) {
    if (name == kBlock || starts_with(name, kSideSet)) continue;
    elem.push_back({name, std::vector<double>(v.begin(), v.end())});
  }
  for (const auto& [name, a] : m.cell_fields)
    for (int k = 0; k < a.components; ++k) {
      std::vector<double> v(m.num_cells());
      for (std::size_t i = 0; i < v.size(); ++i) v[i] = a.values[i * static_cast<std::size_t>(a.components) + static_cast<std::size_t>(k)];
      elem.push_back({a.components == 1 ? name : fmt::format("{}_{}", name, k), std::move(v)});
    }
  for (const auto* list : {&nodal, &elem})
    for (const auto& [name, v] : *list)
      if (name.size() > static_cast<std::size_t>(MAX_STR_LENGTH))
        throw UsageError(fmt::format("{}: array name '{}' is longer than Exodus's {} characters", path, name,
                                     MAX_STR_LENGTH));
  if (!nodal.empty() || !elem.empty()) {
    const double time = 0.0;
    put(ex_put_time(exo.id, 1, &time), path, "the time step");
  }
  auto put_names = [&](ex_entity_type type, const std::vector<std::pair<std::string, std::vector<double>>>& vars) {
    if (vars.empty()) return;
    put(ex_put_variable_param(exo.id, type, static_cast<int>(vars.size())), path, "the variable count");
    // The library copies MAX_STR_LENGTH + 1 bytes from every name: each gets a zeroed buffer.
    std::vector<std::vector<char>> bufs;
    std::vector<char*> ptrs;
    for (const auto& [name, v] : vars) {
      bufs.emplace_back(MAX_STR_LENGTH + 1, '\0');
      std::copy(name.begin(), name.end(), bufs.back().begin());
    }
    for (auto& b : bufs) ptrs.push_back(b.data());
    put(ex_put_variable_names(exo.id, type, static_cast<int>(vars.size()), ptrs.data()), path, "the variable names");
    // The library writes each name up to its NUL and, in netCDF's no-fill mode, leaves the rest of
    // the row as whatever was on disk; meshio 5.0 decodes whole rows and fails on those bytes.
    // So the rows are written again, whole, through netCDF (the Exodus id is the netCDF id).
    const char* var = type == EX_NODAL ? "name_nod_var" : "name_elem_var";
    int varid = -1, dims[2] = {0, 0};
    std::size_t len = 0;
    if (nc_inq_varid(exo.id, var, &varid) == NC_NOERR && nc_inq_vardimid(exo.id, varid, dims) == NC_NOERR &&
        nc_inq_dimlen(exo.id, dims[1], &len) == NC_NOERR) {
      std::vector<char> rows(vars.size() * len, '\0');
      for (std::size_t k = 0; k < vars.size(); ++k)
        std::copy_n(bufs[k].begin(), std::min(len, bufs[k].size()), rows.begin() + static_cast<std::ptrdiff_t>(k * len));
      const std::size_t start[2] = {0, 0}, count[2] = {vars.size(), len};
      if (nc_put_vara_text(exo.id, varid, start, count, rows.data()) != NC_NOERR)
        throw InputError(fmt::format("{}: cannot write the variable names ({})", path, var));
    }
  };
  put_names(EX_NODAL, nodal);
  for (std::size_t k = 0; k < nodal.size(); ++k)
    if (m.num_points() > 0)
      put(ex_put_var(exo.id, 1, EX_NODAL, static_cast<int>(k) + 1, 1, static_cast<std::int64_t>(m.num_points()),
                     nodal[k].second.data()),
          path, fmt::format("nodal variable '{}'", nodal[k].first));
  put_names(EX_ELEM_BLOCK, elem);
  for (std::size_t k = 0; k < elem.size(); ++k)
    for (const auto& [key, cells] : blocks) {
      std::vector<double> v;
      v.reserve(cells.size());
      for (std::size_t c : cells) v.push_back(elem[k].second[c]);
      put(ex_put_var(exo.id, 1, EX_ELEM_BLOCK, static_cast<int>(k) + 1, key.first,
                     static_cast<std::int64_t>(v.size()), v.data()),
          path, fmt::format("element variable '{}' on block {}", elem[k].first, key.first));
    }
  const int rc = ex_close(exo.id);
  exo.id = -1;
  put(rc, path, "the end of the file (ex_close)");
}

}  // namespace

void write_exodus(const std::string& path, const MeshArrays& m) {
  write_path_atomically(path, [&](const std::string& tmp) { write_exodus_to(tmp, path, m); });
}

}  // namespace nhmd::io
