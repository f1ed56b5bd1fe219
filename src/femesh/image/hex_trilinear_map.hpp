// The trilinear map of one hexahedron, x(xi) for xi in [-1, 1]^3, and its
// inverse by Newton's method: what makes "the voxels inside an element"
// exact (a point is inside iff its natural coordinates lie in [-1, 1]^3),
// unlike a test against the element's bounding box.
//
// Corner a (VTK / C3D8 order, mesh/hex_mesh.hpp) has natural coordinates
// (+-1, +-1, +-1): 0 (-,-,-), 1 (+,-,-), 2 (+,+,-), 3 (-,+,-), 4..7 the same
// with zeta = +1. In monomial form
//   x = c0 + c1 xi + c2 eta + c3 zeta + c4 xi eta + c5 eta zeta + c6 xi zeta
//       + c7 xi eta zeta,
// which costs 7 multiply-adds of Vec3 per evaluation. Header-only, no heap.
#pragma once

#include <array>
#include <cmath>

#include "femesh/core/types.hpp"

namespace femesh {

class HexTrilinearMap {
 public:
  explicit HexTrilinearMap(const std::array<Vec3, 8>& x) {
    const Vec3 &x0 = x[0], &x1 = x[1], &x2 = x[2], &x3 = x[3], &x4 = x[4], &x5 = x[5], &x6 = x[6],
               &x7 = x[7];
    c_[0] = (x0 + x1 + x2 + x3 + x4 + x5 + x6 + x7) / 8;
    c_[1] = (-x0 + x1 + x2 - x3 - x4 + x5 + x6 - x7) / 8;
    c_[2] = (-x0 - x1 + x2 + x3 - x4 - x5 + x6 + x7) / 8;
    c_[3] = (-x0 - x1 - x2 - x3 + x4 + x5 + x6 + x7) / 8;
    c_[4] = (x0 - x1 + x2 - x3 + x4 - x5 + x6 - x7) / 8;
    c_[5] = (x0 + x1 - x2 - x3 - x4 - x5 + x6 + x7) / 8;
    c_[6] = (x0 - x1 - x2 + x3 - x4 + x5 + x6 - x7) / 8;
    c_[7] = (-x0 + x1 - x2 + x3 + x4 - x5 + x6 - x7) / 8;
    Mat3 j0;
    j0 << c_[1], c_[2], c_[3];
    affine_inverse_ok_ = std::abs(j0.determinant()) > 0;
    if (affine_inverse_ok_) affine_inverse_ = j0.inverse();
  }

  Vec3 map(const Vec3& xi) const {
    const double a = xi[0], b = xi[1], c = xi[2];
    return c_[0] + a * c_[1] + b * c_[2] + c * c_[3] + (a * b) * c_[4] + (b * c) * c_[5] +
           (a * c) * c_[6] + (a * b * c) * c_[7];
  }

  // Columns dx/dxi, dx/deta, dx/dzeta.
  Mat3 jacobian(const Vec3& xi) const {
    const double a = xi[0], b = xi[1], c = xi[2];
    Mat3 j;
    j.col(0) = c_[1] + b * c_[4] + c * c_[6] + (b * c) * c_[7];
    j.col(1) = c_[2] + a * c_[4] + c * c_[5] + (a * c) * c_[7];
    j.col(2) = c_[3] + b * c_[5] + a * c_[6] + (a * b) * c_[7];
    return j;
  }

  // Natural coordinates of p, if Newton converges (|step| < tol within
  // max_iterations, from the affine part's inverse as the first guess).
  // Returns false where the map is singular or the iteration diverges (then p
  // is far outside any sensible element).
  bool inverse(const Vec3& p, Vec3& xi, double tol = 1e-10, int max_iterations = 30) const {
    if (!affine_inverse_ok_) return false;
    xi = affine_inverse_ * (p - c_[0]);
    for (int it = 0; it < max_iterations; ++it) {
      const Vec3 r = map(xi) - p;
      const Mat3 j = jacobian(xi);
      const double det = j.determinant();
      if (!(std::abs(det) > 0)) return false;
      const Vec3 step = j.inverse() * r;
      xi -= step;
      if (!(xi.cwiseAbs().maxCoeff() < 1e3)) return false;
      if (step.cwiseAbs().maxCoeff() < tol) return true;
    }
    return false;
  }

  // Inside (or on the boundary, within `slack` in natural coordinates).
  bool contains(const Vec3& p, double slack = 1e-9) const {
    Vec3 xi;
    return inverse(p, xi) && xi.cwiseAbs().maxCoeff() <= 1.0 + slack;
  }

  // c0..c7 of the monomial form above (voxels_inside_hex.hpp iterates on them).
  const std::array<Vec3, 8>& coefficients() const { return c_; }
  // The inverse of [c1 c2 c3], the first guess of inverse(); valid if
  // affine_inverse_ok().
  const Mat3& affine_inverse() const { return affine_inverse_; }
  bool affine_inverse_ok() const { return affine_inverse_ok_; }

 private:
  std::array<Vec3, 8> c_;
  Mat3 affine_inverse_ = Mat3::Identity();
  bool affine_inverse_ok_ = false;
};

}  // namespace femesh
