// Bernstein bounds of the hex Jacobian: exact where they must be, bounds
// everywhere, and the affine model the untangler relies on.
#include "femesh/quality/jacobian_bernstein.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace femesh {
namespace {

HexCorners unit_cube() {
  HexCorners x;
  for (int c = 0; c < 8; ++c)
    x[c] = Vec3(hex::kCornerUvw[c][0], hex::kCornerUvw[c][1], hex::kCornerUvw[c][2]);
  return x;
}

// det J of the trilinear map at (u, v, w), by its definition.
double det_at(const HexCorners& x, double u, double v, double w) {
  Eigen::Matrix3d J = Eigen::Matrix3d::Zero();
  for (int c = 0; c < 8; ++c) {
    const auto& b = hex::kCornerUvw[c];
    const double fu = b[0] ? u : 1 - u, fv = b[1] ? v : 1 - v, fw = b[2] ? w : 1 - w;
    const double su = b[0] ? 1 : -1, sv = b[1] ? 1 : -1, sw = b[2] ? 1 : -1;
    J.col(0) += su * fv * fw * x[c];
    J.col(1) += fu * sv * fw * x[c];
    J.col(2) += fu * fv * sw * x[c];
  }
  return J.determinant();
}

// Bernstein basis of degree 2 on [0, 1].
double bern(int i, double t) {
  return i == 0 ? (1 - t) * (1 - t) : (i == 1 ? 2 * t * (1 - t) : t * t);
}

HexCorners perturbed_cube(std::mt19937& rng, double amount) {
  std::uniform_real_distribution<double> d(-amount, amount);
  HexCorners x = unit_cube();
  for (Vec3& p : x) p += Vec3(d(rng), d(rng), d(rng));
  return x;
}

TEST(QualityJacobianBernstein, UnitCubeAndAffineMapsHaveConstantCoefficients) {
  for (double b : jacobian_bernstein(unit_cube())) EXPECT_NEAR(b, 1.0, 1e-14);
  Eigen::Matrix3d A;
  A << 2, 0.3, 0.1, -0.2, 1.5, 0.4, 0.0, 0.2, 0.7;
  HexCorners x = unit_cube();
  for (Vec3& p : x) p = A * p + Vec3(5, -3, 1);
  for (double b : jacobian_bernstein(x)) EXPECT_NEAR(b, A.determinant(), 1e-12);
}

TEST(QualityJacobianBernstein, ReproducesTheJacobianAndBoundsIt) {
  std::mt19937 rng(7);
  for (int trial = 0; trial < 50; ++trial) {
    const HexCorners x = perturbed_cube(rng, 0.3);
    const JacobianCoefficients b = jacobian_bernstein(x);
    // Corner coefficients are the corner determinants.
    for (int c = 0; c < 8; ++c) {
      const auto& uvw = hex::kCornerUvw[c];
      EXPECT_NEAR(b[2 * uvw[0] + 6 * uvw[1] + 18 * uvw[2]], det_at(x, uvw[0], uvw[1], uvw[2]),
                  1e-12);
    }
    // The Bernstein expansion is det J exactly, and its minimum bounds det J.
    const double bound = min_jacobian_bound(x);
    std::uniform_real_distribution<double> t(0, 1);
    for (int s = 0; s < 40; ++s) {
      const double u = t(rng), v = t(rng), w = t(rng);
      double sum = 0;
      for (int k = 0; k < 3; ++k)
        for (int j = 0; j < 3; ++j)
          for (int i = 0; i < 3; ++i)
            sum += b[i + 3 * j + 9 * k] * bern(i, u) * bern(j, v) * bern(k, w);
      const double exact = det_at(x, u, v, w);
      EXPECT_NEAR(sum, exact, 1e-12);
      EXPECT_GE(exact, bound - 1e-12);
    }
  }
}

TEST(QualityJacobianBernstein, ExactVolumeOfATaperedHex) {
  // A frustum: bottom 2 x 2, top 1 x 1, height 1: volume (4 + 1 + 2) / 3.
  HexCorners x = unit_cube();
  for (int c = 0; c < 4; ++c) x[c] = Vec3(2 * x[c].x() - 0.5, 2 * x[c].y() - 0.5, 0);
  EXPECT_NEAR(exact_hex_volume(x), 7.0 / 3.0, 1e-12);
  // And the integral of det J by a fine midpoint rule.
  double sum = 0;
  const int n = 40;
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) sum += det_at(x, (i + 0.5) / n, (j + 0.5) / n, (k + 0.5) / n);
  EXPECT_NEAR(exact_hex_volume(x), sum / (n * n * n), 1e-4);
}

TEST(QualityJacobianBernstein, FindsAHexFoldedInsideWithPositiveCorners) {
  // Two nodes of the unit cube moved: all 8 corner determinants are >= 0.1,
  // yet det J < 0 inside (the element a solver rejects at a Gauss point).
  HexCorners x = unit_cube();
  x[0] = Vec3(0.1, -0.8, 0.6);
  x[2] = Vec3(0.1, 2.0, 0.9);
  const JacobianCoefficients b = jacobian_bernstein(x);
  for (int c = 0; c < 8; ++c) {
    const auto& uvw = hex::kCornerUvw[c];
    EXPECT_GE(b[2 * uvw[0] + 6 * uvw[1] + 18 * uvw[2]], 0.1 - 1e-12) << "corner " << c;
  }
  double inside = 1e30;
  for (int k = 0; k <= 8; ++k)
    for (int j = 0; j <= 8; ++j)
      for (int i = 0; i <= 8; ++i) inside = std::min(inside, det_at(x, i / 8.0, j / 8.0, k / 8.0));
  EXPECT_LT(inside, -0.05);
  EXPECT_LE(min_jacobian_bound(x), inside);
}

TEST(QualityJacobianBernstein, EveryCoefficientIsAffineInEachNode) {
  std::mt19937 rng(11);
  for (int trial = 0; trial < 20; ++trial) {
    const HexCorners x = perturbed_cube(rng, 0.25);
    for (int c = 0; c < 8; ++c) {
      JacobianCoefficients value;
      std::array<Vec3, 27> gradient;
      jacobian_bernstein(x, c, value, gradient);
      const JacobianCoefficients plain = jacobian_bernstein(x);
      for (int q = 0; q < 27; ++q) EXPECT_NEAR(value[q], plain[q], 1e-13);
      // A large displacement: the affine model is exact, not a linearization.
      const Vec3 d(0.4, -0.7, 0.3);
      HexCorners moved = x;
      moved[c] += d;
      const JacobianCoefficients after = jacobian_bernstein(moved);
      for (int q = 0; q < 27; ++q) EXPECT_NEAR(after[q], value[q] + gradient[q].dot(d), 1e-12);
    }
  }
}

}  // namespace
}  // namespace femesh
