// The surface of one label of a label map: a closed, manifold, outward
// triangle surface in millimetres, LPS (the image's physical frame), smoothed,
// ready to be meshed like any bone surface (femesh::mesh_surface).
//
// Steps:
//   1. the label's mask (label_mask.hpp): its largest 6-connected component,
//      enclosed cavities filled (both optional);
//   2. the voxel faces between label and background, as quads on the voxel
//      boxes' corners (the "cuberille"), wound outward. Where two voxels of
//      the label touch along an edge or at a corner only, the surface is split
//      there (the label is taken 6-connected): each such grid edge or corner
//      becomes as many vertices as there are sheets through it, so the surface
//      is a 2-manifold by construction, whatever the voxels (where two
//      sheets along a grid edge would still share both its end points, each
//      gets a vertex of its own at the edge's midpoint);
//   3. smoothed by VTK's windowed-sinc filter (Taubin's low-pass filter,
//      vtkWindowedSincPolyDataFilter), which removes the staircase without
//      the shrinkage of Laplacian smoothing, in physical coordinates (so an
//      anisotropic spacing is smoothed in mm);
//   4. each quad split along its shorter diagonal.
// Staircase (smoothing_iterations = 0): the exact voxel boundary, whose volume
// is the mask's voxel volume.
//
// Input: an image whose values are labels (label_map.hpp), a label it holds.
// Throws InputError naming `label N` when it holds none.
// Cost: O(#voxels) to find the label, O(#box voxels) for the mask, then
// O(F log F) for the F voxel faces, about 100 bytes a face.
#pragma once

#include <cstdint>

#include "femesh/image/ct_image.hpp"
#include "femesh/image/label_mask.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct LabelSurfaceOptions {
  LabelMaskOptions mask{};
  int smoothing_iterations = 20;  // windowed-sinc iterations; 0: the staircase
  double pass_band = 0.05;        // (0, 2): lower smooths more
};

struct LabelSurfaceReport {
  std::int32_t label = 0;
  std::int64_t label_voxels = 0;    // of the label in the image
  std::int64_t num_components = 0;  // 6-connected, before keeping the largest
  std::int64_t dropped_voxels = 0;  // in the smaller components
  std::int64_t filled_voxels = 0;   // of enclosed cavities
  std::int64_t mask_voxels = 0;     // what the surface encloses
  double mask_volume = 0;           // mask_voxels x the voxel volume, mm^3
  std::int64_t num_faces = 0;       // voxel faces (quads) of the staircase
  std::int64_t split_vertices = 0;  // extra vertices where voxels touch by an edge or corner
  std::int64_t split_edges = 0;     // grid edges where two sheets got a midpoint each
  double surface_volume = 0;        // enclosed by the final surface, mm^3
};

struct LabelSurface {
  TriangleSurface surface;  // mm, LPS, outward
  LabelSurfaceReport report;
};

LabelSurface extract_label_surface(const CtImage& image, std::int32_t label,
                                   const LabelSurfaceOptions& options = {});

}  // namespace femesh
