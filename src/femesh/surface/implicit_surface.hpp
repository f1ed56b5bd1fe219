// A closed triangle surface of an implicit function's zero level set, by
// marching tetrahedra, for shapes generated in code (sample_shapes.hpp).
//
// The box is sampled on a grid of spacing h; each cube is split into the six
// tetrahedra around its main diagonal (the same split in every cube, so the
// faces between cubes match) and each tetrahedron that the level set crosses
// gives one or two triangles, their vertices on the tetrahedra's edges by
// linear interpolation, shared through a map of grid edges (so the surface is
// welded and, where f is non-zero at every grid point, closed and manifold).
// Triangles are wound counter-clockwise seen from where f > 0 (outside).
// f < 0 inside; f must be positive on the box's border. Grid values that are
// exactly 0 are nudged to a tiny positive value. Cost: O(cells).
#pragma once

#include <functional>

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

TriangleSurface triangulate_implicit(const std::function<double(const Vec3&)>& f, const Bounds& box,
                                     double h);

}  // namespace femesh
