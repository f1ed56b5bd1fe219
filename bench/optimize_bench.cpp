// Mesh optimization (optimize_hexes) of a ~10^5-hex bone mesh: the phalanx
// meshed by mesh_surface (node-wise untangling included) with the block
// axis-aligned (element size 0.45 mm: 99 360 hexes) or oriented (0.38 mm:
// 101 088 hexes), then optimized with the defaults, surface nodes sliding.
// Target (issue 4): under 10 s. Wall time (TBB threads), the mesh copied
// outside the timing. Counters: invalid hexes (a Bernstein coefficient of
// det J <= 0) and the minimum and mean scaled Jacobian, before and after.
// Run: optimize_bench --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// Figures: docs/benchmarks.md. Data: $FEMESH_SHARED_DATA, else ../shared/data.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/optimize_hexes.hpp"
#include "femesh/surface/read_surface.hpp"

namespace {

using namespace femesh;

std::filesystem::path shared_data() {
  if (const char* env = std::getenv("FEMESH_SHARED_DATA")) return env;
  return std::filesystem::path(__FILE__).parent_path() / "../../shared/data";
}

void optimize_phalanx(benchmark::State& state) {
  const auto path = shared_data() / "surfaces" / "phalanx_index_proximal.vtp";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("shared data absent");
    return;
  }
  const bool oriented = state.range(0) != 0;
  const LoadedSurface loaded = read_surface(path, {.scale = 1000.0});
  MeshSurfaceOptions options;
  options.block.alignment = oriented ? BlockAlignment::principal : BlockAlignment::axes;
  options.seeds.element_size = oriented ? 0.38 : 0.45;
  // The mesh as the node-wise untangling leaves it: the pipeline's own
  // optimization and boundary layer would leave this one nothing to do.
  options.meshing.optimize = false;
  options.meshing.boundary_layer = false;
  PhaseLog log;
  const MeshSurfaceResult meshed = mesh_surface(loaded.surface, options, log);
  const ClosestPointIndex index(loaded.surface);
  const SurfaceConstraint surface{loaded.surface, index};
  OptimizeReport report;
  for (auto _ : state) {
    state.PauseTiming();
    HexMesh mesh = meshed.mesh;
    state.ResumeTiming();
    report = optimize_hexes(mesh, &surface, {});
    benchmark::DoNotOptimize(mesh.nodes.data());
  }
  state.counters["hexes"] = static_cast<double>(meshed.mesh.num_hexes());
  state.counters["invalid_before"] = static_cast<double>(report.invalid_before);
  state.counters["invalid_after"] = static_cast<double>(report.invalid_after);
  state.counters["min_sj_before"] = report.min_scaled_jacobian_before;
  state.counters["min_sj_after"] = report.min_scaled_jacobian_after;
  state.counters["mean_sj_before"] = report.mean_scaled_jacobian_before;
  state.counters["mean_sj_after"] = report.mean_scaled_jacobian_after;
  state.counters["work"] = report.hex_evaluations / static_cast<double>(meshed.mesh.num_hexes());
}
BENCHMARK(optimize_phalanx)
    ->ArgName("oriented")
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kSecond)
    ->Iterations(1)
    ->UseRealTime();  // wall: TBB threads

}  // namespace

BENCHMARK_MAIN();
