// Is editing interactive? An edit (move one block vertex) followed by a full
// rebuild of a ~10^5-hex multiblock mesh of the phalanx (project, smooth,
// interpolate, untangle, quality), and edit + check of a 1000-block structure.
// Targets (issue 3): rebuild under 0.5 s; 1000 blocks in milliseconds.
// Figures: docs/benchmarks.md. Data: $FEMESH_SHARED_DATA, else ../shared/data.
#include <benchmark/benchmark.h>

#include <cstdlib>
#include <filesystem>

#include "femesh/blocks/apply_edit.hpp"
#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/fit_block.hpp"
#include "femesh/mesh/generate_multiblock_mesh.hpp"
#include "femesh/mesh/untangle_hexes.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/read_surface.hpp"

namespace {

using namespace femesh;

std::filesystem::path shared_data() {
  if (const char* env = std::getenv("FEMESH_SHARED_DATA")) return env;
  return std::filesystem::path(__FILE__).parent_path() / "../../shared/data";
}

// The phalanx's oriented block split in three along its long axis, seeded at h.
BlockStructure three_blocks(const TriangleSurface& surface, double h) {
  const FittedBlock fitted = fit_block(surface, {.alignment = BlockAlignment::principal});
  BlockStructure s;
  Block b;
  for (int c = 0; c < 8; ++c) b.vertices[c] = s.add_vertex({fitted.corners[c], false});
  const BlockId first = s.add_block(b);
  int axis = 0;
  for (int a = 1; a < 3; ++a)
    if (fitted.extent[a] > fitted.extent[axis]) axis = a;
  s = apply(s, SplitBlock{first, axis, std::nullopt, 1.0 / 3.0});
  s = apply(s, SplitBlock{BlockId{static_cast<std::int32_t>(s.blocks.size() - 1)}, axis,
                          std::nullopt, 0.5});
  return apply(s, SetDivisions{AllChains{}, std::nullopt, h});
}

void edit_and_rebuild(benchmark::State& state) {
  const auto path = shared_data() / "surfaces" / "phalanx_index_proximal.vtp";
  if (!std::filesystem::exists(path)) {
    state.SkipWithError("shared data absent");
    return;
  }
  const LoadedSurface loaded = read_surface(path, {.scale = 1000.0});
  const ClosestPointIndex index(loaded.surface);
  const SurfaceConstraint surface{loaded.surface, index};
  BlockStructure s = three_blocks(loaded.surface, 0.38);  // 101 088 hexes
  Index hexes = 0;
  double step = 0.01;
  for (auto _ : state) {
    s = apply(s, MoveVertex{VertexId{0}, Vec3(step, 0, 0), std::nullopt});
    step = -step;  // back and forth: every iteration is a real edit
    PhaseLog log;
    MultiblockMesh mb = generate_multiblock_mesh(s, &surface, {}, log);
    untangle_hexes(mb.mesh, &surface);
    const HexQuality q = compute_hex_quality(mb.mesh.nodes, mb.mesh.hexes);
    benchmark::DoNotOptimize(q.min_corner_det.data());
    hexes = mb.mesh.num_hexes();
  }
  state.counters["hexes"] = static_cast<double>(hexes);
}
BENCHMARK(edit_and_rebuild)->Unit(benchmark::kMillisecond)->UseRealTime();  // wall: TBB threads

// A 10 x 10 x 10 grid of blocks: move an interior vertex and check.
void edit_and_check_1000_blocks(benchmark::State& state) {
  BlockStructure s;
  const int n = 10;
  std::vector<VertexId> v;
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) v.push_back(s.add_vertex({Vec3(i, j, k), false}));
  auto id = [&](int i, int j, int k) { return v[i + (n + 1) * (j + (n + 1) * k)]; };
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        Block b;
        for (int c = 0; c < 8; ++c) {
          const auto& uvw = hex::kCornerUvw[c];
          b.vertices[c] = id(i + uvw[0], j + uvw[1], k + uvw[2]);
        }
        s.add_block(b);
      }
  s = apply(s, SetDivisions{AllChains{}, 4, std::nullopt});
  double step = 0.1;
  for (auto _ : state) {
    s = apply(s, MoveVertex{id(5, 5, 5), Vec3(step, 0, 0), std::nullopt});
    step = -step;
    benchmark::DoNotOptimize(check_block_structure(s).size());
  }
}
BENCHMARK(edit_and_check_1000_blocks)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
