// Benchmarks of quality, topology check and mesh file I/O on 10^6 hexes: a
// 100 x 100 x 100 structured grid (1 030 301 nodes) of 0.5 mm cells, node
// coordinates perturbed by up to 20 % of a cell (17-digit doubles), with
// block ids, (i,j,k) and surface flags, as femesh's meshes have.
//
// Measured (Release, g++ 12, Debian 12, VTK 9.1, oneTBB 2021.8; 2
// cores shared with other builds, load average 1-2; median of 5 runs, wall
// time; MB = size of the file written):
//   compute_hex_quality           0.58 s   (6 metrics then; 20 now: see below)
//   check_hex_topology            1.16 s
//   write_inp                     0.76 s   128 MB
//   write_vtu zlib level 1        2.33 s    87 MB   (6 metrics; meshio reads it as is)
//   write_vtu no compression      0.19 s   135 MB   (6 metrics)
//   write_vtu LZ4 level 1         0.22 s   118 MB   (meshio needs the python lz4 module)
//   read_hex_mesh .inp            1.98 s
//   read_hex_mesh .vtu (zlib)     1.30 s
// Under heavier load (average 4-5) the wall times were up to 1.5x longer.
// With every Verdict metric (20, plus min_corner_det and min_jacobian_bound;
// load average 4-5, median of 5):
//   compute_hex_quality           1.85 s   (0.60 s CPU on the calling thread;
//                                           bench/quality_metrics_bench.cpp)
//   write_vtu zlib level 1        6.51 s   199 MB
//   write_vtu no compression      0.31 s   255 MB   <- default
//   write_vtu LZ4 level 1         0.51 s   238 MB
//   read_hex_mesh .vtu (none)     1.81 s
// Run: build/bench/io_quality_bench [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <array>
#include <filesystem>

#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/io/write_inp.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "support/structured_hex_grid.hpp"

namespace {

using namespace femesh;

constexpr int kCells = 100;

// Eight blocks of 50 x 50 x 50 cells, (i,j,k) within the block.
const HexMesh& grid() {
  static const HexMesh mesh = [] {
    HexMesh m = test::structured_hex_grid(
        kCells, kCells, kCells,
        {.cell_size = 0.5, .origin = Vec3(-23.4, 11.7, 102.5), .jitter = 0.2, .seed = 1});
    for (size_t h = 0; h < m.hexes.size(); ++h) {
      std::array<Index, 3>& ijk = m.hex_ijk[h];
      m.hex_block[h] = ijk[0] / 50 + 2 * (ijk[1] / 50) + 4 * (ijk[2] / 50);
      for (Index& c : ijk) c %= 50;
    }
    return m;
  }();
  return mesh;
}

const HexQuality& quality() {
  static const HexQuality q = compute_hex_quality(grid().nodes, grid().hexes);
  return q;
}

std::filesystem::path temp_file(const char* name) {
  return std::filesystem::temp_directory_path() / name;
}

void report_size(benchmark::State& state, const std::filesystem::path& path) {
  state.counters["MB"] = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
  state.counters["hexes"] = static_cast<double>(grid().hexes.size());
}

void BM_compute_hex_quality(benchmark::State& state) {
  const HexMesh& m = grid();
  for (auto _ : state) benchmark::DoNotOptimize(compute_hex_quality(m.nodes, m.hexes));
  state.counters["hexes"] = static_cast<double>(m.hexes.size());
}
BENCHMARK(BM_compute_hex_quality)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_check_hex_topology(benchmark::State& state) {
  const HexMesh& m = grid();
  for (auto _ : state) benchmark::DoNotOptimize(check_hex_topology(m));
}
BENCHMARK(BM_check_hex_topology)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_write_inp(benchmark::State& state) {
  const auto path = temp_file("femesh-bench.inp");
  for (auto _ : state) write_inp(path, grid(), {.heading = "io_quality_bench"});
  report_size(state, path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_write_inp)->Unit(benchmark::kMillisecond)->UseRealTime();

// Argument: 0 = zlib level 1 (the default), 1 = none, 2 = LZ4 level 1.
void BM_write_vtu(benchmark::State& state) {
  const VtuCompression c = state.range(0) == 0   ? VtuCompression::zlib
                           : state.range(0) == 1 ? VtuCompression::none
                                                 : VtuCompression::lz4;
  state.SetLabel(c == VtuCompression::zlib   ? "zlib-1"
                 : c == VtuCompression::none ? "none"
                                             : "lz4-1");
  const auto path = temp_file("femesh-bench.vtu");
  const HexQuality& q = quality();
  for (auto _ : state) write_vtu(path, grid(), &q, {.compression = c, .compression_level = 1});
  report_size(state, path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_write_vtu)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_read_inp(benchmark::State& state) {
  const auto path = temp_file("femesh-bench-read.inp");
  write_inp(path, grid());
  for (auto _ : state) benchmark::DoNotOptimize(read_hex_mesh(path));
  report_size(state, path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_read_inp)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_read_vtu(benchmark::State& state) {
  const auto path = temp_file("femesh-bench-read.vtu");
  write_vtu(path, grid(), &quality());
  for (auto _ : state) benchmark::DoNotOptimize(read_hex_mesh(path));
  report_size(state, path);
  std::filesystem::remove(path);
}
BENCHMARK(BM_read_vtu)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
