// See surface_fit.hpp.
#include "femesh/mesh/surface_fit.hpp"

#include <algorithm>
#include <cmath>

#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {

SurfaceFit surface_fit(const HexMesh& mesh, const HexQuality& quality,
                       const ClosestPointIndex& index, const SurfaceDiagnosis& diagnosis) {
  SurfaceFit fit;
  double worst = 0;
  for (Index n = 0; n < static_cast<Index>(mesh.node_on_surface.size()); ++n)
    if (mesh.node_on_surface[n] == 1)
      worst = std::max(worst, index.closest(mesh.nodes[n]).distance_squared);
  fit.max_distance = std::sqrt(worst);
  const double diagonal = diagnosis.bounds.diagonal();
  fit.relative_distance = diagonal > 0 ? fit.max_distance / diagonal : 0;
  (void)quality;
  for (const Hex& h : mesh.hexes) {
    HexCorners x;
    for (int c = 0; c < 8; ++c) x[c] = mesh.nodes[h[c]];
    fit.volume += exact_hex_volume(x);
  }
  fit.volume_ratio = diagnosis.enclosed_volume > 0 ? fit.volume / diagnosis.enclosed_volume : 0;
  return fit;
}

}  // namespace femesh
