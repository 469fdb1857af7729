// node->cell links on n^3 hex grids: NHMD's construction against VTK's
// vtkStaticCellLinksTemplate<int> on the same connectivity, in the same run (bench/README.md).
// Benchmark names are <what>/n:<n>/<ordered|shuffled>[/<fresh|warm>]/<impl>; bench/ratios.py
// pairs them into vtk_time / nhmd_time.
#include <benchmark/benchmark.h>
#include <fmt/format.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <optional>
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

// One case lives at a time (n = 215 holds ~2.5 GB of inputs); benchmarks are registered
// grouped by case, so each case is built once.
struct Live {
  std::unique_ptr<HexCase> c;
  std::unique_ptr<Nhmd> nhmd;  // for the queries
#if defined(NHMD_BENCH_HAVE_VTK)
  std::unique_ptr<VtkLinks> vtk;  // cell array (+ links once built for the queries)
  bool vtk_links_built = false;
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
const Nhmd& query_nhmd(int n, bool shuffled) {
  hex_case(n, shuffled);
  if (!g_live.nhmd) g_live.nhmd = std::make_unique<Nhmd>(g_live.c->mesh);
  return *g_live.nhmd;
}

double hexes(const HexCase& c) { return static_cast<double>(c.mesh.num_cells()); }

// --- construction -------------------------------------------------------------------------
void nhmd_build(benchmark::State& state, int n, bool shuffled, AllocMode mode) {
  const HexCase& c = hex_case(n, shuffled);
  g_live.nhmd.reset();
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
VtkLinks& vtk_cells(const HexCase& c) {
  if (!g_live.vtk) {
    auto ids = [](const auto& v) { return VtkLinks::Ids(v.begin(), v.end()); };
    g_live.vtk = std::make_unique<VtkLinks>(c.mesh.num_points(), ids(c.mesh.offsets), ids(c.mesh.connectivity));
    g_live.vtk_nodes = ids(c.node_queries);
    for (const auto& e : c.edge_queries)
      g_live.vtk_edges.push_back({static_cast<std::int32_t>(e[0]), static_cast<std::int32_t>(e[1])});
  }
  return *g_live.vtk;
}

void vtk_build(benchmark::State& state, int n, bool shuffled, AllocMode mode, bool threaded) {
  const HexCase& c = hex_case(n, shuffled);
  VtkLinks& v = vtk_cells(c);
  v.clear();
  g_live.vtk_links_built = false;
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

VtkLinks& query_vtk(int n, bool shuffled) {
  VtkLinks& v = vtk_cells(hex_case(n, shuffled));
  if (!g_live.vtk_links_built) {
    v.clear();
    v.build(true);
    g_live.vtk_links_built = true;
  }
  return v;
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

void nhmd_node_cells(benchmark::State& state, int n, bool shuffled) {
  const Nhmd& m = query_nhmd(n, shuffled);
  const auto& q = g_live.c->node_queries;
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = nhmd_node_batch(m, q));
  set_query_counters(state, sum);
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

void vtk_node_cells(benchmark::State& state, int n, bool shuffled) {
  const Nhmd& m = query_nhmd(n, shuffled);
  const VtkLinks& v = query_vtk(n, shuffled);
  if (std::string why; !same_answers(m, v, *g_live.c, why)) {
    state.SkipWithError(why.c_str());
    return;
  }
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = v.node_query_batch(g_live.vtk_nodes));
  set_query_counters(state, sum);
}
void vtk_edge_cells(benchmark::State& state, int n, bool shuffled) {
  const VtkLinks& v = query_vtk(n, shuffled);
  std::uint64_t sum = 0;
  for (auto _ : state) benchmark::DoNotOptimize(sum = v.edge_query_batch(g_live.vtk_edges));
  set_query_counters(state, sum);
}
#endif

// On a shared machine the fastest repetition is the one least disturbed by other processes.
double min_of(const std::vector<double>& v) { return v.empty() ? 0.0 : *std::min_element(v.begin(), v.end()); }

void register_all() {
  benchmark::RegisterBenchmark("paper/n:215/generate_and_build/nhmd", generate_and_build, 215)
      ->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1)->Repetitions(2)
      ->ComputeStatistics("min", min_of);
  for (int n : {100, 215}) {
    for (bool shuffled : {false, true}) {
      const std::string base = fmt::format("n:{}/{}", n, shuffled ? "shuffled" : "ordered");
      // Repetitions give a median on a shared machine; each n = 215 build takes seconds.
      const int reps = 3;
      for (AllocMode mode : {AllocMode::fresh, AllocMode::warm}) {
        const std::string b = fmt::format("build/{}/{}", base, mode == AllocMode::fresh ? "fresh" : "warm");
        benchmark::RegisterBenchmark((b + "/nhmd").c_str(), nhmd_build, n, shuffled, mode)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(reps)->ComputeStatistics("min", min_of);
#if defined(NHMD_BENCH_HAVE_VTK)
        benchmark::RegisterBenchmark((b + "/vtk").c_str(), vtk_build, n, shuffled, mode, true)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(reps)->ComputeStatistics("min", min_of);
        benchmark::RegisterBenchmark((b + "/vtk_serial").c_str(), vtk_build, n, shuffled, mode, false)
            ->Unit(benchmark::kMillisecond)->UseRealTime()->Repetitions(reps)->ComputeStatistics("min", min_of);
#endif
      }
      benchmark::RegisterBenchmark(("node_cells/" + base + "/nhmd").c_str(), nhmd_node_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
      benchmark::RegisterBenchmark(("node_cells_range/" + base + "/nhmd").c_str(), nhmd_node_range_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
      benchmark::RegisterBenchmark(("node_cells_vector/" + base + "/nhmd").c_str(), nhmd_node_vector_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
      benchmark::RegisterBenchmark(("node_cells_raw/" + base + "/nhmd").c_str(), nhmd_raw_node_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
#if defined(NHMD_BENCH_HAVE_VTK)
      benchmark::RegisterBenchmark(("node_cells/" + base + "/vtk").c_str(), vtk_node_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
#endif
      benchmark::RegisterBenchmark(("edge_cells/" + base + "/nhmd").c_str(), nhmd_edge_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
#if defined(NHMD_BENCH_HAVE_VTK)
      benchmark::RegisterBenchmark(("edge_cells/" + base + "/vtk").c_str(), vtk_edge_cells, n, shuffled)
          ->Unit(benchmark::kMicrosecond)->Repetitions(reps)->ComputeStatistics("min", min_of);
#endif
    }
  }
}

}  // namespace
}  // namespace nhmd::bench

int main(int argc, char** argv) {
  using namespace nhmd::bench;
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 3;
  benchmark::AddCustomContext("nhmd_index_bytes", std::to_string(sizeof(nhmd::index_t)));
  benchmark::AddCustomContext("shuffle_seed", fmt::format("{:#x}", kShuffleSeed));
  benchmark::AddCustomContext("query_seed", fmt::format("{:#x}", kQuerySeed));
  // NHMD advises its large arrays for transparent huge pages (src/mesh/big_array.hpp); VTK's
  // arrays get whatever the system default is (/sys/kernel/mm/transparent_hugepage/enabled).
  benchmark::AddCustomContext("nhmd_huge_page_advice", nhmd::huge_page_advice_enabled() ? "on" : "off (NHMD_HUGE_PAGES=0)");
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
