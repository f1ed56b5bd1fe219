#include "femesh/mesh/overlay_grid.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "femesh/core/error.hpp"
#include "femesh/mesh/ray_surface_index.hpp"

namespace femesh {

OverlayGrid make_overlay_grid(const TriangleSurface& surface, double h, BlockAlignment alignment,
                              std::int64_t max_cells) {
  if (!(h > 0) || !std::isfinite(h)) {
    throw InputError("--element-size", fmt::format("must be positive, not {}", h));
  }
  const FittedBlock block = fit_block(surface, {.alignment = alignment});
  OverlayGrid g;
  g.h = h;
  g.alignment = block.alignment;
  // The block's corners are right-handed in hex order: 0 -> 1 is u, 0 -> 3 v, 0 -> 4 w.
  const Vec3 c0 = block.corners[0];
  const Vec3 ends[3] = {block.corners[1], block.corners[3], block.corners[4]};
  Vec3 extent;
  for (int a = 0; a < 3; ++a) {
    const Vec3 d = ends[a] - c0;
    extent[a] = d.norm();
    g.axes.col(a) = extent[a] > 0 ? Vec3(d / extent[a]) : Vec3(Mat3::Identity().col(a));
  }
  if (g.axes.determinant() < 0) g.axes.col(2) = -g.axes.col(2);
  // Project the points on the axes for the exact extent in this frame.
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::infinity()), hi = -lo;
  for (const Vec3& p : surface.points) {
    const Vec3 q = g.axes.transpose() * p;
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  Vec3 start;
  for (int a = 0; a < 3; ++a) {
    // One empty cell beyond the surface on each side, the surface centred.
    const double span = hi[a] - lo[a];
    const Index n = static_cast<Index>(std::ceil(span / h - 1e-9)) + 2;
    g.cells[a] = std::max<Index>(n, 3);
    start[a] = 0.5 * (lo[a] + hi[a]) - 0.5 * h * g.cells[a];
  }
  g.origin = g.axes * start;
  if (g.num_cells() > max_cells) {
    throw InputError("--element-size",
                     fmt::format("{} gives an overlay grid of {} x {} x {} = {} cells, over the "
                                 "limit of {}; use a larger size or raise --max-elements",
                                 h, g.cells[0], g.cells[1], g.cells[2], g.num_cells(), max_cells));
  }
  return g;
}

std::vector<std::uint8_t> cells_inside(const OverlayGrid& g, const TriangleSurface& surface) {
  const RaySurfaceIndex rays(surface);
  std::vector<std::uint8_t> votes(static_cast<size_t>(g.num_cells()), 0);
  for (int a = 0; a < 3; ++a) {
    const int b = (a + 1) % 3, c = (a + 2) % 3;
    const Index n = g.cells[a];
    const Index lines = g.cells[b] * g.cells[c];
    tbb::parallel_for(Index{0}, lines, [&](Index line) {
      std::array<Index, 3> ijk{};
      ijk[b] = line % g.cells[b];
      ijk[c] = line / g.cells[b];
      // The line through the centres, from one cell before the grid to one after.
      ijk[a] = 0;
      const Vec3 dir = g.axes.col(a);
      const Vec3 first = g.cell_centre(ijk[0], ijk[1], ijk[2]);
      const Vec3 from = first - g.h * dir;
      const double length = (n + 1) * g.h;
      const Vec3 to = from + length * dir;
      // Every crossing along it, as a distance from `from`. A crossing through
      // a shared edge is found once: the search resumes just beyond each hit.
      std::vector<double> at;
      const double step = 1e-9 * length;
      double s = 0;
      while (s < length) {
        const auto hit = rays.first_hit(from + s * dir, to);
        if (!hit) break;
        const double d = (hit->point - from).dot(dir);
        at.push_back(d);
        s = std::max(d, s) + step;
      }
      size_t crossed = 0;
      for (Index q = 0; q < n; ++q) {
        const double centre = (q + 1) * g.h;
        while (crossed < at.size() && at[crossed] < centre) ++crossed;
        if (crossed % 2 == 1) {
          ijk[a] = q;
          // Lines of one direction never share a cell: no race on votes.
          ++votes[static_cast<size_t>(g.cell(ijk[0], ijk[1], ijk[2]))];
        }
      }
    });
  }
  for (std::uint8_t& v : votes) v = v >= 2 ? 1 : 0;
  return votes;
}

}  // namespace femesh
