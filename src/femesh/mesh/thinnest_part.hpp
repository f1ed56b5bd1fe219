// How thin the thinnest part of a closed surface is, and the narrowest gap
// between two of its sheets (a hole's width), for choosing an element size.
//
// From each surface point (at most max_samples of them, evenly strided), a ray
// along the inward vertex normal (area-weighted, outward for a
// counter-clockwise surface) to the first crossing of the surface gives the
// local thickness; the same outwards, the gap to the next sheet (none on a
// convex stretch). The `percentile` of each (a low one: a few rays that graze
// a crease should not decide) is reported, with the midpoint of the ray that
// gave it (where that part or gap is). Cost: O(samples log #T), parallel.
#pragma once

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct Thinness {
  double thickness = 0;              // 0 if no inward ray hit (an open or inside-out surface)
  double gap = 0;                    // 0 if no outward ray hit (a convex shape)
  Vec3 thickness_at = Vec3::Zero();  // the midpoint of the ray that gave each
  Vec3 gap_at = Vec3::Zero();
  // The smaller of the two that exists (0: neither).
  double thinnest() const {
    if (thickness > 0 && gap > 0) return std::min(thickness, gap);
    return thickness > 0 ? thickness : gap;
  }
  // Where the thinnest() is.
  Vec3 thinnest_at() const {
    if (thickness > 0 && gap > 0) return thickness <= gap ? thickness_at : gap_at;
    return thickness > 0 ? thickness_at : gap_at;
  }
};

Thinness thinnest_part(const TriangleSurface& surface, double percentile = 0.02,
                       int max_samples = 20000);

}  // namespace femesh
