// Bounds of a trilinear hex's Jacobian determinant over the whole element.
//
// For the trilinear map x(u,v,w) of a hex, det J is a polynomial of degree 2
// in each of u, v, w, so it is exactly a combination of the 27 tensor
// Bernstein polynomials of degree (2,2,2). Its 27 Bernstein coefficients bound
// it: min det J >= min coefficient, and the 8 corner coefficients are the
// corner determinants themselves (Johnen, Remacle & Geuzaine 2013, "Geometrical
// validity of curvilinear finite elements"). All 27 positive proves det J > 0
// everywhere in the element, at the solver's Gauss points too; 8 positive
// corners do not (a twisted hex can fold inside).
//
// The coefficients come from det J at the 27 points {0, 1/2, 1}^3: along each
// axis, Bernstein b1 = 2 f(1/2) - (f(0) + f(1)) / 2, b0 = f(0), b2 = f(1).
// Coefficient (i, j, k), i, j, k in {0, 1, 2}, is at index i + 3 j + 9 k.
//
// det J is also affine in any single node's position (each column of J moves
// by a scalar multiple of that node's displacement, and terms with it twice
// vanish), so each coefficient is exactly value + gradient . displacement:
// what the untangler optimizes.
// Cost: 27 triple products per hex (and 27 gradients when asked).
#pragma once

#include <array>

#include "femesh/core/hex_convention.hpp"
#include "femesh/core/types.hpp"

namespace femesh {

using HexCorners = std::array<Vec3, 8>;
using JacobianCoefficients = std::array<double, 27>;

namespace detail {

// The Lagrange-to-Bernstein change of basis of degree 2, applied along every
// axis of 27 values at {0, 1/2, 1}^3 (in place; the axes commute).
template <class T>
void lagrange_to_bernstein(std::array<T, 27>& f) {
  constexpr int stride[3] = {1, 3, 9};
  for (int axis = 0; axis < 3; ++axis) {
    const int s = stride[axis], o1 = stride[(axis + 1) % 3], o2 = stride[(axis + 2) % 3];
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b) {
        const int first = a * o1 + b * o2;
        f[first + s] = 2.0 * f[first + s] - 0.5 * (f[first] + f[first + 2 * s]);
      }
  }
}

// The columns of J at (u,v,w) in {0, 1/2, 1}^3, from the 12 edge vectors:
// d x / d u is the bilinear blend of the 4 u-edges in (v, w), and so on.
struct HexEdges {
  Vec3 e[3][2][2];  // e[axis][first other][second other], others in cyclic order
  explicit HexEdges(const HexCorners& x) {
    for (int axis = 0; axis < 3; ++axis)
      for (int p = 0; p < 2; ++p)
        for (int q = 0; q < 2; ++q) {
          int lo[3], hi[3];
          lo[axis] = 0;
          hi[axis] = 1;
          lo[(axis + 1) % 3] = hi[(axis + 1) % 3] = p;
          lo[(axis + 2) % 3] = hi[(axis + 2) % 3] = q;
          e[axis][p][q] =
              x[hex::corner_at(hi[0], hi[1], hi[2])] - x[hex::corner_at(lo[0], lo[1], lo[2])];
        }
  }
  // Column `axis` at the half-integer point (t1, t2) / 2 of the other two axes.
  Vec3 column(int axis, int t1, int t2) const {
    const double a = 0.5 * t1, b = 0.5 * t2;
    return (1 - a) * (1 - b) * e[axis][0][0] + a * (1 - b) * e[axis][1][0] +
           (1 - a) * b * e[axis][0][1] + a * b * e[axis][1][1];
  }
};

}  // namespace detail

namespace detail {

// The columns of J at the 27 points: column a at (t1, t2) of the other two
// axes, [a][t1 + 3 t2], 27 blends instead of 81.
struct JacobianColumns {
  Vec3 c[3][9];
  explicit JacobianColumns(const HexCorners& x) {
    const HexEdges E(x);
    for (int a = 0; a < 3; ++a)
      for (int t2 = 0; t2 < 3; ++t2)
        for (int t1 = 0; t1 < 3; ++t1) c[a][t1 + 3 * t2] = E.column(a, t1, t2);
  }
  const Vec3& u(int, int j, int k) const { return c[0][j + 3 * k]; }
  const Vec3& v(int i, int, int k) const { return c[1][k + 3 * i]; }
  const Vec3& w(int i, int j, int) const { return c[2][i + 3 * j]; }
};

}  // namespace detail

inline JacobianCoefficients jacobian_bernstein(const HexCorners& x) {
  const detail::JacobianColumns C(x);
  JacobianCoefficients f;
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i)
        f[i + 3 * j + 9 * k] = C.u(i, j, k).dot(C.v(i, j, k).cross(C.w(i, j, k)));
  detail::lagrange_to_bernstein(f);
  return f;
}

// The coefficients and their gradients with respect to corner `c`'s position.
inline void jacobian_bernstein(const HexCorners& x, int c, JacobianCoefficients& value,
                               std::array<Vec3, 27>& gradient) {
  const detail::JacobianColumns C(x);
  // The corner's shape function derivatives factor by axis: along axis a it
  // is (+-1) times the other two 1D factors at t/2.
  double phi[3][3], dphi[3];
  for (int a = 0; a < 3; ++a) {
    const int bit = hex::kCornerUvw[c][a];
    for (int t = 0; t < 3; ++t) phi[a][t] = bit ? 0.5 * t : 1.0 - 0.5 * t;
    dphi[a] = bit ? 1.0 : -1.0;
  }
  for (int k = 0; k < 3; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) {
        const Vec3 &ju = C.u(i, j, k), &jv = C.v(i, j, k), &jw = C.w(i, j, k);
        const Vec3 vw = jv.cross(jw);
        const int at = i + 3 * j + 9 * k;
        value[at] = ju.dot(vw);
        gradient[at] = (dphi[0] * phi[1][j] * phi[2][k]) * vw +
                       (phi[0][i] * dphi[1] * phi[2][k]) * jw.cross(ju) +
                       (phi[0][i] * phi[1][j] * dphi[2]) * ju.cross(jv);
      }
  detail::lagrange_to_bernstein(value);
  detail::lagrange_to_bernstein(gradient);
}

// The exact volume of the trilinear hex, the integral of det J over the unit
// cube: every Bernstein polynomial of degree 2 integrates to 1/3 on [0, 1],
// so it is the mean of the 27 coefficients. (Verdict's hex volume of VTK 9.1
// is not this for tapered hexes, such as an O-grid's layer.)
inline double exact_hex_volume(const HexCorners& x) {
  double sum = 0;
  for (double b : jacobian_bernstein(x)) sum += b;
  return sum / 27.0;
}

// A lower bound of det J over the element (exact at a corner when it is there).
inline double min_jacobian_bound(const HexCorners& x) {
  const JacobianCoefficients b = jacobian_bernstein(x);
  double m = b[0];
  for (double v : b) m = v < m ? v : m;
  return m;
}

}  // namespace femesh
