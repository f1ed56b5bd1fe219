// How well a fitted mesh follows its surface: the two figures of issue 4's
// targets (boundary nodes on the surface, volume kept).
//
// max_distance: the largest distance from a node with node_on_surface == 1 to
// the surface (exact closest point), and relative_distance the same over the
// surface's bounding-box diagonal. volume: the hexes' Verdict volumes summed
// (the quality's "volume" metric); volume_ratio: that over the surface's
// enclosed volume (0 if that is 0, e.g. an open surface the diagnosis could
// not close). Cost: one closest-point query per surface node, O(#H).
#pragma once

#include "femesh/core/hex_mesh.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/diagnose_surface.hpp"

namespace femesh {

struct SurfaceFit {
  double max_distance = 0;
  double relative_distance = 0;
  double volume = 0;
  double volume_ratio = 0;
};

SurfaceFit surface_fit(const HexMesh& mesh, const HexQuality& quality,
                       const ClosestPointIndex& index, const SurfaceDiagnosis& diagnosis);

}  // namespace femesh
