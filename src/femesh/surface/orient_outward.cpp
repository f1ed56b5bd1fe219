#include "femesh/surface/orient_outward.hpp"

#include <utility>

#include "femesh/surface/signed_volume.hpp"

namespace femesh {

bool orient_outward(TriangleSurface& surface) {
  if (signed_volume(surface) >= 0.0) return false;
  for (Tri& t : surface.triangles) std::swap(t[1], t[2]);
  return true;
}

}  // namespace femesh
