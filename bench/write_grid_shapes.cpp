// Writes the surfaces of bench/grid_bench.sh as binary STL into a folder, for
// `femesh mesh --method grid` and snappyHexMesh to mesh side by side: the
// generated shapes of the grid method's tests (torus, double torus,
// thin-walled ring, vertebra-like ring; src/femesh/surface/sample_shapes.hpp)
// and any surface files given, each read and cleaned as `femesh mesh` reads
// it (read_surface: welded, polygons split, degenerate triangles dropped) and
// scaled, and an open one capped (surface/cap_holes, as the grid method caps
// it: snappyHexMesh would leak through a hole), so both meshers get the very
// triangles femesh meshes.
// Usage: write_grid_shapes OUT_DIR [SURFACE SCALE]...
#include <fmt/format.h>

#include <exception>
#include <filesystem>
#include <string>

#include "femesh/io/write_surface_stl.hpp"
#include "femesh/surface/cap_holes.hpp"
#include "femesh/surface/read_surface.hpp"
#include "femesh/surface/sample_shapes.hpp"

int main(int argc, char** argv) {
  if (argc < 2 || argc % 2 != 0) {
    fmt::print(stderr, "usage: write_grid_shapes OUT_DIR [SURFACE SCALE]...\n");
    return 1;
  }
  try {
    const std::filesystem::path dir = argv[1];
    std::filesystem::create_directories(dir);
    using femesh::write_surface_stl;
    write_surface_stl(dir / "torus.stl", femesh::make_torus());
    write_surface_stl(dir / "double_torus.stl", femesh::make_double_torus());
    write_surface_stl(dir / "thin_ring.stl", femesh::make_thin_ring());
    write_surface_stl(dir / "vertebra_like.stl", femesh::make_vertebra_like());
    int written = 4;
    for (int a = 2; a + 1 < argc; a += 2) {
      const std::filesystem::path in = argv[a];
      const double scale = std::stod(argv[a + 1]);
      femesh::TriangleSurface s = femesh::read_surface(in, {.scale = scale}).surface;
      femesh::cap_holes(s);
      write_surface_stl(dir / (in.stem().string() + ".stl"), s);
      ++written;
    }
    fmt::print("wrote {} surfaces to {}\n", written, dir.string());
  } catch (const std::exception& e) {
    fmt::print(stderr, "write_grid_shapes: {}\n", e.what());
    return 1;
  }
  return 0;
}
