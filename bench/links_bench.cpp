// node->cell links on n^3 hex grids: NHMD's construction against VTK's
// vtkStaticCellLinksTemplate<int> on the same connectivity, in the same run (bench/README.md).
// Benchmark names are <what>/n:<n>/<ordered|shuffled>[/<fresh|warm>]/<impl>; bench/ratios.py
// pairs them into vtk_time / nhmd_time.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <memory>
#include <optional>
#include <random>
#include <string>
#include <vector>

#include "bench_alloc.hpp"
#include "generators/box.hpp"
#include "hex_case.hpp"
#include "mesh/nhmd.hpp"
#if defined(NHMD_BENCH_HAVE_VTK)
#include "vtk_links.hpp"
#endif

namespace nhmd::bench {
namespace {

// The pages that the structures answering the queries live on. Both sides get the same
// treatment: `thp` = every large array of NHMD and of VTK advised MADV_HUGEPAGE when it is
// mapped (2 MiB pages where the kernel has them), `4k` = MADV_NOHUGEPAGE and THP disabled for
// the process while they are built (4 KiB pages only). The counters ck_huge_pct and
// cj_huge_pct (VTK: Offsets and Links) say what the kernel actually gave (/proc/self/smaps).
enum class Pages { thp = 0, small = 1 };
const char* pages_name(Pages p) { return p == Pages::thp ? "thp" : "4k"; }

// The structures that answer the queries, built once per case and page treatment.
struct QuerySet {
  std::unique_ptr<Nhmd> nhmd;
#if defined(NHMD_BENCH_HAVE_VTK)
  std::unique_ptr<VtkLinks> vtk;  // its own cell array copy and links (ThreadedBuildLinks)
  std::string disagreement;       // non-empty if some answer of the two differs
#endif
};

// One case lives at a time (n = 215 holds ~2.5 GB of inputs, ~1.6 GB more per query set);
// benchmarks are registered grouped by case, so each case is built once (with random
// interleaving, filter one case per process: bench/README.md).
struct Live {
  std::unique_ptr<HexCase> c;
  std::array<QuerySet, 2> q;  // by Pages
#if defined(NHMD_BENCH_HAVE_VTK)
  std::unique_ptr<VtkLinks> vtk;  // the build benchmarks' cell array (links built and cleared)
  VtkLinks::Ids vtk_nodes;        // the same queries as VTK's signed 32-bit ids
  VtkLinks::Edges vtk_edges;
#endif
};
Live g_live;

HexCase& hex_case(int n, bool shuffled) {
  if (!g_live.c || g_live.c->n != n || g_live.c->shuffled != shuffled) {
    set_alloc_mode(AllocMode::fresh);
    g_live = Live{};
    g_live.c = std::make_unique<HexCase>(make_hex_case(n, shuffled));
  }
  return *g_live.c;
}
QuerySet& query_set(int n, bool shuffled, Pages pages);
const Nhmd& query_nhmd(int n, bool shuffled, Pages pages = Pages::thp) {
  return *query_set(n, shuffled, pages).nhmd;
}

double hexes(const HexCase& c) { return static_cast<double>(c.mesh.num_cells()); }

// --- construction -------------------------------------------------------------------------
void nhmd_build(benchmark::State& state, int n, bool shuffled, AllocMode mode) {
  const HexCase& c = hex_case(n, shuffled);
  set_alloc_mode(mode);
  std::optional<Nhmd> m;
  if (mode == AllocMode::warm) m.emplace(c.mesh);  // touch the buffers once, untimed
  std::size_t heap = 0;
  for (auto _ : state) {
    state.PauseTiming();
    m.reset();
    const std::size_t before = live_bytes();
    state.ResumeTiming();
    m.emplace(c.mesh);
    benchmark::DoNotOptimize(m->cj().data());
    benchmark::ClobberMemory();
    state.PauseTiming();
    heap = live_bytes() - before;
    state.ResumeTiming();
  }
  state.counters["B_per_hex"] = static_cast<double>(m->topology_bytes()) / hexes(c);
  state.counters["heap_B_per_hex"] = static_cast<double>(heap) / hexes(c);
  state.counters["hexes"] = hexes(c);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c.mesh.num_cells()));
  m.reset();
  set_alloc_mode(AllocMode::fresh);
}

