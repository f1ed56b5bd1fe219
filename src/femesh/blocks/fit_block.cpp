#include "femesh/blocks/fit_block.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <cmath>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// Principal axes of the surface as a thin shell: eigenvectors of the
// covariance of the area distribution. For a triangle with vertices a, b, c the
// second moment about its centroid-free origin is area/12 * (sum x x^T + 9 g g^T)
// with g the centroid (exact integral of x x^T over a flat triangle).
Mat3 principal_axes(const TriangleSurface& s) {
  double area_sum = 0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (const Tri& t : s.triangles) {
    const Vec3& a = s.points[t[0]];
    const Vec3& b = s.points[t[1]];
    const Vec3& c = s.points[t[2]];
    const double area = 0.5 * (b - a).cross(c - a).norm();
    const Vec3 g = (a + b + c) / 3.0;
    area_sum += area;
    first += area * g;
    second += area / 12.0 *
              (a * a.transpose() + b * b.transpose() + c * c.transpose() + 9.0 * g * g.transpose());
  }
  if (area_sum <= 0) return Mat3::Identity();
  const Vec3 mean = first / area_sum;
  const Mat3 cov = second / area_sum - mean * mean.transpose();
  Eigen::SelfAdjointEigenSolver<Mat3> eig(cov);
  Mat3 axes = eig.eigenvectors();
  // Order the axes so that each is the one closest to x, y, z in turn (greedy),
  // and point each into the positive half of that coordinate.
  Mat3 ordered;
  std::array<bool, 3> used{false, false, false};
  for (int coord = 0; coord < 3; ++coord) {
    int best = -1;
    for (int k = 0; k < 3; ++k) {
      if (!used[k] && (best < 0 || std::abs(axes(coord, k)) > std::abs(axes(coord, best))))
        best = k;
    }
    used[best] = true;
    Vec3 a = axes.col(best);
    if (a[coord] < 0) a = -a;
    ordered.col(coord) = a;
  }
  if (ordered.determinant() < 0) ordered.col(2) = -ordered.col(2);
  return ordered;
}

// The surface's bounds in the frame of `axes` (columns), grown by padding.
Bounds local_bounds(const TriangleSurface& surface, const Mat3& axes, double padding) {
  Bounds local;
  for (const Tri& t : surface.triangles) {
    for (Index v : t) local.add(axes.transpose() * surface.points[v]);
  }
  local.min.array() -= padding;
  local.max.array() += padding;
  return local;
}

double volume(const Bounds& b) {
  const Vec3 s = b.size();
  return s.x() * s.y() * s.z();
}

}  // namespace

const char* alignment_name(BlockAlignment a) {
  switch (a) {
    case BlockAlignment::tighter:
      return "tighter";
    case BlockAlignment::axes:
      return "axes";
    case BlockAlignment::principal:
      return "principal";
  }
  return "?";
}

FittedBlock fit_block(const TriangleSurface& surface, const FitBlockOptions& options) {
  if (surface.triangles.empty()) throw InputError("surface", "has no triangles to fit a block to");
  if (!(options.padding >= 0) || !std::isfinite(options.padding)) {
    throw InputError("--padding", "must be a finite distance >= 0");
  }
  FittedBlock block;
  block.alignment = options.alignment == BlockAlignment::principal ? BlockAlignment::principal
                                                                   : BlockAlignment::axes;
  block.axes =
      block.alignment == BlockAlignment::principal ? principal_axes(surface) : Mat3::Identity();
  Bounds local = local_bounds(surface, block.axes, options.padding);
  if (options.alignment == BlockAlignment::tighter) {
    const Mat3 principal = principal_axes(surface);
    const Bounds oriented = local_bounds(surface, principal, options.padding);
    if (volume(oriented) < (1.0 - kTighterBy) * volume(local)) {
      block.alignment = BlockAlignment::principal;
      block.axes = principal;
      local = oriented;
    }
  }
  block.extent = local.size();
  // A flat surface (one triangle, a sheet) bounds no volume: say so, rather
  // than let the seeds fail on a zero-length block edge.
  const double diagonal = block.extent.norm();
  if (!(block.extent.minCoeff() > 1e-9 * diagonal)) {
    throw InputError(
        "surface",
        fmt::format("is flat ({} triangles spanning {:.3g} x {:.3g} x {:.3g}): it "
                    "encloses no volume to mesh; a closed surface is needed",
                    surface.triangles.size(), block.extent[0], block.extent[1], block.extent[2]));
  }
  for (int c = 0; c < 8; ++c) {
    Vec3 p;
    for (int a = 0; a < 3; ++a) p[a] = hex::kCornerUvw[c][a] ? local.max[a] : local.min[a];
    block.corners[c] = block.axes * p;
  }
  return block;
}

}  // namespace femesh
