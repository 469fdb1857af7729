// What every reader target shares: the size cap, the "read, write back, read again, same mesh"
// property, and a check that stays on in release builds (a failed check prints what differs
// and aborts, which libFuzzer and the standalone driver report as a crash).
// A reader's documented errors (nhmd::InputError; nhmd::UsageError from a writer that refuses a
// mesh it cannot represent, see mesh_io.hpp) are normal outcomes; anything else escapes and is
// a finding.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <functional>
#include <numeric>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

#include "mesh/error.hpp"
#include "mesh/mesh_arrays.hpp"

namespace nhmd::fuzz {

/// Inputs larger than this are ignored (returned at once): the readers' cost is linear, and
/// small inputs keep the executions per second high.
inline constexpr std::size_t max_input_size = 64 * 1024;

[[noreturn]] inline void fail(const std::string& what) {
  std::fprintf(stderr, "nhmd fuzz check failed: %s\n", what.c_str());
  std::abort();
}

inline void check(bool ok, const std::string& what) {
  if (!ok) fail(what);
}

/// Cell indices in the order a writer keeps: file order, or grouped by type (stable) for a
/// format that writes one section per type (MEDIT).
inline std::vector<std::size_t> cell_order(const MeshArrays& m, bool grouped_by_type) {
  std::vector<std::size_t> order(m.num_cells());
  std::iota(order.begin(), order.end(), std::size_t{0});
  if (grouped_by_type)
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      return static_cast<int>(m.cell_types[a]) < static_cast<int>(m.cell_types[b]);
    });
  return order;
}

/// Same points bit for bit, same cells (types and nodes) in the writer's order.
inline void check_same_mesh(const MeshArrays& a, const MeshArrays& b, bool grouped_by_type, const char* how) {
  const std::string where = std::string("round trip through ") + how + ": ";
  check(a.num_points() == b.num_points(), where + "point count " + std::to_string(a.num_points()) + " -> " +
                                              std::to_string(b.num_points()));
  for (std::size_t p = 0; p < a.num_points(); ++p)
    check(std::memcmp(a.points[p].data(), b.points[p].data(), sizeof(double) * 3) == 0,
          where + "point " + std::to_string(p) + " differs");
  check(a.num_cells() == b.num_cells(), where + "cell count " + std::to_string(a.num_cells()) + " -> " +
                                            std::to_string(b.num_cells()));
  const auto oa = cell_order(a, grouped_by_type), ob = cell_order(b, grouped_by_type);
  for (std::size_t i = 0; i < oa.size(); ++i) {
    check(a.cell_types[oa[i]] == b.cell_types[ob[i]], where + "type of cell " + std::to_string(oa[i]) + " differs");
    const auto ca = a.cell(oa[i]), cb = b.cell(ob[i]);
    check(std::equal(ca.begin(), ca.end(), cb.begin(), cb.end()),
          where + "nodes of cell " + std::to_string(oa[i]) + " differ");
  }
}

using Parse = std::function<MeshArrays(std::string_view, const std::string&)>;
using Format = std::function<void(std::ostream&, const MeshArrays&)>;

/// Parses `data`; if that succeeds (an InputError is a normal outcome), validates it as
/// read_mesh does, then for each writer: writes, parses again (which must succeed) and checks
/// the same mesh.
struct Writer {
  const char* how;
  Format format;
  bool grouped_by_type = false;
};

inline void read_write_read(std::string_view data, const Parse& parse, const std::vector<Writer>& writers) {
  MeshArrays first;
  try {
    first = parse(data, "input");
    validate_arrays(first, "input");
  } catch (const InputError&) {
    return;
  }
  for (const Writer& w : writers) {
    std::ostringstream out;
    try {
      w.format(out, first);
    } catch (const UsageError&) {
      continue;  // a mesh this format cannot hold (documented refusal)
    }
    const std::string text = out.str();
    MeshArrays second;
    try {
      second = parse(text, std::string("written ") + w.how);
      validate_arrays(second, std::string("written ") + w.how);
    } catch (const InputError& e) {
      fail(std::string("nhmd cannot read what it wrote as ") + w.how + ": " + e.what());
    }
    check_same_mesh(first, second, w.grouped_by_type, w.how);
  }
}

}  // namespace nhmd::fuzz
