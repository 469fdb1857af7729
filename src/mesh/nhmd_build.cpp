// Construction of the NHMD arrays (Num_Elements, CI, CJ, CK, coordinates) from MeshArrays:
// a stable counting sort of the cells by type, then a stable counting sort of CI by node.
// Written for speed on large meshes (bench/links_bench.cpp):
// - validation is fused into the passes that read the input anyway (types and offsets while
//   counting the types, node ranges while counting the nodes, finiteness while copying the
//   coordinates); on any failure validate_arrays() runs and throws its exact message;
// - input already sorted by type (e.g. hex-only) needs no type sort: CI is the connectivity,
//   copied in the same pass that counts the nodes, and no input-order map is stored;
// - arrays are default-initialised (big_array.hpp), so no page is zero-filled and then
//   overwritten;
// - the node counting sort runs in two parts over the two halves of CI, on two threads for
//   large meshes: each part counts its half into its own histogram, one scan gives node v
//   the CJ range [start, end) with part 0's entries first ([start, start + count0)), and each
//   part then fills its sub-range from its last entry backwards. CJ is therefore exactly the
//   stable serial result, whatever the number of threads.
#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <system_error>
#include <exception>
#include <thread>

#include "mesh/error.hpp"
#include "mesh/nhmd.hpp"