// The paper's figure (section 2): 10M nodes, mesh generation + structure, 45 s at 2.0 GHz.
// Here: hex_box(n^3) into MeshArrays, then the NHMD construction, fresh pages, nothing cached.
void generate_and_build(benchmark::State& state, int n) {
  g_live = Live{};
  set_alloc_mode(AllocMode::fresh);
  std::size_t nodes = 0;
  for (auto _ : state) {
    MeshArrays mesh = gen::hex_box({.lo = {0, 0, 0}, .hi = {1, 1, 1}, .cells = {n, n, n}});
    Nhmd m(mesh);
    nodes = m.num_nodes();
    benchmark::DoNotOptimize(m.cj().data());
    state.PauseTiming();  // freeing is not part of the figure
    {
      [[maybe_unused]] MeshArrays gone = std::move(mesh);
      [[maybe_unused]] Nhmd gone_too = std::move(m);
    }
    state.ResumeTiming();
  }
  state.counters["nodes"] = static_cast<double>(nodes);
}

#if defined(NHMD_BENCH_HAVE_VTK)
std::unique_ptr<VtkLinks> make_vtk_cells(const HexCase& c) {
  auto ids = [](const auto& v) { return VtkLinks::Ids(v.begin(), v.end()); };
  if (g_live.vtk_nodes.empty()) {
    g_live.vtk_nodes = ids(c.node_queries);
    for (const auto& e : c.edge_queries)
      g_live.vtk_edges.push_back({static_cast<std::int32_t>(e[0]), static_cast<std::int32_t>(e[1])});
  }
  return std::make_unique<VtkLinks>(c.mesh.num_points(), ids(c.mesh.offsets), ids(c.mesh.connectivity));
}
VtkLinks& vtk_cells(const HexCase& c) {
  if (!g_live.vtk) g_live.vtk = make_vtk_cells(c);
  return *g_live.vtk;
}

void vtk_build(benchmark::State& state, int n, bool shuffled, AllocMode mode, bool threaded) {
  const HexCase& c = hex_case(n, shuffled);
  VtkLinks& v = vtk_cells(c);
  v.clear();
  set_alloc_mode(mode);
  if (mode == AllocMode::warm) v.build(threaded);  // touch the buffers once, untimed
  std::size_t heap = 0;
  for (auto _ : state) {
    state.PauseTiming();
    v.clear();
    const std::size_t before = live_bytes();
    state.ResumeTiming();
    v.build(threaded);
    benchmark::ClobberMemory();
    state.PauseTiming();
    heap = live_bytes() - before;
    state.ResumeTiming();
  }
  state.counters["B_per_hex"] = static_cast<double>(v.links_bytes() + v.cell_array_bytes()) / hexes(c);
  state.counters["links_B_per_hex"] = static_cast<double>(v.links_bytes()) / hexes(c);
  state.counters["heap_B_per_hex"] = static_cast<double>(heap) / hexes(c);
  state.counters["hexes"] = hexes(c);
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(c.mesh.num_cells()));
  v.clear();
  set_alloc_mode(AllocMode::fresh);
}

#endif

