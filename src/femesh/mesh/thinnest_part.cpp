#include "femesh/mesh/thinnest_part.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <utility>

#include "femesh/mesh/ray_surface_index.hpp"

namespace femesh {
namespace {

// The p-th percentile of the positive values, and the sample that has it
// (-1 if none is positive).
std::pair<double, std::ptrdiff_t> percentile_of(const std::vector<double>& v, double p) {
  std::vector<std::ptrdiff_t> order;
  order.reserve(v.size());
  for (size_t q = 0; q < v.size(); ++q)
    if (v[q] > 0) order.push_back(static_cast<std::ptrdiff_t>(q));
  if (order.empty()) return {0.0, -1};
  const size_t at = std::min(order.size() - 1, static_cast<size_t>(p * double(order.size())));
  std::nth_element(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(at), order.end(),
                   [&](std::ptrdiff_t a, std::ptrdiff_t b) { return v[a] < v[b]; });
  return {v[order[at]], order[at]};
}

}  // namespace

Thinness thinnest_part(const TriangleSurface& s, double percentile, int max_samples) {
  Thinness t;
  if (s.triangles.empty()) return t;
  std::vector<Vec3> normal(s.points.size(), Vec3::Zero());
  for (const Tri& tri : s.triangles) {
    const Vec3 n = (s.points[tri[1]] - s.points[tri[0]]).cross(s.points[tri[2]] - s.points[tri[0]]);
    for (Index c : tri) normal[c] += n;
  }
  const double diagonal = s.bounds().diagonal();
  const RaySurfaceIndex rays(s);
  const size_t stride = std::max<size_t>(1, s.points.size() / std::max(1, max_samples));
  const size_t samples = (s.points.size() + stride - 1) / stride;
  std::vector<double> inward(samples, 0), outward(samples, 0);
  std::vector<Vec3> inward_mid(samples, Vec3::Zero()), outward_mid(samples, Vec3::Zero());
  tbb::parallel_for(size_t{0}, samples, [&](size_t q) {
    const size_t p = q * stride;
    const double len = normal[p].norm();
    if (!(len > 0)) return;
    const Vec3 n = normal[p] / len;
    // Start a hair off the surface so the ray does not hit its own triangles.
    const double eps = 1e-6 * diagonal;
    const Vec3& x = s.points[p];
    if (auto hit = rays.first_hit(x - eps * n, x - 2 * diagonal * n)) {
      inward[q] = (hit->point - x).norm();
      inward_mid[q] = 0.5 * (hit->point + x);
    }
    if (auto hit = rays.first_hit(x + eps * n, x + 2 * diagonal * n)) {
      outward[q] = (hit->point - x).norm();
      outward_mid[q] = 0.5 * (hit->point + x);
    }
  });
  const auto [thickness, thick_sample] = percentile_of(inward, percentile);
  const auto [gap, gap_sample] = percentile_of(outward, percentile);
  t.thickness = thickness;
  t.gap = gap;
  if (thick_sample >= 0) t.thickness_at = inward_mid[thick_sample];
  if (gap_sample >= 0) t.gap_at = outward_mid[gap_sample];
  return t;
}

}  // namespace femesh
