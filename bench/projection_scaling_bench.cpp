// How closest-point projection scales: n queries against m triangles should
// cost O(n log m). The surface is the built-in sample phalanx at growing
// resolution (m = 2 r (r - 1) triangles for resolution r); queries are points
// of the block around it, as projection sees them. One thread.
//
// Measured 2026-12-14 (Release, 2-core shared machine; medians of 3), ns per query:
//   see docs/benchmarks.md for the table and the fit against log m.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/sample_phalanx.hpp"

namespace {

using femesh::ClosestPointIndex;
using femesh::Vec3;

std::vector<Vec3> block_points(const femesh::TriangleSurface& s, size_t n) {
  const femesh::Bounds b = s.bounds();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  std::vector<Vec3> q(n);
  for (auto& p : q) {
    // A point on one of the 6 faces of the bounding box, like a block's
    // boundary node before projection.
    Vec3 t(u(rng), u(rng), u(rng));
    const int axis = static_cast<int>(rng() % 3);
    t[axis] = (rng() % 2) ? 1.0 : 0.0;
    p = b.min + t.cwiseProduct(b.size());
  }
  return q;
}

// Points within half a triangle of the surface, as smoothing queries are (a
// Laplacian move leaves a node off the surface by far less than an element).
std::vector<Vec3> near_points(const femesh::TriangleSurface& s, size_t n) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(0, 1);
  const auto& t0 = s.triangles[0];
  const double jitter = 0.5 * (s.points[t0[1]] - s.points[t0[0]]).norm();
  std::vector<Vec3> q(n);
  for (auto& p : q) {
    const auto& t = s.triangles[rng() % s.triangles.size()];
    double a = u(rng), b = u(rng);
    if (a + b > 1) a = 1 - a, b = 1 - b;
    p = s.points[t[0]] + a * (s.points[t[1]] - s.points[t[0]]) +
        b * (s.points[t[2]] - s.points[t[0]]) +
        jitter * Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5);
  }
  return q;
}

using QueryPoints = std::vector<Vec3> (*)(const femesh::TriangleSurface&, size_t);

// Projects `num_queries` points from `query_points` onto the sample phalanx at
// `resolution`, all of them once per iteration; reports the surface's
// triangles and the time per query.
void project_queries(benchmark::State& state, int resolution, QueryPoints query_points,
                     size_t num_queries) {
  const auto surface = femesh::make_sample_phalanx({.resolution = resolution});
  const ClosestPointIndex index(surface);
  const auto queries = query_points(surface, num_queries);
  for (auto _ : state) {
    double sum = 0;
    for (const Vec3& q : queries) sum += index.closest(q).distance_squared;
    benchmark::DoNotOptimize(sum);
  }
  state.counters["triangles"] = static_cast<double>(surface.triangles.size());
  state.counters["ns_per_query"] = benchmark::Counter(
      static_cast<double>(queries.size()),
      benchmark::Counter::kIsIterationInvariantRate | benchmark::Counter::kInvert);
}

// Fixed n = 10^5 queries near the surface, growing m (resolutions 16, 32, ...,
// 512): the smoothing iterations.
void project_near_vs_triangles(benchmark::State& state) {
  project_queries(state, static_cast<int>(state.range(0)), near_points, 100'000);
}
BENCHMARK(project_near_vs_triangles)
    ->RangeMultiplier(2)
    ->Range(16, 512)
    ->Unit(benchmark::kMillisecond);

// Fixed n = 10^5 queries on the block's faces, growing m (resolutions 16, 32,
// ..., 512): the first projection.
void project_vs_triangles(benchmark::State& state) {
  project_queries(state, static_cast<int>(state.range(0)), block_points, 100'000);
}
BENCHMARK(project_vs_triangles)->RangeMultiplier(2)->Range(16, 512)->Unit(benchmark::kMillisecond);

// Fixed m (resolution 128), growing n: linear.
void project_vs_nodes(benchmark::State& state) {
  project_queries(state, 128, block_points, static_cast<size_t>(state.range(0)));
}
BENCHMARK(project_vs_nodes)
    ->Arg(10'000)
    ->Arg(100'000)
    ->Arg(1'000'000)
    ->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