// --- queries ------------------------------------------------------------------------------
// node->cells as VTK's raw links give them: one cell per CJ entry, Algorithm 1 per entry,
// summed like VTK's GetCells/GetNcells loop. Nhmd::for_each_node_cell (no output vector):
std::uint64_t nhmd_node_batch(const Nhmd& m, std::span<const index_t> nodes) {
  std::uint64_t sum = 0;
  for (index_t n : nodes) m.for_each_node_cell(NodeId(n), [&sum](CellId c) { sum += c.value; });
  return sum;
}
// The same through the lazy range (iterator) Nhmd::node_cells.
std::uint64_t nhmd_node_range_batch(const Nhmd& m, std::span<const index_t> nodes) {
  std::uint64_t sum = 0;
  for (index_t n : nodes)
    for (CellId c : m.node_cells(NodeId(n))) sum += c.value;
  return sum;
}
// cells_around_node into a reused vector (repeats of degenerate cells dropped).
std::uint64_t nhmd_node_vector_batch(const Nhmd& m, std::span<const index_t> nodes, std::vector<CellId>& out) {
  std::uint64_t sum = 0;
  for (index_t n : nodes) {
    m.cells_around_node(NodeId(n), out);
    for (CellId c : out) sum += c.value;
  }
  return sum;
}
// The same walk over the public arrays (CK, CJ and Algorithm 1), without the output vector.
std::uint64_t nhmd_raw_node_batch(const Nhmd& m, std::span<const index_t> nodes) {
  std::uint64_t sum = 0;
  for (index_t n : nodes)
    for (index_t k = m.cells_begin(NodeId(n)), e = m.cells_end(NodeId(n)); k < e; ++k)
      sum += m.cell_of_entry(m.cj()[k]).value;
  return sum;
}
std::uint64_t nhmd_edge_batch(const Nhmd& m, std::span<const std::array<index_t, 2>> edges,
                              std::vector<EdgeId>& out) {
  std::uint64_t sum = 0;
  for (const auto& e : edges) {
    m.edge_occurrences(NodeId(e[0]), NodeId(e[1]), out);
    for (EdgeId o : out) sum += o.cell.value;
  }
  return sum;
}

void set_query_counters(benchmark::State& state, std::uint64_t sum) {
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(kQueries));
  state.counters["ns_per_query"] = benchmark::Counter(
      static_cast<double>(state.iterations()) * kQueries,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["checksum"] = static_cast<double>(sum % 1000003);
}

// Percentage of [p, p + count) backed by transparent huge pages now (/proc/self/smaps).
template <class T>
double huge_pct(const T* p, std::size_t count) {
  const std::size_t bytes = count * sizeof(T);
  return bytes == 0 ? 0.0 : 100.0 * static_cast<double>(huge_page_bytes(p, bytes)) / static_cast<double>(bytes);
}
void set_nhmd_page_counters(benchmark::State& state, const Nhmd& m) {
  state.counters["ck_huge_pct"] = huge_pct(m.ck().data(), m.ck().size());
  state.counters["cj_huge_pct"] = huge_pct(m.cj().data(), m.cj().size());
}

void nhmd_node_cells(benchmark::State& state, int n, bool shuffled, Pages pages) {
  const Nhmd& m = query_nhmd(n, shuffled, pages);
  const auto& q = g_live.c->node_queries;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = nhmd_node_batch(m, q));
  set_query_counters(state, sum);
  set_nhmd_page_counters(state, m);
}
void nhmd_node_range_cells(benchmark::State& state, int n, bool shuffled) {
  const Nhmd& m = query_nhmd(n, shuffled);
  const auto& q = g_live.c->node_queries;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = nhmd_node_range_batch(m, q));
  set_query_counters(state, sum);
}
void nhmd_node_vector_cells(benchmark::State& state, int n, bool shuffled) {
  const Nhmd& m = query_nhmd(n, shuffled);
  const auto& q = g_live.c->node_queries;
  std::vector<CellId> out;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = nhmd_node_vector_batch(m, q, out));
  set_query_counters(state, sum);
}
void nhmd_raw_node_cells(benchmark::State& state, int n, bool shuffled) {
  const Nhmd& m = query_nhmd(n, shuffled);
  const auto& q = g_live.c->node_queries;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = nhmd_raw_node_batch(m, q));
  set_query_counters(state, sum);
}
void nhmd_edge_cells(benchmark::State& state, int n, bool shuffled) {
  const Nhmd& m = query_nhmd(n, shuffled);
  const auto& q = g_live.c->edge_queries;
  std::vector<EdgeId> out;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = nhmd_edge_batch(m, q, out));
  set_query_counters(state, sum);
}

