#include "femesh/surface/signed_volume.hpp"

namespace femesh {

double signed_volume(const TriangleSurface& surface) {
  const Bounds bounds = surface.bounds();
  if (bounds.empty()) return 0.0;
  const Vec3 origin = bounds.center();
  double six_volume = 0.0;
  for (const Tri& t : surface.triangles) {
    const Vec3 a = surface.points[t[0]] - origin;
    const Vec3 b = surface.points[t[1]] - origin;
    const Vec3 c = surface.points[t[2]] - origin;
    six_volume += a.dot(b.cross(c));
  }
  return six_volume / 6.0;
}

}  // namespace femesh
