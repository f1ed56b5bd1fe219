// The exact closest point of a triangle (its whole area, not only its corners)
// to a query point.
//
// Inputs: query p and corners a, b, c, any units (the result is in the same).
// Output: the point of triangle abc nearest to p.
// Method: Ericson, Real-Time Collision Detection (2005), section 5.1.5: the
// Voronoi regions of the corners, then of the edges, then the face, using only
// dot products. Degenerate triangles (coincident or collinear corners) fall
// back to the nearest point of the three edges, so the result is always finite
// for finite input. Complexity O(1); inline because the closest-point index
// calls it in its innermost loop.
#pragma once

#include <algorithm>

#include "femesh/core/types.hpp"

namespace femesh {

// The point of segment ab nearest to p (a when a == b).
inline Vec3 closest_point_on_segment(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double length_squared = ab.squaredNorm();
  if (!(length_squared > 0.0)) return a;
  const double t = std::clamp((p - a).dot(ab) / length_squared, 0.0, 1.0);
  return a + t * ab;
}

inline Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
  const Vec3 ab = b - a;
  const Vec3 ac = c - a;
  const Vec3 ap = p - a;
  const double d1 = ab.dot(ap);
  const double d2 = ac.dot(ap);
  if (d1 <= 0.0 && d2 <= 0.0) return a;  // corner a

  const Vec3 bp = p - b;
  const double d3 = ab.dot(bp);
  const double d4 = ac.dot(bp);
  if (d3 >= 0.0 && d4 <= d3) return b;  // corner b

  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0 && d1 - d3 > 0.0) {
    return a + (d1 / (d1 - d3)) * ab;  // edge ab
  }

  const Vec3 cp = p - c;
  const double d5 = ab.dot(cp);
  const double d6 = ac.dot(cp);
  if (d6 >= 0.0 && d5 <= d6) return c;  // corner c

  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0 && d2 - d6 > 0.0) {
    return a + (d2 / (d2 - d6)) * ac;  // edge ac
  }

  const double va = d3 * d6 - d5 * d4;
  const double e1 = d4 - d3;
  const double e2 = d5 - d6;
  if (va <= 0.0 && e1 >= 0.0 && e2 >= 0.0 && e1 + e2 > 0.0) {
    return b + (e1 / (e1 + e2)) * (c - b);  // edge bc
  }

  // Face: barycentric coordinates (1 - v - w, v, w); va + vb + vc = |ab x ac|^2.
  const double denominator = va + vb + vc;
  if (denominator > 0.0) {
    const double v = vb / denominator;
    const double w = vc / denominator;
    if (v >= 0.0 && w >= 0.0 && v + w <= 1.0) return a + v * ab + w * ac;
  }

  // Degenerate (or rounding put p in no region): nearest point of the edges.
  const Vec3 q_ab = closest_point_on_segment(p, a, b);
  const Vec3 q_bc = closest_point_on_segment(p, b, c);
  const Vec3 q_ca = closest_point_on_segment(p, c, a);
  const double s_ab = (p - q_ab).squaredNorm();
  const double s_bc = (p - q_bc).squaredNorm();
  const double s_ca = (p - q_ca).squaredNorm();
  if (s_ab <= s_bc && s_ab <= s_ca) return q_ab;
  return s_bc <= s_ca ? q_bc : q_ca;
}

}  // namespace femesh
