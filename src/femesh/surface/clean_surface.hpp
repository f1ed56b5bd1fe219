// Turning a polygon soup, as read from a file, into a clean triangle surface.
//
// Inputs: `points` (#P, any units) and `polygons` (#C, each a list of >= 3
// indices into points, in the file's order).
// Steps, in order:
//   1. weld points closer than options.weld_tolerance × the bounding-box
//      diagonal (each point joins the first earlier kept point within the
//      tolerance; a hash grid of that cell size, expected O(#P));
//   2. split polygons with more than 3 corners into a fan of triangles from
//      their first corner (exact for convex polygons, such as quads);
//   3. drop degenerate triangles: a repeated corner after welding, or an area
//      <= options.area_tolerance × diagonal^2;
//   4. drop duplicate triangles (the same three points in any order; the
//      first one is kept);
//   5. drop points no triangle uses and renumber, keeping the input order.
// Output: the surface and a report of what was changed. Orientation is kept as
// given (see orient_outward). Complexity O(#P + T log T), T the triangle count.
// Throws InputError("clean_surface", ...) if a polygon refers to a point that
// does not exist or a point is not finite, and InputError("weld_tolerance" or
// "area_tolerance", ...) if an option is outside [0, 1).
#pragma once

#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct CleanSurfaceOptions {
  double weld_tolerance = 1e-9;   // relative to the bounding-box diagonal
  double area_tolerance = 1e-14;  // relative to the squared diagonal
};

struct SurfaceCleanReport {
  Index num_input_points = 0;
  Index num_input_cells = 0;        // polygons given (of any size)
  Index num_welded_points = 0;      // points merged into an earlier one
  Index num_dropped_triangles = 0;  // degenerate, duplicate, or polygons of < 3 corners
  Index num_split_polygons = 0;     // polygons of more than 3 corners
  double weld_tolerance = 0.0;      // absolute, in the units of the points
};

struct CleanedSurface {
  TriangleSurface surface;
  SurfaceCleanReport report;
};

CleanedSurface clean_surface(const std::vector<Vec3>& points,
                             const std::vector<std::vector<Index>>& polygons,
                             const CleanSurfaceOptions& options = {});

}  // namespace femesh
