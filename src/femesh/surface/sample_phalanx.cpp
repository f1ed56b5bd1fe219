#include "femesh/surface/sample_phalanx.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

double smoothstep(double edge0, double edge1, double x) {
  const double t = std::clamp((x - edge0) / (edge1 - edge0), 0.0, 1.0);
  return t * t * (3.0 - 2.0 * t);
}

// Shape parameters for length 40 mm; everything scales with the length.
struct Shape {
  double half_length = 21.5;    // of the parametrisation; the cup shortens the bone
  double radius_mid = 3.4;      // shaft, mid-length
  double radius_base = 7.4;     // proximal flare
  double radius_head = 4.6;     // distal flare (the condyles add to it along y)
  double height_ratio = 0.83;   // z extent over y extent
  double cup_depth = 4.0;       // proximal end face pushed inwards
  double condyle_depth = 0.25;  // cos(2θ) amplitude at the distal end
  double bow = 0.6;             // shaft bend towards +z
};

}  // namespace

TriangleSurface make_sample_phalanx(const SamplePhalanxOptions& options) {
  if (!(std::isfinite(options.length) && options.length > 0.0)) {
    throw InputError("length", "must be a finite number of mm > 0");
  }
  if (options.resolution < 8 || options.resolution > 4096) {
    throw InputError("resolution",
                     "must be between 8 and 4096, not " + std::to_string(options.resolution));
  }
  const double s = options.length / 40.0;
  const Shape shape;
  const int around = options.resolution;
  const int rings = options.resolution - 1;
  const double pi = std::numbers::pi;

  // phi in [0, pi] runs from the proximal pole (phi = 0) to the distal pole;
  // u = -cos(phi) in [-1, 1] is the position along the axis.
  auto point = [&](double phi, double theta) {
    const double u = -std::cos(phi);
    const double sin_phi = std::max(std::sin(phi), 0.0);
    const double profile = shape.radius_mid +
                           (shape.radius_base - shape.radius_mid) * smoothstep(-0.3, -0.95, u) +
                           (shape.radius_head - shape.radius_mid) * smoothstep(0.3, 0.95, u);
    // A superellipse end: ~1 along the shaft, ~sqrt(phi) at the poles (blunt ends).
    const double cap = std::pow(std::max(1.0 - std::pow(u, 4.0), 0.0), 0.25);
    const double condyles =
        1.0 + shape.condyle_depth * smoothstep(0.4, 0.9, u) * std::cos(2.0 * theta);
    const double radius = s * profile * cap * condyles;
    const double cup = phi < 0.5 * pi ? shape.cup_depth * std::pow(1.0 - sin_phi, 2.0) : 0.0;
    const double x = s * (shape.half_length * u + cup);
    const double y = radius * std::cos(theta);
    const double z = shape.height_ratio * radius * std::sin(theta);
    const double xn = x / (s * shape.half_length);
    return Vec3(x, y, z + s * shape.bow * (1.0 - xn * xn));
  };

  TriangleSurface surface;
  surface.points.reserve(static_cast<std::size_t>(around) * rings + 2);
  surface.points.push_back(point(0.0, 0.0));  // proximal pole
  for (int j = 1; j <= rings; ++j) {
    const double phi = pi * j / (rings + 1);
    for (int i = 0; i < around; ++i) surface.points.push_back(point(phi, 2.0 * pi * i / around));
  }
  surface.points.push_back(point(pi, 0.0));  // distal pole

  // Normals outward: theta turns counter-clockwise about +x, phi runs towards
  // +x, so d/dtheta x d/dphi points out.
  const Index proximal = 0;
  const Index distal = static_cast<Index>(surface.points.size()) - 1;
  auto ring_point = [&](int j, int i) {
    return static_cast<Index>(1 + (j - 1) * around + i % around);
  };
  surface.triangles.reserve(2 * static_cast<std::size_t>(around) * rings);
  for (int i = 0; i < around; ++i) {
    surface.triangles.push_back({proximal, ring_point(1, i + 1), ring_point(1, i)});
  }
  for (int j = 1; j < rings; ++j) {
    for (int i = 0; i < around; ++i) {
      const Index a = ring_point(j, i), b = ring_point(j, i + 1);
      const Index c = ring_point(j + 1, i + 1), d = ring_point(j + 1, i);
      surface.triangles.push_back({a, b, c});
      surface.triangles.push_back({a, c, d});
    }
  }
  for (int i = 0; i < around; ++i) {
    surface.triangles.push_back({distal, ring_point(rings, i), ring_point(rings, i + 1)});
  }
  return surface;
}

}  // namespace femesh
