#include "femesh/mesh/thinnest_part.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>

#include "femesh/mesh/ray_surface_index.hpp"

namespace femesh {
namespace {

double percentile_of(std::vector<double> v, double p) {
  v.erase(std::remove_if(v.begin(), v.end(), [](double x) { return !(x > 0); }), v.end());
  if (v.empty()) return 0;
  const size_t at = std::min(v.size() - 1, static_cast<size_t>(p * double(v.size())));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(at), v.end());
  return v[at];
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
  tbb::parallel_for(size_t{0}, samples, [&](size_t q) {
    const size_t p = q * stride;
    const double len = normal[p].norm();
    if (!(len > 0)) return;
    const Vec3 n = normal[p] / len;
    // Start a hair off the surface so the ray does not hit its own triangles.
    const double eps = 1e-6 * diagonal;
    const Vec3& x = s.points[p];
    if (auto hit = rays.first_hit(x - eps * n, x - 2 * diagonal * n))
      inward[q] = (hit->point - x).norm();
    if (auto hit = rays.first_hit(x + eps * n, x + 2 * diagonal * n))
      outward[q] = (hit->point - x).norm();
  });
  t.thickness = percentile_of(inward, percentile);
  t.gap = percentile_of(outward, percentile);
  return t;
}

}  // namespace femesh
