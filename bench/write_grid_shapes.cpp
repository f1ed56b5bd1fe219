// Writes the generated shapes of the grid method's tests (torus, double
// torus, thin-walled ring, vertebra-like ring; src/femesh/surface/
// sample_shapes.hpp) as binary STL into a folder, for bench/grid_bench.sh to
// mesh with `femesh mesh --method grid` and snappyHexMesh side by side.
// Usage: write_grid_shapes OUT_DIR
#include <fmt/format.h>

#include <filesystem>

#include "femesh/io/write_surface_stl.hpp"
#include "femesh/surface/sample_shapes.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    fmt::print(stderr, "usage: write_grid_shapes OUT_DIR\n");
    return 1;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir);
  using femesh::write_surface_stl;
  write_surface_stl(dir / "torus.stl", femesh::make_torus());
  write_surface_stl(dir / "double_torus.stl", femesh::make_double_torus());
  write_surface_stl(dir / "thin_ring.stl", femesh::make_thin_ring());
  write_surface_stl(dir / "vertebra_like.stl", femesh::make_vertebra_like());
  fmt::print("wrote 4 shapes to {}\n", dir.string());
  return 0;
}
