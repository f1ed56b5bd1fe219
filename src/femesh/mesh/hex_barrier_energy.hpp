// The foldover-free barrier energy of one trilinear hex, and its gradient.
//
// After Garanzha, Kaporin, Kudryavtseva, Protais, Ray & Sokolov 2021
// ("Foldover-free maps in 50 lines of code"), with femesh's strict validity
// (quality/jacobian_bernstein.hpp): the determinant terms are the 27
// Bernstein coefficients of det J, not only the corners, so that the barrier
// keeps det J > 0 in the whole element, not just at 8 points.
//
// With J the Jacobian matrix times W^-1, W = diag(h_u, h_v, h_w) the hex's
// reference sizes along its three local axes (Knupp's target matrix: column
// a of the Jacobian divided by h_a, so that a box of edges h_u, h_v, h_w has
// J = I; one size h on all three axes measures against a cube of edge h),
// d = det J, and chi(d, eps) = (d + sqrt(eps^2 + d^2)) / 2 (a smooth positive
// stand-in for d, equal to d when eps = 0 and d > 0):
//   shape at point p:   s_p = |J_p|_F^2 / (3 chi(d_p, eps)^(2/3))
//                       (>= 1, = 1 iff J_p is a scaled rotation; 1 / Verdict's
//                       hex shape metric at the corners),
//   volume at coefficient q: v_q = (b_q^2 + 1) / (2 chi(b_q, eps))
//                       (>= 1, = 1 iff b_q = 1: the reference volume h_u h_v h_w),
//   E = (1/9) sum over the 8 corners and the centre of s_p
//     + volume_weight (1/27) sum over the 27 Bernstein coefficients of v_q.
// The target box (any rotation of it) has E = 1 + volume_weight. The 9 shape
// points are those of Verdict's scaled Jacobian. The signs of the
// coefficients and the scaled Jacobian do not depend on the sizes (a column
// scaling); the coefficients' magnitudes are relative to h_u h_v h_w.
// With `wall` (always when eps = 0) the energy is +infinity unless every
// coefficient is positive: a line search on it never accepts an invalid hex,
// while eps > 0 keeps the energy and its gradient bounded near the wall.
//
// The gradient is exact: each d_p is a triple product of the columns of J_p,
// the coefficients are a fixed linear map of the 27 d_p (applied transposed),
// and the columns are fixed blends of the 12 edge vectors.
// Cost: about 3000 flops a hex with the gradient, no allocation.
#pragma once

#include <algorithm>
#include <array>
#include <vector>

#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {

// 1 / the reference size along each local axis of a hex: [0] along u (the
// edges from corner 0 to 1 and their parallels), [1] along v (0 to 3), [2]
// along w (0 to 4); each > 0.
using HexInverseSizes = std::array<double, 3>;

struct HexBarrierParams {
  // Regularisation of the determinants, relative to h_u h_v h_w. 0: the pure barrier.
  double eps = 0.0;
  // Weight of the volume terms against the shape terms.
  double volume_weight = 0.5;
  // +infinity unless every coefficient is > 0 (implied by eps = 0).
  bool wall = false;
};

struct HexBarrierValue {
  double energy = 0;           // +infinity behind the wall (a coefficient <= 0)
  double min_coefficient = 0;  // smallest Bernstein coefficient of det J / (h_u h_v h_w)
  // Verdict's: over the 8 corners and the centre; -1 if degenerate. Only
  // from hex_validity (hex_barrier_energy leaves it 0: it costs 9 roots).
  double min_scaled_jacobian = 0;
};

using HexGradient = std::array<Vec3, 8>;

// x: the 8 corners (VTK order); inverse_sizes: 1 / (h_u, h_v, h_w) (e.g. the
// hex's sizes in a reference state, hex_target_inverse_sizes). If gradient is
// not null it is overwritten with dE/dx (zero when the energy is infinite).
HexBarrierValue hex_barrier_energy(const HexCorners& x, const HexInverseSizes& inverse_sizes,
                                   const HexBarrierParams& params, HexGradient* gradient);
// The same for the hex of a mesh: corners nodes[hex[c]] (read in place).
HexBarrierValue hex_barrier_energy(const std::vector<Vec3>& nodes, const Hex& hex,
                                   const HexInverseSizes& inverse_sizes,
                                   const HexBarrierParams& params, HexGradient* gradient);
// Against a cube of edge 1 / inverse_size (the same size on every axis).
inline HexBarrierValue hex_barrier_energy(const HexCorners& x, double inverse_size,
                                          const HexBarrierParams& params, HexGradient* gradient) {
  return hex_barrier_energy(x, HexInverseSizes{inverse_size, inverse_size, inverse_size}, params,
                            gradient);
}

// Only the validity measures (no energy): the smallest Bernstein coefficient
// of det J / (h_u h_v h_w) and Verdict's scaled Jacobian.
HexBarrierValue hex_validity(const HexCorners& x, const HexInverseSizes& inverse_sizes);
HexBarrierValue hex_validity(const std::vector<Vec3>& nodes, const Hex& hex,
                             const HexInverseSizes& inverse_sizes);
inline HexBarrierValue hex_validity(const HexCorners& x, double inverse_size) {
  return hex_validity(x, HexInverseSizes{inverse_size, inverse_size, inverse_size});
}

// The mean of the 12 edge lengths (the reference size h of a cube target).
double hex_mean_edge(const HexCorners& x);

// The mean length of the 4 edges along each local axis (u, v, w).
std::array<double, 3> hex_axis_mean_edges(const HexCorners& x);

// The reference sizes of a hex as it is, as 1 / size per axis. Where one
// axis is elongated (its mean edge at least kElongatedFrom times the middle
// axis's), a box: each axis's mean edge, but at least the middle one's (a
// target is never thinner than the hex is wide, so a crushed hex or a thin
// layer is still pushed to open, as by a cube) and at most max_anisotropy
// times it. Else, or where max_anisotropy < kElongatedFrom, the cube of the
// mean edge of all 12 (bit for bit 1 / hex_mean_edge). A hex without length:
// all 0 (the caller substitutes).
inline constexpr double kElongatedFrom = 2.0;
HexInverseSizes hex_target_inverse_sizes(const HexCorners& x, double max_anisotropy);

// The middle of three axis means, and whether the longest is at least
// kElongatedFrom times it (the one test of an elongated hex).
inline double middle_axis(const std::array<double, 3>& e) {
  return std::max(std::min(e[0], e[1]), std::min(std::max(e[0], e[1]), e[2]));
}
inline bool hex_is_elongated(const std::array<double, 3>& e) {
  return std::max({e[0], e[1], e[2]}) >= kElongatedFrom * middle_axis(e);
}

}  // namespace femesh
