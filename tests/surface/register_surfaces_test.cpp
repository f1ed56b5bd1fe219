// register_surfaces: a known similarity and a known affine map of the built-in
// phalanx are recovered from any starting pose (axis sign and order
// ambiguities), the residual is what the maps leave, and a thin-plate spline
// follows a bend the affine map cannot.
#include "femesh/surface/register_surfaces.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "femesh/surface/sample_phalanx.hpp"

namespace femesh {
namespace {

TriangleSurface transformed(const TriangleSurface& s, const Eigen::Matrix3d& a, const Vec3& t) {
  TriangleSurface out = s;
  for (Vec3& p : out.points) p = a * p + t;
  return out;
}

double max_point_error(const TriangleSurface& src, const TriangleSurface& tgt,
                       const SurfaceMap& m) {
  double e = 0;
  for (std::size_t i = 0; i < src.points.size(); ++i) {
    e = std::max(e, (m(src.points[i]) - tgt.points[i]).norm());
  }
  return e;
}

TEST(RegisterSurfaces, RecoversSimilaritiesFromAnyPose) {
  const TriangleSurface s = make_sample_phalanx();
  const double size = s.bounds().diagonal();
  // Rotations that swap or flip principal axes (180 degrees about each axis,
  // 90 degrees about an oblique one), with scale and translation.
  const std::vector<Eigen::Matrix3d> rotations = {
      Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitX()).toRotationMatrix(),
      Eigen::AngleAxisd(std::numbers::pi, Vec3::UnitZ()).toRotationMatrix(),
      Eigen::AngleAxisd(std::numbers::pi / 2, Vec3(1, 2, 3).normalized()).toRotationMatrix(),
      Eigen::AngleAxisd(2.0, Vec3(-1, 0.5, 0.2).normalized()).toRotationMatrix()};
  for (const Eigen::Matrix3d& r : rotations) {
    const TriangleSurface t = transformed(s, 1.3 * r, Vec3(40, -7, 12));
    const Registration g = register_surfaces(s, t);
    EXPECT_NEAR(g.scale, 1.3, 1e-3);
    EXPECT_LT(g.residual.mean, 1e-3 * size);
    EXPECT_LT(max_point_error(s, t, g.map), 2e-3 * size);
    EXPECT_NEAR(g.stretch.maxCoeff(), 1.0, 1e-2);
    EXPECT_NEAR(g.stretch.minCoeff(), 1.0, 1e-2);
  }
}

TEST(RegisterSurfaces, RecoversAnAnisotropicStretch) {
  const TriangleSurface s = make_sample_phalanx();
  const double size = s.bounds().diagonal();
  const Eigen::Matrix3d r = Eigen::AngleAxisd(0.7, Vec3(0.3, 1, 0).normalized()).toRotationMatrix();
  const Eigen::Matrix3d a = r * Eigen::Vector3d(1.2, 0.9, 1.0).asDiagonal();
  const TriangleSurface t = transformed(s, a, Vec3(3, 4, 5));
  const Registration g = register_surfaces(s, t);
  // The similarity cannot fit it; the affine stage does.
  EXPECT_GT(g.similarity.mean, 5 * g.affine.mean);
  EXPECT_LT(g.affine.mean, 2e-3 * size);
  EXPECT_LT(max_point_error(s, t, g.map), 1e-2 * size);
}

TEST(RegisterSurfaces, SplineFollowsABend) {
  const TriangleSurface s = make_sample_phalanx();
  const Bounds b = s.bounds();
  const Vec3 extent = b.size();
  int along = 0;
  extent.maxCoeff(&along);
  const int across = (along + 1) % 3;
  // Bend: a displacement across the bone growing with the square of the length coordinate.
  TriangleSurface t = s;
  const double half = b.size()[along] / 2, c = b.center()[along];
  for (Vec3& p : t.points) {
    const double u = (p[along] - c) / half;
    p[across] += 0.12 * half * u * u;
  }
  RegistrationOptions o;
  o.deform = true;
  const Registration g = register_surfaces(s, t, o);
  ASSERT_TRUE(g.deformed.has_value());
  EXPECT_LT(g.deformed->mean, 0.5 * g.affine.mean);
  EXPECT_LT(g.residual.mean, 5e-3 * b.diagonal());
  // A smooth map: positive volume change everywhere near the bone.
  for (std::size_t i = 0; i < s.points.size(); i += 37)
    EXPECT_GT(g.map.volume_scale(s.points[i]), 0);
}

}  // namespace
}  // namespace femesh
