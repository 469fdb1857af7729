// nhmd_gap_bench: the gap of a volume insertion (paper 3.3) filled three ways, in one run:
// nhmd's two-step front, TetGen (-pY, tets only, quads split by the one rule; beside it
// tetgen_q, the same with -q1.414 quality refinement) and Gmsh (the gap's boundary as discrete
// surfaces, triangles and quads, meshed in 3D with its defaults).
// The gap is read from an insertion output (bench/gap_peers.hpp), so all three fill the same
// region with the same boundary nodes, and every fill is measured the same way.
//
// Benchmarks gap/<case>/<method>, method nhmd, tetgen, tetgen_q or gmsh. Cases:
//   shells   a made-up gap (no insertion): the boundary quads of a 6^3 hex grid of the cube
//            [-0.1, 1.1]^3 around a triangle sphere (radius 0.3, 3 subdivisions: 1280 triangles);
//            peers only;
//   layer    a hand-made insertion output (a 6^3 hex box, its middle 2^3 hexes the tool, the 56
//            hexes around them the filler): an all-quad gap through gap_of_insertion; peers
//            only (its filler, 56 hexes of sj 1, is what an ideal front gives);
//   fig11    `nhmd generate paper-fig11` (a tet ball in an 8^3 hex box), inserted;
//   fig8     `nhmd generate paper-fig8` (a hex cylinder in an 8^3 hex box), inserted;
//   finer    `nhmd generate paper-fig11 --subdivisions 3`: fig11 with a 1280-triangle ball surface
//            (edges about 1/3 of a target cell), inserted. (case-finer-tool is not used: its
//            ball has fig11's surface, so the gap would be fig11's, and its 4^3 box is part 3.)
// A case whose insertion fails (or is refused: volume targets before the pipeline lands) is
// skipped with the reason as the benchmark's error.
//
// Time (manual, wall, per fill): nhmd = the report's "connect volume" phase (the front) of an
// insert_mesh run per iteration (the whole call is the counter insert_s, its CPU time
// insert_cpu_s; the phases are timed in wall time only); TetGen = the PLC and the
// tetrahedralize call; Gmsh = model, discrete surfaces, volume, generate(3) and reading the
// cells back, timed inside nhmd_gap_gmsh. cpu_s: the peers' CPU time (the thread's, or the Gmsh
// program's). Counters: cells per type (hex, prism, pyramid, tet), cells, interior_nodes
// (nodes not on the gap's boundary), sj_min / sj_mean and per type (Verdict's corner scaled
// Jacobian), jr_min / jr_mean (geo::scaled_jacobian_bound, Gmsh's whole-cell minJ/maxJ),
// non_positive, how the gap's quads are met (quads_as_quads: by a quad face, quads_split: by
// two triangles), and fills_gap (1 when the cells cover every boundary face, have no other
// open face and their volume equals the gap's to 1e-9 relative). bench/gap_table.py prints the
// table and the ratios against nhmd.
#include <benchmark/benchmark.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <fmt/format.h>
#include <functional>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <time.h>

#include "bench/gap_peers.hpp"
#include "generators/box.hpp"
#include "generators/catalog.hpp"
#include "insert/insert.hpp"

