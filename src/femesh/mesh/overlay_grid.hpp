// The overlay grid of the grid method: a Cartesian grid of cubes along the
// surface's principal axes (or x, y, z; fit_block's frame) that covers the
// surface with one empty cell to spare on every side, and which of its cells
// are inside the surface.
//
// Inside test: ray parity, robustly. Along every grid line through cell
// centres, in each of the three axis directions, the crossings of the surface
// (RaySurfaceIndex) are collected once and each cell centre on the line is
// inside if an odd number of them lie before it; a cell is kept if at least
// two of its three lines say so. A line that grazes an edge or passes through
// a vertex (counted once where it should be twice, or the reverse) is
// outvoted by the two other directions; a small hole in the surface spoils
// only the lines through it. Cost: 3 (I J + J K + K I) segment queries, each
// O(log #T) per crossing, parallel over lines.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "femesh/blocks/fit_block.hpp"
#include "femesh/core/types.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct OverlayGrid {
  Vec3 origin = Vec3::Zero();    // node (0, 0, 0)
  Mat3 axes = Mat3::Identity();  // columns: the grid's unit u, v, w directions (right-handed)
  double h = 1;                  // cell size
  std::array<Index, 3> cells{};  // along u, v, w
  BlockAlignment alignment = BlockAlignment::axes;

  Vec3 node_point(Index i, Index j, Index k) const {
    return origin + axes * (h * Vec3(double(i), double(j), double(k)));
  }
  Vec3 cell_centre(Index i, Index j, Index k) const {
    return origin + axes * (h * Vec3(i + 0.5, j + 0.5, k + 0.5));
  }
  std::int64_t num_cells() const { return std::int64_t(cells[0]) * cells[1] * cells[2]; }
  std::int64_t cell(Index i, Index j, Index k) const {
    return i + std::int64_t(cells[0]) * (j + std::int64_t(cells[1]) * k);
  }
};

// A grid of cells of size h around the surface in the frame fit_block chooses
// for `alignment`. Throws InputError if h is not positive or the grid would
// have more than max_cells cells.
OverlayGrid make_overlay_grid(const TriangleSurface& surface, double h, BlockAlignment alignment,
                              std::int64_t max_cells);

// Per cell (OverlayGrid::cell): 1 if its centre is inside the surface.
std::vector<std::uint8_t> cells_inside(const OverlayGrid& grid, const TriangleSurface& surface);

}  // namespace femesh