#if defined(NHMD_BENCH_HAVE_VTK)
// Both structures must give the same cells for every query before either is timed.
bool same_answers(const Nhmd& m, const VtkLinks& v, const HexCase& c, std::string& why) {
  std::vector<CellId> cells;
  std::vector<EdgeId> occ;
  for (std::size_t i = 0; i < kQueries; ++i) {
    const index_t node = c.node_queries[i];
    m.cells_around_node(NodeId(node), cells);
    std::vector<std::int64_t> mine;
    for (CellId x : cells) mine.push_back(x.value);
    const std::vector<std::int64_t> theirs = v.node_cells(static_cast<std::int32_t>(node));
    if (mine != theirs) {
      why = fmt::format("node {} (query {}): NHMD and VTK disagree", node, i);
      return false;
    }
    mine.clear();  // the lazy forms that the timed NHMD loops use
    m.for_each_node_cell(NodeId(node), [&mine](CellId x) { mine.push_back(x.value); });
    if (mine != theirs) {
      why = fmt::format("node {} (query {}): Nhmd::for_each_node_cell and VTK disagree", node, i);
      return false;
    }
    mine.clear();
    for (CellId x : m.node_cells(NodeId(node))) mine.push_back(x.value);
    if (mine != theirs) {
      why = fmt::format("node {} (query {}): Nhmd::node_cells and VTK disagree", node, i);
      return false;
    }
    const auto [a, b] = c.edge_queries[i];
    m.edge_occurrences(NodeId(a), NodeId(b), occ);
    mine.clear();
    for (EdgeId o : occ) mine.push_back(o.cell.value);
    if (mine != v.edge_cells(static_cast<std::int32_t>(a), static_cast<std::int32_t>(b))) {
      why = fmt::format("edge {}-{} (query {}): NHMD and VTK disagree", a, b, i);
      return false;
    }
  }
  return true;
}
#endif

QuerySet& query_set(int n, bool shuffled, Pages pages) {
  const HexCase& c = hex_case(n, shuffled);
  QuerySet& s = g_live.q[static_cast<int>(pages)];
  if (s.nhmd) return s;
  set_alloc_mode(AllocMode::fresh);
  set_page_advice(pages == Pages::thp ? PageAdvice::huge : PageAdvice::no_huge);
  s.nhmd = std::make_unique<Nhmd>(c.mesh);
#if defined(NHMD_BENCH_HAVE_VTK)
  s.vtk = make_vtk_cells(c);
  s.vtk->build(true);
#endif
  set_page_advice(PageAdvice::none);
  if (pages == Pages::small) {  // NHMD advised its arrays itself: take that back (khugepaged)
    forbid_huge_pages(s.nhmd->ci().data(), s.nhmd->ci().size_bytes());
    forbid_huge_pages(s.nhmd->cj().data(), s.nhmd->cj().size_bytes());
    forbid_huge_pages(s.nhmd->ck().data(), s.nhmd->ck().size_bytes());
  }
#if defined(NHMD_BENCH_HAVE_VTK)
  if (std::string why; !same_answers(*s.nhmd, *s.vtk, c, why)) s.disagreement = why;
#endif
  return s;
}

#if defined(NHMD_BENCH_HAVE_VTK)
const QuerySet* checked_set(benchmark::State& state, int n, bool shuffled, Pages pages) {
  const QuerySet& s = query_set(n, shuffled, pages);
  if (!s.disagreement.empty()) {
    state.SkipWithError(s.disagreement.c_str());
    return nullptr;
  }
  return &s;
}
void set_vtk_page_counters(benchmark::State& state, const VtkLinks& v) {
  state.counters["ck_huge_pct"] = huge_pct(v.offsets_array(), v.num_offsets());
  state.counters["cj_huge_pct"] = huge_pct(v.links_array(), v.num_links());
}

