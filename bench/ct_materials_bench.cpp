// CT materials at scale: 10^6 hexes over a 512^3 image (512 MB of float HU,
// held once), by the exact voxel method and by Gauss integration (3^3
// points), wall time, median of 3 repetitions. The peer is IA-FEMesh's
// approach measured in the same run: the mean of the voxels in each
// element's axis-aligned bounding box (no point-in-hex test), so the ratio
// says what exactness costs. Target (the issue): under 10 s for each method
// on this 2-core machine.
//
// Run: build-*/ct_materials_bench --benchmark_repetitions=3
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>
#include <tbb/parallel_for.h>

#include "femesh/image/sample_elements.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

constexpr Index kImage = 512;
constexpr int kCells = 100;  // 10^6 hexes

const CtImage& image() {
  static const CtImage im = [] {
    CtImage c;
    c.dims = {kImage, kImage, kImage};
    c.spacing = Vec3(0.4, 0.4, 0.5);
    c.origin = Vec3(-100, -120, 30);
    c.values.resize(static_cast<size_t>(c.num_voxels()));
    tbb::parallel_for(Index{0}, kImage, [&](Index k) {
      for (Index j = 0; j < kImage; ++j)
        for (Index i = 0; i < kImage; ++i)
          c.values[c.linear_index(i, j, k)] =
              static_cast<float>(((i * 7 + j * 13 + k * 3) % 1500) - 200);
    });
    return c;
  }();
  return im;
}

// A jittered grid filling the image's box (minus a margin).
const HexMesh& mesh() {
  static const HexMesh m = [] {
    const CtImage& im = image();
    const double cell = (kImage - 2.0) / kCells;  // in voxels
    HexMesh g = test::structured_hex_grid(kCells, kCells, kCells, {.jitter = 0.2, .seed = 3});
    for (Vec3& p : g.nodes) p = im.index_to_physical(Vec3::Constant(0.5) + cell * p);
    return g;
  }();
  return m;
}

DensityModulus law() {
  DensityModulus dm;
  dm.calibration = {.alpha = 0.0, .beta = 0.0008};
  return dm;
}

void run(benchmark::State& state, SamplingMethod method) {
  const CtImage& im = image();
  const HexMesh& m = mesh();
  for (auto _ : state) {
    const ElementCtValues v = sample_elements(m, im, law(), {.method = method});
    benchmark::DoNotOptimize(v.modulus.data());
  }
  state.counters["hexes"] = static_cast<double>(m.num_hexes());
}

void BM_VoxelMean(benchmark::State& s) { run(s, SamplingMethod::voxel_mean); }
void BM_VoxelMedian(benchmark::State& s) { run(s, SamplingMethod::voxel_median); }
void BM_GaussHu(benchmark::State& s) { run(s, SamplingMethod::gauss_hu); }
void BM_GaussModulus(benchmark::State& s) { run(s, SamplingMethod::gauss_modulus); }

// The peer: mean over each element's bounding box of voxels (IA-FEMesh).
void BM_PeerBoundingBoxMean(benchmark::State& state) {
  const CtImage& im = image();
  const HexMesh& m = mesh();
  std::vector<double> hu(m.hexes.size());
  for (auto _ : state) {
    tbb::parallel_for(size_t{0}, m.hexes.size(), [&](size_t h) {
      Vec3 lo = Vec3::Constant(1e300), hi = -lo;
      for (Index n : m.hexes[h]) {
        const Vec3 u = im.physical_to_index(m.nodes[n]);
        lo = lo.cwiseMin(u);
        hi = hi.cwiseMax(u);
      }
      double sum = 0;
      std::int64_t count = 0;
      for (Index k = Index(std::ceil(lo[2])); k <= Index(std::floor(hi[2])); ++k)
        for (Index j = Index(std::ceil(lo[1])); j <= Index(std::floor(hi[1])); ++j)
          for (Index i = Index(std::ceil(lo[0])); i <= Index(std::floor(hi[0])); ++i) {
            sum += im.at(i, j, k);
            ++count;
          }
      hu[h] = count > 0 ? sum / count : 0.0;
    });
    benchmark::DoNotOptimize(hu.data());
  }
}

BENCHMARK(BM_PeerBoundingBoxMean)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_VoxelMean)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_VoxelMedian)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_GaussHu)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);
BENCHMARK(BM_GaussModulus)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace
}  // namespace femesh

BENCHMARK_MAIN();