namespace nhmd {

namespace {

// Below this many CI entries one part, one thread (a thread start costs more than the work).
constexpr std::size_t kTwoPartsMin = std::size_t(1) << 16;

// Runs f(0) .. f(parts - 1), part 1 on a second thread when two threads are available.
template <class F>
void run_parts(int parts, F&& f) {
  if (parts == 2 && std::thread::hardware_concurrency() >= 2) {
    std::exception_ptr failed_other;  // an exception of part 1 (e.g. bad_alloc) reaches the caller
    std::thread other;
    try {
      other = std::thread([&f, &failed_other] {
        try {
          f(1);
        } catch (...) {
          failed_other = std::current_exception();
        }
      });
    } catch (const std::system_error&) {  // no thread: run both parts here
      f(0);
      f(1);
      return;
    }
    try {
      f(0);
    } catch (...) {
      other.join();  // never destroy a joinable thread (std::terminate)
      throw;
    }
    other.join();
    if (failed_other) std::rethrow_exception(failed_other);
    return;
  }
  for (int p = 0; p < parts; ++p) f(p);
}

// [begin, end) of part p of n items split in `parts` (part 0 gets the smaller half).
std::pair<std::size_t, std::size_t> part_range(std::size_t n, int parts, int p) {
  const std::size_t h = parts == 2 ? n / 2 : n;
  return p == 0 ? std::pair{std::size_t{0}, h} : std::pair{h, n};
}

// The fast passes found something wrong: validate_arrays says what, and throws.
[[noreturn]] void reject(const MeshArrays& mesh) {
  validate_arrays(mesh, "mesh");
  throw std::logic_error("nhmd: internal error: construction rejected arrays that validate_arrays accepts");
}

}  // namespace

namespace {
std::atomic<std::size_t> g_builds{0};
}  // namespace

std::size_t Nhmd::builds() { return g_builds.load(std::memory_order_relaxed); }

Nhmd::Nhmd(const MeshArrays& mesh) {
  g_builds.fetch_add(1, std::memory_order_relaxed);
  const std::size_t n_cells = mesh.num_cells();
  const std::size_t n_nodes = mesh.points.size();
  const std::size_t nnz = mesh.connectivity.size();
  // Shapes first: every pass below indexes by them.
  if (mesh.offsets.size() != n_cells + 1 || mesh.offsets.front() != 0 || mesh.offsets.back() != nnz) reject(mesh);
  for (const auto& [key, values] : mesh.cell_data)
    if (values.size() != n_cells) reject(mesh);
  if (nnz >= static_cast<std::size_t>(invalid_index) || n_nodes >= static_cast<std::size_t>(invalid_index))
    throw InputError("mesh: too large for 32-bit indices: rebuild with -DNHMD_INDEX64=ON");
  for (int t = 0; t < 7; ++t)
    nodes_per_type_[t] = static_cast<index_t>(descriptor(static_cast<CellType>(t)).num_nodes);

  const int parts = nnz >= kTwoPartsMin ? 2 : 1;

  // Pass 1, over the cells: types counted, each cell's node count and type checked, and
  // whether the cells are already sorted by type.
  struct CellPart {
    std::array<index_t, 7> count{};
    bool bad = false;
    bool sorted = true;
    int first = -1, last = -1;  // types of the part's first and last cell
  };
  std::array<CellPart, 2> cp{};
  run_parts(parts, [&](int p) {
    const auto [c0, c1] = part_range(n_cells, parts, p);
    CellPart& r = cp[p];
    const index_t* off = mesh.offsets.data();
    int prev = -1;
    for (std::size_t c = c0; c < c1; ++c) {
      const int t = static_cast<int>(mesh.cell_types[c]);
      if (t >= num_cell_types || off[c + 1] - off[c] != nodes_per_type_[t]) {
        r.bad = true;
        return;
      }
      ++r.count[t];
      r.sorted &= t >= prev;
      prev = t;
    }
    if (c1 > c0) {
      r.first = static_cast<int>(mesh.cell_types[c0]);
      r.last = prev;
    }
  });
  if (cp[0].bad || cp[1].bad) reject(mesh);
  for (int t = 0; t < 7; ++t) num_elements_[t] = cp[0].count[t] + cp[1].count[t];
  identity_order_ = cp[0].sorted && cp[1].sorted && (cp[0].last < 0 || cp[1].first < 0 || cp[0].last <= cp[1].first);
  int only_block = -1;  // the one non-empty type block, or -1 (several or none)
  for (int t = 0; t < 7; ++t) {
    divider_[t] = Divider::make(nodes_per_type_[t]);
    if (num_elements_[t] > 0) only_block = only_block == -1 ? t : -2;
    cell_begin_[t + 1] = cell_begin_[t] + num_elements_[t];
    entry_begin_[t + 1] = entry_begin_[t] + num_elements_[t] * nodes_per_type_[t];
  }

  if (only_block < 0) only_block = -1;
  only_type_ = only_block;
#if !defined(NHMD_INDEX64)
  if (only_block >= 0 && divider_[only_block].magic == 1 && entry_begin_[only_block] == 0 &&
      cell_begin_[only_block] == 0)
    only_shift_ = divider_[only_block].shift;
#else
  if (only_block >= 0 && (nodes_per_type_[only_block] & (nodes_per_type_[only_block] - 1)) == 0) {
    only_shift_ = 0;
    while ((index_t{1} << only_shift_) != nodes_per_type_[only_block]) ++only_shift_;
  }
#endif

  // Unsorted input: stable sort of the cells by type (a counting sort over the 7 types),
  // from_input_ in input order, to_input_ block by block; CI then takes each run of input
  // cells that stay consecutive in one copy.
  if (!identity_order_) {
    from_input_.reserve(n_cells);
    {
      std::array<index_t, 8> next = cell_begin_;
      for (CellType t : mesh.cell_types) from_input_.push_back(next[static_cast<int>(t)]++);
    }
    to_input_.reserve(n_cells);
    for (int t = 0; t < 7; ++t) {
      if (num_elements_[t] == 0) continue;
      for (std::size_t c = 0; c < n_cells; ++c)
        if (static_cast<int>(mesh.cell_types[c]) == t) to_input_.push_back(static_cast<index_t>(c));
    }
    ci_.reserve(nnz);
    for (std::size_t id = 0; id < n_cells;) {
      const index_t first = to_input_[id];
      std::size_t run = 1;
      while (id + run < n_cells && to_input_[id + run] == first + run) ++run;
      ci_.insert(ci_.end(), mesh.connectivity.begin() + mesh.offsets[first],
                 mesh.connectivity.begin() + mesh.offsets[first + run]);
      id += run;
    }
  } else {
    ci_.resize(nnz);  // written in full by pass 2
  }

  // Pass 2, over CI and the points: per part, the node histogram of its half of CI (part 0
  // into ck_, part 1 into `other`), CI copied from the connectivity if the order is the
  // identity, node ranges checked; the coordinates of its half of the points copied and
  // checked finite.
  ck_.resize(n_nodes);
  big_vector<index_t> other(parts == 2 ? n_nodes : 0);
  x_.resize(n_nodes);
  y_.resize(n_nodes);
  z_.resize(n_nodes);
  std::array<bool, 2> bad{};
  const bool copy_ci = identity_order_;
  run_parts(parts, [&](int p) {
    index_t* hist = p == 0 ? ck_.data() : other.data();
    if (n_nodes > 0) std::memset(hist, 0, n_nodes * sizeof(index_t));
    const auto [k0, k1] = part_range(nnz, parts, p);
    const index_t* src = copy_ci ? mesh.connectivity.data() : ci_.data();
    index_t* ci = ci_.data();
    const index_t n = static_cast<index_t>(n_nodes);
    bool b = false;
    for (std::size_t k = k0; k < k1; ++k) {
      const index_t v = src[k];
      if (copy_ci) ci[k] = v;
      if (v < n) [[likely]]
        ++hist[v];
      else
        b = true;
    }
    const auto [v0, v1] = part_range(n_nodes, parts, p);
    const auto* pts = mesh.points.data();
    double* x = x_.data();
    double* y = y_.data();
    double* z = z_.data();
    bool finite = true;
    for (std::size_t i = v0; i < v1; ++i) {
      const double a = pts[i][0], c = pts[i][1], d = pts[i][2];
      x[i] = a;
      y[i] = c;
      z[i] = d;
      finite &= std::isfinite(a) & std::isfinite(c) & std::isfinite(d);
    }
    bad[p] = b || !finite;
  });
  if (bad[0] || bad[1]) reject(mesh);

  // Scan: ck_[v] = end of part 0's entries of node v, other[v] = end of node v.
  {
    index_t run = 0;
    index_t* ck = ck_.data();
    if (parts == 2) {
      index_t* o = other.data();
      for (std::size_t v = 0; v < n_nodes; ++v) {
        ck[v] = run += ck[v];
        o[v] = run += o[v];
      }
    } else {
      for (std::size_t v = 0; v < n_nodes; ++v) ck[v] = run += ck[v];
    }
  }

  // Pass 3: CJ. Each part fills its sub-ranges from its last entry backwards, decrementing
  // its cursors; part 0's cursors (ck_) end at each node's first position: CK.
  cj_.resize(nnz);
  run_parts(parts, [&](int p) {
    const auto [k0, k1] = part_range(nnz, parts, p);
    index_t* cursor = p == 0 ? ck_.data() : other.data();
    const index_t* ci = ci_.data();
    index_t* cj = cj_.data();
    for (std::size_t k = k1; k-- > k0;) cj[--cursor[ci[k]]] = static_cast<index_t>(k);
  });
  shift_nodes_ = only_shift_ >= 0 && n_nodes > 0 ? static_cast<index_t>(n_nodes - 1) : 0;
}

}  // namespace nhmd
