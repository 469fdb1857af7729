// nhmd_inside_bench: classify 1M points against a ~100k-triangle closed torus with nhmd's
// inside test (insert/inside.hpp) and with CGAL's Side_of_triangle_mesh (EPICK, AABB tree) in
// the same run. Before timing, every answer of the two is compared (any difference: exit 1).
// Prints points/s of each and the ratio; then Google Benchmark repeats the timings (the batch
// classify, which visits the points grid cell by grid cell, and nhmd point by point as CGAL).
#include <benchmark/benchmark.h>

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Side_of_triangle_mesh.h>
#include <CGAL/Surface_mesh.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <numbers>
#include <random>
#include <vector>

#include "geometry/predicates.hpp"
#include "insert/inside.hpp"

namespace {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<K::Point_3>;
using nhmd::index_t;
using nhmd::geo::Point3;
using nhmd::insert::Side;

constexpr int kAround = 320, kTube = 160;  // 2 * 320 * 160 = 102,400 triangles
constexpr std::size_t kPoints = 1'000'000;
constexpr std::uint64_t kSeed = 20261213;

struct Case {
  std::vector<Point3> points;                  // surface nodes
  std::vector<std::array<index_t, 3>> tris;    // outward
  std::vector<Point3> queries;
  Mesh mesh;
  std::unique_ptr<nhmd::insert::InsideTest> mine;
  std::unique_ptr<CGAL::Side_of_triangle_mesh<Mesh, K>> cgal;
  double mine_build_s = 0, cgal_build_s = 0;
};

double seconds_since(std::chrono::steady_clock::time_point t0) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

Case& the_case() {
  static Case c = [] {
    Case c;
    const double R = 2.0, r = 0.75;
    for (int i = 0; i < kAround; ++i)
      for (int j = 0; j < kTube; ++j) {
        const double u = 2 * std::numbers::pi * i / kAround, v = 2 * std::numbers::pi * j / kTube;
        c.points.push_back({(R + r * std::cos(v)) * std::cos(u), (R + r * std::cos(v)) * std::sin(u), r * std::sin(v)});
      }
    auto id = [](int i, int j) { return static_cast<index_t>((i % kAround) * kTube + (j % kTube)); };
    for (int i = 0; i < kAround; ++i)
      for (int j = 0; j < kTube; ++j) {
        c.tris.push_back({id(i, j), id(i + 1, j), id(i + 1, j + 1)});
        c.tris.push_back({id(i, j), id(i + 1, j + 1), id(i, j + 1)});
      }
    // Queries: uniform in the torus's box enlarged by 10%, plus 1% of them on surface nodes
    // (boundary answers) and 1% on node rays (degenerate rays through vertices).
    std::mt19937_64 rng(kSeed);
    std::uniform_real_distribution<double> ux(-2.75 * 1.1, 2.75 * 1.1), uz(-0.75 * 1.1, 0.75 * 1.1);
    std::uniform_int_distribution<std::size_t> node(0, c.points.size() - 1);
    c.queries.reserve(kPoints);
    for (std::size_t k = 0; k < kPoints; ++k) {
      if (k % 100 == 0) c.queries.push_back(c.points[node(rng)]);
      else if (k % 100 == 1) {
        const Point3 v = c.points[node(rng)];
        c.queries.push_back({ux(rng), v[1], v[2]});
      } else c.queries.push_back({ux(rng), ux(rng), uz(rng)});
    }
    auto t0 = std::chrono::steady_clock::now();
    c.mine = std::make_unique<nhmd::insert::InsideTest>(c.points, c.tris);
    c.mine_build_s = seconds_since(t0);
    std::vector<Mesh::Vertex_index> vs;
    for (const auto& p : c.points) vs.push_back(c.mesh.add_vertex(K::Point_3(p[0], p[1], p[2])));
    for (const auto& t : c.tris) c.mesh.add_face(vs[t[0]], vs[t[1]], vs[t[2]]);
    t0 = std::chrono::steady_clock::now();
    c.cgal = std::make_unique<CGAL::Side_of_triangle_mesh<Mesh, K>>(c.mesh);
    // CGAL builds its AABB tree lazily on the first query: make it part of the build time.
    (void)(*c.cgal)(K::Point_3(0, 0, 0));
    c.cgal_build_s = seconds_since(t0);
    return c;
  }();
  return c;
}

Side cgal_side(const Case& c, const Point3& p) {
  switch ((*c.cgal)(K::Point_3(p[0], p[1], p[2]))) {
    case CGAL::ON_BOUNDED_SIDE: return Side::inside;
    case CGAL::ON_BOUNDARY: return Side::boundary;
    default: return Side::outside;
  }
}

void BM_nhmd_inside(benchmark::State& state) {
  const Case& c = the_case();
  std::vector<Side> out(c.queries.size());
  for (auto _ : state) {
    c.mine->classify(c.queries, out, static_cast<unsigned>(state.range(0)));
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.queries.size()));
}
BENCHMARK(BM_nhmd_inside)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