void vtk_node_cells(benchmark::State& state, int n, bool shuffled, Pages pages) {
  const QuerySet* s = checked_set(state, n, shuffled, pages);
  if (!s) return;
  const VtkLinks& v = *s->vtk;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = v.node_query_batch(g_live.vtk_nodes));
  set_query_counters(state, sum);
  set_vtk_page_counters(state, v);
}
void vtk_edge_cells(benchmark::State& state, int n, bool shuffled) {
  const QuerySet* s = checked_set(state, n, shuffled, Pages::thp);
  if (!s) return;
  const VtkLinks& v = *s->vtk;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = v.edge_query_batch(g_live.vtk_edges));
  set_query_counters(state, sum);
}

// The same query loop (VTK's: two loads of the offsets, then the run of entries, each shifted
// right by `shift`) over NHMD's CK/CJ (shift 3: hex entries) or VTK's Offsets/Links (shift 0):
// a diagnostic that separates the arrays (their pages and where they lie) from the code.
std::uint64_t same_loop_batch(const std::uint32_t* ck, std::size_t n_ck, const std::uint32_t* cj,
                              std::uint32_t end_of_last, unsigned shift, std::span<const index_t> nodes) {
  std::uint64_t sum = 0;
  for (index_t n : nodes) {
    const std::uint32_t b = ck[n], e = n + 1 < n_ck ? ck[n + 1] : end_of_last;
    for (std::uint32_t j = b; j < e; ++j) sum += cj[j] >> shift;
  }
  return sum;
}
void same_loop_node_cells(benchmark::State& state, int n, bool shuffled, Pages pages, bool nhmd_arrays) {
  const QuerySet* s = checked_set(state, n, shuffled, pages);
  if (!s) return;
  const auto* ck = nhmd_arrays ? reinterpret_cast<const std::uint32_t*>(s->nhmd->ck().data())
                                : reinterpret_cast<const std::uint32_t*>(s->vtk->offsets_array());
  const auto* cj = nhmd_arrays ? reinterpret_cast<const std::uint32_t*>(s->nhmd->cj().data())
                                : reinterpret_cast<const std::uint32_t*>(s->vtk->links_array());
  const std::size_t n_ck = nhmd_arrays ? s->nhmd->ck().size() : s->vtk->num_offsets();
  const auto nnz = static_cast<std::uint32_t>(s->nhmd->cj().size());
  const unsigned shift = nhmd_arrays ? 3 : 0;
  const auto& q = g_live.c->node_queries;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = same_loop_batch(ck, n_ck, cj, nnz, shift, q));
  set_query_counters(state, sum);
  if (nhmd_arrays) set_nhmd_page_counters(state, *s->nhmd); else set_vtk_page_counters(state, *s->vtk);
}

