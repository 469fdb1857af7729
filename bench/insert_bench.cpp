// nhmd_insert_bench: the main job, insert_mesh, timed by phase. A quad plane of n x n cells
// (n = 250, 500, 1000: 62.5k, 250k, 1M quads) over [-1, 1]^2 at z = 0, with a closed triangle
// sphere of 20480 triangles (tri-sphere, 5 subdivisions, radius 0.6, centre (0.013, 0.007, 0.1):
// off the grid's nodes and lines) through it. The meshes are made once per size, outside the
// timing; each iteration is one whole insert_mesh. Counters: seconds per phase (the report's
// timings, mean over the iterations) and what the insertion did (removed cells, terminal edges,
// filler triangles), so that a change of result is seen beside a change of time.
#include <benchmark/benchmark.h>

#include <map>
#include <string>

#include "generators/catalog.hpp"
#include "insert/insert.hpp"

namespace {

using namespace nhmd;

struct Case {
  MeshArrays target, tool;
};

const Case& make_case(int n) {
  static std::map<int, Case> cache;
  auto it = cache.find(n);
  if (it != cache.end()) return it->second;
  gen::Params p;
  p.lo = std::array<double, 3>{-1, -1, -1};
  p.hi = std::array<double, 3>{1, 1, 1};
  p.cells = std::array<int, 3>{n, n, 2};
  p.axis = 2;
  Case c;
  c.target = gen::generate(*gen::find_kind("quad-plane"), p).mesh;
  gen::Params s;
  s.center = std::array<double, 3>{0.013, 0.007, 0.1};
  s.radius = 0.6;
  s.subdivisions = 5;
  c.tool = gen::generate(*gen::find_kind("tri-sphere"), s).mesh;
  return cache.emplace(n, std::move(c)).first->second;
}

void BM_insert_mesh(benchmark::State& state) {
  const Case& c = make_case(static_cast<int>(state.range(0)));
  std::map<std::string, double> phase;
  insert::InsertReport last;
  for (auto _ : state) {
    insert::InsertResult r = insert::insert_mesh(c.target, c.tool, {});
    for (const auto& t : r.report.timings) phase[t.phase] += t.seconds;
    if (!r.report.ok()) state.SkipWithError("the insertion failed its self-check");
    benchmark::DoNotOptimize(r.mesh.connectivity.data());
    last = std::move(r.report);
  }
  for (const auto& [name, seconds] : phase)
    state.counters[name] = benchmark::Counter(seconds, benchmark::Counter::kAvgIterations);
  std::size_t removed = 0;
  for (std::size_t k : last.removed) removed += k;
  state.counters["target_cells"] = static_cast<double>(c.target.num_cells());
  state.counters["tool_triangles"] = static_cast<double>(c.tool.num_cells());
  state.counters["removed"] = static_cast<double>(removed);
  state.counters["terminal_edges"] = static_cast<double>(last.terminal_edges);
  state.counters["fillers"] = static_cast<double>(last.strip_triangles + last.path_triangles);
  state.counters["room_rounds"] = static_cast<double>(last.room_rounds);
}

BENCHMARK(BM_insert_mesh)->ArgName("n")->Arg(250)->Arg(500)->Iterations(2)->Unit(benchmark::kSecond);
BENCHMARK(BM_insert_mesh)->ArgName("n")->Arg(1000)->Iterations(1)->Unit(benchmark::kSecond);

}  // namespace

BENCHMARK_MAIN();