namespace {

using namespace nhmd;
using bench::Gap;

struct Case {
  std::string kind;           // generator kind; empty for the made-up gap
  MeshArrays target, tool;
  Gap gap;
  MeshArrays nhmd_fill;
  std::string error;          // why the case cannot run (insertion refused or failed)
  double insert_seconds = 0;
};

double phase_seconds(const insert::InsertReport& r, const std::string& name) {
  for (const auto& t : r.timings)
    if (t.phase == name) return t.seconds;
  return -1;
}

double thread_cpu_seconds() {
  timespec t{};
  ::clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

/// The insertion of a case (one thread), timed: wall and CPU seconds of the whole call.
std::optional<insert::InsertResult> run_insertion(const Case& c, std::string& error, double& insert_seconds,
                                                  double* insert_cpu = nullptr) {
  try {
    const auto t0 = std::chrono::steady_clock::now();
    const double c0 = thread_cpu_seconds();
    insert::InsertResult r = insert::insert_mesh(c.target, c.tool, {});
    insert_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (insert_cpu) *insert_cpu = thread_cpu_seconds() - c0;
    if (!r.report.ok()) {
      error = "insertion failed its self-check: " + r.report.failures.front();
      return std::nullopt;
    }
    return r;
  } catch (const std::exception& e) {
    error = std::string("insertion refused: ") + e.what();
    return std::nullopt;
  }
}

Case& get_case(const std::string& name) {
  static std::map<std::string, std::unique_ptr<Case>> cache;
  auto& slot = cache[name];
  if (slot) return *slot;
  slot = std::make_unique<Case>();
  Case& c = *slot;
  if (name == "shells") {
    c.gap = bench::nested_shells_gap({0.5, 0.5, 0.5}, 0.3, 3, 6);
    return c;
  }
  if (name == "layer") {
    // A hand-made insertion output: a 6^3 hex box whose middle 2^3 hexes are the tool
    // (origin 2) and the layer of 56 hexes around them the filler (origin 3). The gap's
    // boundary is all quads, inner and outer, and read by gap_of_insertion like any output.
    gen::BoxSpec spec;
    spec.cells = {6, 6, 6};
    MeshArrays m = gen::hex_box(spec);
    auto& origin = m.cell_data["origin"];
    for (std::size_t h = 0; h < m.num_cells(); ++h) {
      std::array<double, 3> g{0, 0, 0};
      for (index_t n : m.cell(h))
        for (int k = 0; k < 3; ++k) g[k] += m.points[n][k] / 8;
      const auto within = [&](double lo, double hi) {
        return g[0] > lo && g[0] < hi && g[1] > lo && g[1] < hi && g[2] > lo && g[2] < hi;
      };
      origin.push_back(within(2.0 / 6, 4.0 / 6) ? 2 : within(1.0 / 6, 5.0 / 6) ? 3 : 0);
    }
    c.gap = bench::gap_of_insertion(m, &c.nhmd_fill);
    return c;
  }
  c.kind = name == "fig8" ? "paper-fig8" : "paper-fig11";
  const gen::Kind* kind = gen::find_kind(c.kind);
  if (!kind) {
    c.error = "no generator kind " + c.kind;
    return c;
  }
  gen::Params params;  // the kinds' defaults (seed 1), but:
  // finer: the ball's surface subdivided once more (1280 triangles). Not case-finer-tool: its
  // ball has fig11's surface (subdivisions 2, only its inside is finer), so its gap would be
  // fig11's, and its 4^3 box puts the ball within one cell of the box's faces (part 3).
  if (name == "finer") params.subdivisions = 3;
  gen::Generated g = gen::generate(*kind, params);
  c.target = std::move(g.mesh);
  c.tool = std::move(*g.tool);
  std::optional<insert::InsertResult> r = run_insertion(c, c.error, c.insert_seconds);
  if (!r) return c;
  try {
    c.gap = bench::gap_of_insertion(r->mesh, &c.nhmd_fill);
  } catch (const std::exception& e) {
    c.error = e.what();
  }
  return c;
}

void put_counters(benchmark::State& state, const std::string& label, const Gap& gap, const MeshArrays& fill) {
  const bench::Measure m = bench::measure(gap, fill);
  const double rel = m.gap_volume != 0 ? std::abs(m.volume - m.gap_volume) / std::abs(m.gap_volume) : 1;
  const bool fills = m.unmatched == 0 && m.extra == 0 && rel <= 1e-9;
  auto& k = state.counters;
  k["hex"] = static_cast<double>(m.cells[static_cast<int>(CellType::hexahedron)]);
  k["prism"] = static_cast<double>(m.cells[static_cast<int>(CellType::prism)]);
  k["pyramid"] = static_cast<double>(m.cells[static_cast<int>(CellType::pyramid)]);
  k["tet"] = static_cast<double>(m.cells[static_cast<int>(CellType::tetrahedron)]);
  k["cells"] = static_cast<double>(m.cells_3d);
  k["interior_nodes"] = static_cast<double>(m.interior_nodes);
  k["jr_min"] = m.jr_min;
  k["jr_mean"] = m.jr_mean;
  k["sj_min"] = m.sj_min;
  k["sj_mean"] = m.sj_mean;
  for (CellType t : {CellType::hexahedron, CellType::prism, CellType::pyramid, CellType::tetrahedron})
    if (m.cells[static_cast<int>(t)]) {
      const std::string n(t == CellType::hexahedron ? "hex" : t == CellType::prism ? "prism" : t == CellType::pyramid ? "pyramid" : "tet");
      k["sj_min_" + n] = m.sj_min_type[static_cast<int>(t)];
      k["sj_mean_" + n] = m.sj_mean_type[static_cast<int>(t)];
    }
  k["non_positive"] = static_cast<double>(m.non_positive);
  k["quads_as_quads"] = static_cast<double>(m.quads_as_quads);
  k["quads_split"] = static_cast<double>(m.quads_split);
  k["volume_rel_err"] = rel;
  k["fills_gap"] = fills ? 1 : 0;
  std::size_t quads = 0;
  for (CellType t : gap.boundary.cell_types) quads += t == CellType::quadrilateral;
  k["gap_quads"] = static_cast<double>(quads);
  k["gap_triangles"] = static_cast<double>(gap.boundary.num_cells() - quads);
  if (!fills)
    std::fprintf(stderr, "%s: the fill does not fill the gap: %zu boundary faces unmatched, %zu other open faces, volume %.17g against %.17g\n",
                 label.c_str(), m.unmatched, m.extra, m.volume, m.gap_volume);
}

void BM_nhmd(benchmark::State& state, const std::string& name) {
  Case& c = get_case(name);
  if (!c.error.empty()) {
    state.SkipWithError(c.error.c_str());
    return;
  }
  double insert_total = 0, insert_cpu_total = 0;
  for (auto _ : state) {
    std::string error;
    double insert_s = 0, insert_cpu = 0;
    std::optional<insert::InsertResult> r = run_insertion(c, error, insert_s, &insert_cpu);
    if (!r) {
      state.SkipWithError(error.c_str());
      return;
    }
    const double front = phase_seconds(r->report, "connect volume");
    if (front < 0) {
      state.SkipWithError("the insertion report has no 'connect volume' phase (the front)");
      return;
    }
    state.SetIterationTime(front);
    insert_total += insert_s;
    insert_cpu_total += insert_cpu;
    benchmark::DoNotOptimize(r->mesh.connectivity.data());
  }
  put_counters(state, name + "/nhmd", c.gap, c.nhmd_fill);
  state.counters["insert_s"] = benchmark::Counter(insert_total, benchmark::Counter::kAvgIterations);
  state.counters["insert_cpu_s"] = benchmark::Counter(insert_cpu_total, benchmark::Counter::kAvgIterations);
}

void BM_peer(benchmark::State& state, const std::string& name, const std::string& method,
             MeshArrays (*fill)(const Gap&, bench::FillTime*)) {
  Case& c = get_case(name);
  if (!c.error.empty()) {
    state.SkipWithError(c.error.c_str());
    return;
  }
  MeshArrays last;
  double cpu = 0;
  for (auto _ : state) {
    bench::FillTime t;
    try {
      last = fill(c.gap, &t);
    } catch (const std::exception& e) {
      state.SkipWithError(e.what());
      return;
    }
    state.SetIterationTime(t.wall);
    cpu += t.cpu;
    benchmark::DoNotOptimize(last.connectivity.data());
  }
  put_counters(state, name + "/" + method, c.gap, last);
  state.counters["cpu_s"] = benchmark::Counter(cpu, benchmark::Counter::kAvgIterations);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::AddCustomContext("nhmd_build_type", NHMD_BUILD_TYPE);
  for (const std::string name : {"shells", "layer", "fig11", "fig8", "finer"}) {
    if (name != "shells" && name != "layer")
      benchmark::RegisterBenchmark(fmt::format("gap/{}/nhmd", name).c_str(), BM_nhmd, name)
          ->UseManualTime()
          ->Iterations(3)
          ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(fmt::format("gap/{}/tetgen", name).c_str(), BM_peer, name, std::string("tetgen"), &bench::fill_tetgen)
        ->UseManualTime()
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(fmt::format("gap/{}/tetgen_q", name).c_str(), BM_peer, name, std::string("tetgen_q"),
                                 &bench::fill_tetgen_quality)
        ->UseManualTime()
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
    benchmark::RegisterBenchmark(fmt::format("gap/{}/gmsh", name).c_str(), BM_peer, name, std::string("gmsh"), &bench::fill_gmsh)
        ->UseManualTime()
        ->Iterations(3)
        ->Unit(benchmark::kMillisecond);
  }
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