// node->cells, NHMD and VTK timed back to back: each iteration answers the 65536 queries with
// NHMD, then with VTK, and keeps vtk_time / nhmd_time of the pair. The two batches of a pair
// are milliseconds apart, so whatever slows the machine down at that moment (this VM's memory
// latency moves 2-4x over seconds) slows both; the median of the pair ratios is the
// comparison (counters ratio, ratio_p10, ratio_p90). Warm: strict alternation N V N V ...:
// each batch runs right after the other structure's batch, so neither finds its own lines of
// the previous batch more often in the cache (the 65536 queries touch ~10 MB, which stays
// largely in the L3 between batches). `cold`: a 128 MiB sweep (untimed) before each batch, so
// both start from a cache without their lines, and the order alternates (N V, V N, ...) so
// that neither side is always first after a sweep. Time = both batches together.
double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return v[static_cast<std::size_t>(q * static_cast<double>(v.size() - 1) + 0.5)];
}
std::uint64_t sweep(const std::vector<std::uint64_t>& buffer) {
  std::uint64_t x = 0;
  for (std::size_t i = 0; i < buffer.size(); i += 8) x += buffer[i];  // one load per line
  return x;
}
void node_cells_paired(benchmark::State& state, int n, bool shuffled, Pages pages, bool cold) {
  const QuerySet* s = checked_set(state, n, shuffled, pages);
  if (!s) return;
  const Nhmd& m = *s->nhmd;
  const VtkLinks& v = *s->vtk;
  const auto& q = g_live.c->node_queries;
  std::vector<std::uint64_t> evict(cold ? (std::size_t(128) << 20) / 8 : 0, 1);
  std::vector<double> ratio, t_nhmd, t_vtk;
  std::uint64_t sum_nhmd = 0, sum_vtk = 0;
  using clock = std::chrono::steady_clock;
  bool vtk_first = false;
  for (auto _ : state) {
    double t[2] = {0, 0};  // nhmd, vtk
    for (int k = 0; k < 2; ++k) {
      const bool nhmd = (k == 0) != vtk_first;
      if (cold) benchmark::DoNotOptimize(sweep(evict));
      const auto t0 = clock::now();
      if (nhmd)
        benchmark::DoNotOptimize(sum_nhmd = nhmd_node_batch(m, q));
      else
        benchmark::DoNotOptimize(sum_vtk = v.node_query_batch(g_live.vtk_nodes));
      t[nhmd ? 0 : 1] = std::chrono::duration<double>(clock::now() - t0).count();
    }
    if (cold) vtk_first = !vtk_first;
    state.SetIterationTime(t[0] + t[1]);
    t_nhmd.push_back(t[0]);
    t_vtk.push_back(t[1]);
    ratio.push_back(t[1] / t[0]);
  }
  if (sum_nhmd != sum_vtk) {
    state.SkipWithError("node_cells_paired: the checksums of NHMD and VTK differ");
    return;
  }
  const double per_query = 1e9 / static_cast<double>(kQueries);
  state.counters["nhmd_ns"] = quantile(t_nhmd, 0.5) * per_query;
  state.counters["vtk_ns"] = quantile(t_vtk, 0.5) * per_query;
  state.counters["ratio"] = quantile(ratio, 0.5);
  state.counters["ratio_p10"] = quantile(ratio, 0.1);
  state.counters["ratio_p90"] = quantile(ratio, 0.9);
  state.counters["pairs"] = static_cast<double>(ratio.size());
  state.counters["checksum"] = static_cast<double>(sum_nhmd % 1000003);
  set_nhmd_page_counters(state, m);
  state.counters["vtk_ck_huge_pct"] = huge_pct(v.offsets_array(), v.num_offsets());
  state.counters["vtk_cj_huge_pct"] = huge_pct(v.links_array(), v.num_links());
}
#endif

// On a shared machine the fastest repetition is the one least disturbed by other processes.
double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

