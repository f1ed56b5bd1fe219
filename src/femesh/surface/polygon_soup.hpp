// Points and polygons as a surface file holds them, before cleaning.
#pragma once

#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct PolygonSoup {
  std::vector<Vec3> points;
  std::vector<std::vector<Index>> polygons;  // indices into points, as in the file
};

}  // namespace femesh
