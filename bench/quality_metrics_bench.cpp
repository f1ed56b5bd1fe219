// Every Verdict hex metric on 10^6 hexes: femesh's compute_hex_quality (all 20
// metrics, the corner determinants and the Bernstein bound, one parallel pass)
// against VTK 9.1's vtkMeshQuality computing the same 20 metrics, one metric
// per filter run as it works, on the same grid, in the same process.
//
// The mesh is io_quality_bench's: a 100 x 100 x 100 structured grid (1 030 301
// nodes) of 0.5 mm cells, nodes perturbed by up to 20 % of a cell.
//   BM_femesh_all_metrics        compute_hex_quality
//   BM_vtk_mesh_quality/<m>      vtkMeshQuality for metric m alone (m: index of kHexMetrics)
//   BM_vtk_mesh_quality_all      the 20 filter runs one after the other
//   BM_ratio                     both, timed back to back in each iteration;
//                                counter vtk_over_femesh = t(VTK) / t(femesh)
// Run: build/bench/quality_metrics_bench --benchmark_repetitions=5
//        --benchmark_report_aggregates_only=true     (medians in docs/benchmarks.md)
// Not a test: nothing here asserts a time.
#include <benchmark/benchmark.h>

#include <array>
#include <chrono>

#include "femesh/quality/hex_quality.hpp"
#include "quality/vtk_mesh_quality.hpp"
#include "support/structured_hex_grid.hpp"

namespace {

using namespace femesh;

const HexMesh& grid() {
  static const HexMesh mesh = test::structured_hex_grid(
      100, 100, 100,
      {.cell_size = 0.5, .origin = Vec3(-23.4, 11.7, 102.5), .jitter = 0.2, .seed = 1});
  return mesh;
}

vtkUnstructuredGrid* vtk_grid() {
  static const vtkSmartPointer<vtkUnstructuredGrid> g =
      test::vtk_hex_grid(grid().nodes, grid().hexes);
  return g;
}

double seconds_since(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
}

void BM_femesh_all_metrics(benchmark::State& state) {
  const HexMesh& m = grid();
  for (auto _ : state) benchmark::DoNotOptimize(compute_hex_quality(m.nodes, m.hexes));
  state.counters["hexes"] = static_cast<double>(m.hexes.size());
  state.counters["metrics"] = static_cast<double>(kHexMetrics.size());
}
BENCHMARK(BM_femesh_all_metrics)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_vtk_mesh_quality(benchmark::State& state) {
  const HexMetric metric = kHexMetrics[static_cast<size_t>(state.range(0))];
  state.SetLabel(std::string(metric_name(metric)));
  vtkUnstructuredGrid* g = vtk_grid();
  for (auto _ : state) benchmark::DoNotOptimize(test::vtk_mesh_quality(g, metric));
}
BENCHMARK(BM_vtk_mesh_quality)
    ->DenseRange(0, static_cast<int>(kHexMetrics.size()) - 1)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

double vtk_all_metrics() {
  const auto start = std::chrono::steady_clock::now();
  for (HexMetric m : kHexMetrics) benchmark::DoNotOptimize(test::vtk_mesh_quality(vtk_grid(), m));
  return seconds_since(start);
}

void BM_vtk_mesh_quality_all(benchmark::State& state) {
  for (auto _ : state) {
    const double t = vtk_all_metrics();
    state.SetIterationTime(t);
  }
  state.counters["metrics"] = static_cast<double>(kHexMetrics.size());
}
BENCHMARK(BM_vtk_mesh_quality_all)->Unit(benchmark::kMillisecond)->UseManualTime();

// Both back to back, so that the ratio sees the same load on the machine.
void BM_ratio(benchmark::State& state) {
  const HexMesh& m = grid();
  vtk_grid();
  double sum_ratio = 0.0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    benchmark::DoNotOptimize(compute_hex_quality(m.nodes, m.hexes));
    const double femesh_seconds = seconds_since(start);
    const double vtk_seconds = vtk_all_metrics();
    state.SetIterationTime(femesh_seconds + vtk_seconds);
    sum_ratio += vtk_seconds / femesh_seconds;
    state.counters["femesh_s"] = femesh_seconds;
    state.counters["vtk_s"] = vtk_seconds;
  }
  state.counters["vtk_over_femesh"] = sum_ratio / static_cast<double>(state.iterations());
}
BENCHMARK(BM_ratio)->Unit(benchmark::kMillisecond)->UseManualTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