// One point at a time in input order (InsideTest::classify(p)), as CGAL is called: without the
// batch's visit in grid-cell order.
void BM_nhmd_inside_point_by_point(benchmark::State& state) {
  const Case& c = the_case();
  std::vector<Side> out(c.queries.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.queries.size(); ++i) out[i] = c.mine->classify(c.queries[i]);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.queries.size()));
}
BENCHMARK(BM_nhmd_inside_point_by_point)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

void BM_cgal_side_of_triangle_mesh(benchmark::State& state) {
  const Case& c = the_case();
  std::vector<Side> out(c.queries.size());
  for (auto _ : state) {
    for (std::size_t i = 0; i < c.queries.size(); ++i) out[i] = cgal_side(c, c.queries[i]);
    benchmark::DoNotOptimize(out.data());
  }
  state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations() * c.queries.size()));
}
BENCHMARK(BM_cgal_side_of_triangle_mesh)->Unit(benchmark::kMillisecond)->UseRealTime()->MinTime(1.0);

}  // namespace

int main(int argc, char** argv) {
  Case& c = the_case();
  if (const char* scale = std::getenv("NHMD_INSIDE_CELL_SCALE")) {  // for tuning the grid
    c.mine = std::make_unique<nhmd::insert::InsideTest>(c.points, c.tris, std::atof(scale));
    std::printf("cell scale %s\n", scale);
  }
  std::printf("torus: %zu triangles, %zu query points (seed %llu)\n", c.tris.size(), c.queries.size(),
              static_cast<unsigned long long>(kSeed));
  std::printf("build: nhmd grid %.3f s, CGAL AABB tree %.3f s\n", c.mine_build_s, c.cgal_build_s);
  // One timed pass of each, single-threaded, with every answer compared.
  auto t0 = std::chrono::steady_clock::now();
  const std::vector<Side> mine = c.mine->classify(c.queries, 1);
  const double mine_s = seconds_since(t0);
  std::vector<Side> cgal(c.queries.size());
  t0 = std::chrono::steady_clock::now();
  for (std::size_t i = 0; i < c.queries.size(); ++i) cgal[i] = cgal_side(c, c.queries[i]);
  const double cgal_s = seconds_since(t0);
  std::size_t differ = 0, counts[3] = {0, 0, 0};
  for (std::size_t i = 0; i < mine.size(); ++i) {
    ++counts[static_cast<int>(mine[i])];
    if (mine[i] != cgal[i] && differ++ < 10) {
      const Point3& p = c.queries[i];
      std::printf("DIFFERENT at %zu (%.17g %.17g %.17g): nhmd %s, CGAL %s\n", i, p[0], p[1], p[2],
                  std::string(nhmd::insert::to_string(mine[i])).c_str(), std::string(nhmd::insert::to_string(cgal[i])).c_str());
    }
  }
  std::printf("answers: %zu inside, %zu outside, %zu boundary; %zu differ from CGAL\n", counts[1], counts[0],
              counts[2], differ);
  std::printf("single pass, 1 thread: nhmd %.0f points/s, CGAL %.0f points/s, ratio %.2f\n", mine.size() / mine_s,
              cgal.size() / cgal_s, cgal_s / mine_s);
  const auto stats = nhmd::geo::predicate_stats();
  std::printf("exact fallbacks: orient2d %llu, orient3d %llu\n", stats.orient2d_exact, stats.orient3d_exact);
  if (differ != 0) return 1;
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
