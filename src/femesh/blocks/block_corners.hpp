// The geometry of one building block: its 8 corners in hex_convention order.
#pragma once

#include <array>

#include "femesh/core/hex_convention.hpp"
#include "femesh/core/types.hpp"

namespace femesh {

using BlockCorners = std::array<Vec3, 8>;

// The trilinear (isoparametric) map of the block at parametric (u,v,w) in [0,1]^3.
inline Vec3 trilinear_point(const BlockCorners& c, double u, double v, double w) {
  const double a = 1 - u, b = 1 - v, d = 1 - w;
  return d * (b * (a * c[0] + u * c[1]) + v * (a * c[3] + u * c[2])) +
         w * (b * (a * c[4] + u * c[5]) + v * (a * c[7] + u * c[6]));
}

// Mean length of the block's 4 edges along axis a (0 = u, 1 = v, 2 = w).
inline double mean_edge_length(const BlockCorners& c, int axis) {
  double sum = 0;
  for (int e = 4 * axis; e < 4 * axis + 4; ++e) {
    sum += (c[hex::kEdges[e][1]] - c[hex::kEdges[e][0]]).norm();
  }
  return sum / 4;
}

// Sign of the block's handedness: the determinant of the trilinear map's
// Jacobian at the block centre. Negative for a left-handed (mirrored) block.
inline double block_orientation(const BlockCorners& c) {
  const Vec3 du = 0.25 * ((c[1] - c[0]) + (c[2] - c[3]) + (c[5] - c[4]) + (c[6] - c[7]));
  const Vec3 dv = 0.25 * ((c[3] - c[0]) + (c[2] - c[1]) + (c[7] - c[4]) + (c[6] - c[5]));
  const Vec3 dw = 0.25 * ((c[4] - c[0]) + (c[5] - c[1]) + (c[6] - c[2]) + (c[7] - c[3]));
  return du.cross(dv).dot(dw);
}

}  // namespace femesh