void register_all() {
  // Repetitions: --benchmark_repetitions (main() makes 3 the default).
  benchmark::RegisterBenchmark("paper/n:215/generate_and_build/nhmd", generate_and_build, 215)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(2)
      ->ComputeStatistics("min", min_of);
  for (int n : {100, 215}) {
    for (bool shuffled : {false, true}) {
      const std::string base = fmt::format("n:{}/{}", n, shuffled ? "shuffled" : "ordered");
      for (AllocMode mode : {AllocMode::fresh, AllocMode::warm}) {
        const std::string b = fmt::format("build/{}/{}", base, mode == AllocMode::fresh ? "fresh" : "warm");
        benchmark::RegisterBenchmark((b + "/nhmd").c_str(), nhmd_build, n, shuffled, mode)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", min_of);
#if defined(NHMD_BENCH_HAVE_VTK)
        benchmark::RegisterBenchmark((b + "/vtk").c_str(), vtk_build, n, shuffled, mode, true)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", min_of);
        benchmark::RegisterBenchmark((b + "/vtk_serial").c_str(), vtk_build, n, shuffled, mode, false)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->ComputeStatistics("min", min_of);
#endif
      }
      for (Pages pages : {Pages::thp, Pages::small}) {
        const std::string b = fmt::format("node_cells/{}/{}", base, pages_name(pages));
        benchmark::RegisterBenchmark((b + "/nhmd").c_str(), nhmd_node_cells, n, shuffled, pages)
            ->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", min_of);
#if defined(NHMD_BENCH_HAVE_VTK)
        benchmark::RegisterBenchmark((b + "/vtk").c_str(), vtk_node_cells, n, shuffled, pages)
            ->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", min_of);
        for (bool cold : {false, true})
          benchmark::RegisterBenchmark(
              fmt::format("node_cells_paired/{}/{}{}", base, pages_name(pages), cold ? "/cold" : "").c_str(),
              node_cells_paired, n, shuffled, pages, cold)
              ->Unit(benchmark::kMicrosecond)->UseManualTime()->ComputeStatistics("min", min_of);
        for (bool nhmd_arrays : {true, false})
          benchmark::RegisterBenchmark(
              fmt::format("node_cells_same_loop/{}/{}/{}", base, pages_name(pages), nhmd_arrays ? "nhmd" : "vtk").c_str(),
              same_loop_node_cells, n, shuffled, pages, nhmd_arrays)
              ->Unit(benchmark::kMicrosecond)->UseRealTime()->ComputeStatistics("min", min_of);
#endif
      }
      benchmark::RegisterBenchmark(("node_cells_range/" + base + "/nhmd").c_str(), nhmd_node_range_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
      benchmark::RegisterBenchmark(("node_cells_vector/" + base + "/nhmd").c_str(), nhmd_node_vector_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
      benchmark::RegisterBenchmark(("node_cells_raw/" + base + "/nhmd").c_str(), nhmd_raw_node_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
      benchmark::RegisterBenchmark(("edge_cells/" + base + "/nhmd").c_str(), nhmd_edge_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
#if defined(NHMD_BENCH_HAVE_VTK)
      benchmark::RegisterBenchmark(("edge_cells/" + base + "/vtk").c_str(), vtk_edge_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->ComputeStatistics("min", min_of);
#endif
    }
  }
}

std::string first_line(const char* path) {
  std::ifstream f(path);
  std::string line;
  std::getline(f, line);
  return line.empty() ? "unknown" : line;
}

}  // namespace
}  // namespace nhmd::bench

int main(int argc, char** argv) {
  using namespace nhmd::bench;
  // 3 repetitions unless --benchmark_repetitions says otherwise (a benchmark's own
  // Repetitions() would override the flag).
  std::vector<char*> args(argv, argv + argc);
  static char default_reps[] = "--benchmark_repetitions=3";
  if (std::none_of(args.begin() + 1, args.end(),
                   [](const char* a) { return std::strncmp(a, "--benchmark_repetitions", 23) == 0; }))
    args.insert(args.begin() + 1, default_reps);
  int nargs = static_cast<int>(args.size());
  args.push_back(nullptr);
  benchmark::Initialize(&nargs, args.data());
  if (benchmark::ReportUnrecognizedArguments(nargs, args.data())) return 3;
  benchmark::AddCustomContext("nhmd_index_bytes", std::to_string(sizeof(nhmd::index_t)));
  benchmark::AddCustomContext("shuffle_seed", fmt::format("{:#x}", kShuffleSeed));
  benchmark::AddCustomContext("query_seed", fmt::format("{:#x}", kQuerySeed));
  // Builds: NHMD advises its large arrays for transparent huge pages (src/mesh/big_array.hpp);
  // VTK's arrays get the system default. Queries: both sides alike, thp or 4k (Pages above).
  benchmark::AddCustomContext("nhmd_huge_page_advice", nhmd::huge_page_advice_enabled() ? "on" : "off (NHMD_HUGE_PAGES=0)");
  benchmark::AddCustomContext("thp_enabled", first_line("/sys/kernel/mm/transparent_hugepage/enabled"));
  benchmark::AddCustomContext("thp_defrag", first_line("/sys/kernel/mm/transparent_hugepage/defrag"));
#if defined(NHMD_BENCH_HAVE_VTK)
  benchmark::AddCustomContext("vtk_smp", VtkLinks::smp_backend());
#else
  benchmark::AddCustomContext("vtk", "not found at configure time: NHMD only");
#endif
  register_all();
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
