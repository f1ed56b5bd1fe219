#include "femesh/surface/sample_shapes.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "femesh/core/error.hpp"
#include "femesh/surface/implicit_surface.hpp"

namespace femesh {
namespace {

void check_positive(double x, const char* name) {
  if (!(std::isfinite(x) && x > 0)) throw InputError(name, "must be a finite number > 0");
}

// A closed surface of revolution about z of the closed profile curve
// (rho(t), z(t)), t in [0, 2 pi), traversed counter-clockwise in the (rho, z)
// half-plane; n_profile points on it, n_around around the axis.
template <class Profile>
TriangleSurface revolve(Profile profile, int n_profile, int n_around) {
  TriangleSurface s;
  const double pi = std::numbers::pi;
  for (int a = 0; a < n_around; ++a) {
    const double phi = 2 * pi * a / n_around;
    for (int t = 0; t < n_profile; ++t) {
      const auto [rho, z] = profile(2 * pi * t / n_profile);
      s.points.emplace_back(rho * std::cos(phi), rho * std::sin(phi), z);
    }
  }
  auto at = [&](int a, int t) { return Index((a % n_around) * n_profile + (t % n_profile)); };
  for (int a = 0; a < n_around; ++a)
    for (int t = 0; t < n_profile; ++t) {
      // Outward: the profile runs counter-clockwise in (rho, z), phi increases.
      const Index p00 = at(a, t), p10 = at(a + 1, t), p01 = at(a, t + 1), p11 = at(a + 1, t + 1);
      s.triangles.push_back({p00, p11, p01});
      s.triangles.push_back({p00, p10, p11});
    }
  return s;
}

double torus_distance(const Vec3& x, const Vec3& centre, double R, double r) {
  const Vec3 d = x - centre;
  const double q = std::hypot(d[0], d[1]) - R;
  return std::hypot(q, d[2]) - r;
}

// Polynomial smooth minimum (Quilez): the union of two fields, rounded over k.
double smooth_min(double a, double b, double k) {
  const double h = std::clamp(0.5 + 0.5 * (b - a) / k, 0.0, 1.0);
  return b + (a - b) * h - k * h * (1 - h);
}

double ellipsoid(const Vec3& x, const Vec3& c, const Vec3& radii) {
  const Vec3 q = (x - c).cwiseQuotient(radii);
  // An approximate distance: exact on the axes' ends, good enough for a level set.
  return (q.norm() - 1) * radii.minCoeff();
}

}  // namespace

TriangleSurface make_torus(double R, double r, int resolution) {
  check_positive(R, "R");
  check_positive(r, "r");
  if (r >= R) throw InputError("r", "must be smaller than R (a ring torus)");
  if (resolution < 8) throw InputError("resolution", "must be at least 8");
  return revolve(
      [&](double t) {
        return std::pair{R + r * std::cos(t), r * std::sin(t)};
      },
      resolution, 2 * resolution);
}

TriangleSurface make_thin_ring(double R, double wall, double height, int resolution) {
  check_positive(R, "R");
  check_positive(wall, "wall");
  check_positive(height, "height");
  if (wall >= R) throw InputError("wall", "must be thinner than the ring's radius");
  if (resolution < 8) throw InputError("resolution", "must be at least 8");
  const double a = wall / 2, b = height / 2;
  auto sgn_pow = [](double c) { return std::copysign(std::sqrt(std::abs(c)), c); };
  return revolve(
      [&](double t) {
        return std::pair{R + a * sgn_pow(std::cos(t)), b * sgn_pow(std::sin(t))};
      },
      resolution, 2 * resolution);
}

TriangleSurface make_double_torus(double R, double r, double h) {
  check_positive(R, "R");
  check_positive(r, "r");
  check_positive(h, "h");
  if (r >= R / 2) throw InputError("r", "must be under R / 2 (two holes side by side)");
  const double c = R + 0.5 * r;  // the centres at +-c: the tubes overlap around x = 0
  const Vec3 left(-c, 0, 0), right(c, 0, 0);
  auto f = [&](const Vec3& x) {
    return smooth_min(torus_distance(x, left, R, r), torus_distance(x, right, R, r), 0.5 * r);
  };
  Bounds box;
  box.add(Vec3(-c - R - r - 2 * h, -R - r - 2 * h, -r - 2 * h));
  box.add(Vec3(c + R + r + 2 * h, R + r + 2 * h, r + 2 * h));
  return triangulate_implicit(f, box, h);
}

TriangleSurface make_vertebra_like(double h) {
  check_positive(h, "h");
  auto f = [](const Vec3& x) {
    // The body: a flattened, rounded cylinder in front of the foramen.
    const Vec3 body_c(0, -14, 0);
    const double body = std::max(std::hypot((x[0] - body_c[0]) / 1.25, x[1] - body_c[1]) - 10.0,
                                 std::abs(x[2]) - 11.0);
    // The arch: a torus-like ring around the foramen (centre y = 4), flattened in z.
    const double rho = std::hypot(x[0] / 1.1, x[1] - 4.0) - 10.0;
    const double arch = std::hypot(rho, x[2] / 1.8) - 3.2;
    const double spinous = ellipsoid(x, Vec3(0, 22, -5), Vec3(3.0, 10.0, 5.0));
    const double left = ellipsoid(x, Vec3(-17, 6, 0), Vec3(9.0, 3.0, 3.5));
    const double right = ellipsoid(x, Vec3(17, 6, 0), Vec3(9.0, 3.0, 3.5));
    double d = smooth_min(body, arch, 2.0);
    d = smooth_min(d, spinous, 2.0);
    d = smooth_min(d, left, 2.0);
    return smooth_min(d, right, 2.0);
  };
  Bounds box;
  box.add(Vec3(-30, -28, -16));
  box.add(Vec3(30, 36, 16));
  return triangulate_implicit(f, box, h);
}

}  // namespace femesh
