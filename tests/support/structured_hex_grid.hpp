// A structured grid of hexes for tests and benchmarks: the simplest valid
// HexMesh with every provenance array, optionally perturbed, so that quality,
// topology and file I/O can be checked and timed without meshing a surface.
#pragma once

#include <random>

#include "femesh/core/hex_mesh.hpp"

namespace femesh::test {

struct StructuredHexGridOptions {
  double cell_size = 1.0;      // edge length of an unperturbed cell
  Vec3 origin = Vec3::Zero();  // where node (0,0,0) would be unperturbed
  double jitter = 0.0;         // each coordinate moves by U(-jitter, jitter) cells
  unsigned seed = 1;           // of the jitter's std::mt19937_64
};

// nx x ny x nz cells (each >= 1).
// nodes: #(nx+1)(ny+1)(nz+1); node (i,j,k), numbered i + (nx+1) (j + (ny+1) k),
//   is at origin + cell_size * (i, j, k), plus the jitter (full 17-digit doubles).
// hexes: cell (i,j,k) at index i + nx (j + ny k), corners in VTK_HEXAHEDRON order.
// hex_block: 0 for 2 i < nx, 1 for the rest; hex_ijk: (i,j,k) in the whole grid;
// node_on_surface: 1 on the grid's boundary.
// Cost O(nx ny nz).
inline HexMesh structured_hex_grid(int nx, int ny, int nz,
                                   const StructuredHexGridOptions& options = {}) {
  HexMesh m;
  std::mt19937_64 rng(options.seed);
  std::uniform_real_distribution<double> u(-options.jitter, options.jitter);
  auto jitter = [&] { return options.jitter > 0.0 ? u(rng) : 0.0; };
  auto node = [nx, ny](int i, int j, int k) {
    return static_cast<Index>(i + (nx + 1) * (j + (ny + 1) * k));
  };
  m.nodes.reserve(static_cast<size_t>(nx + 1) * static_cast<size_t>(ny + 1) *
                  static_cast<size_t>(nz + 1));
  for (int k = 0; k <= nz; ++k) {
    for (int j = 0; j <= ny; ++j) {
      for (int i = 0; i <= nx; ++i) {
        m.nodes.push_back(options.origin +
                          options.cell_size * Vec3(i + jitter(), j + jitter(), k + jitter()));
        const bool boundary = i == 0 || j == 0 || k == 0 || i == nx || j == ny || k == nz;
        m.node_on_surface.push_back(boundary ? 1 : 0);
      }
    }
  }
  for (int k = 0; k < nz; ++k) {
    for (int j = 0; j < ny; ++j) {
      for (int i = 0; i < nx; ++i) {
        m.hexes.push_back({node(i, j, k), node(i + 1, j, k), node(i + 1, j + 1, k),
                           node(i, j + 1, k), node(i, j, k + 1), node(i + 1, j, k + 1),
                           node(i + 1, j + 1, k + 1), node(i, j + 1, k + 1)});
        m.hex_block.push_back(2 * i < nx ? 0 : 1);
        m.hex_ijk.push_back({i, j, k});
      }
    }
  }
  return m;
}

}  // namespace femesh::test
