// The CT value of every element of a hex mesh: HU, density and modulus.
//
// Methods (SamplingMethod):
//   voxel_mean, voxel_median, voxel_max
//       the voxels whose centres lie inside the element, found exactly by the
//       inverse trilinear map (hex_trilinear_map.hpp: natural coordinates in
//       [-1, 1]^3, a centre on a shared face counts for both elements), their
//       HU reduced by mean, median or maximum (IA-FEMesh's three options,
//       without its bounding-box approximation); rho and E from that HU.
//       An element that contains no voxel centre falls back to gauss_hu and
//       is counted in num_fallback.
//   gauss_hu        HU integrated over the element: n^3 Gauss-Legendre points,
//                   the image interpolated trilinearly between voxel centres,
//                   weighted by det J and divided by the element's volume
//                   (Bonemat's second method); rho and E from that mean HU.
//   gauss_modulus   E(HU(x)) integrated the same way (Bonemat's third method);
//                   HU and rho are the integrated means.
// Everything happens in the image's continuous index space (the affine map
// from physical space keeps a hex trilinear), so flipped or permuted image
// axes (any direction matrix) give the same values as the image resampled to
// identity direction. In the outer half voxel the edge value is held.
//
// Frames: mesh coordinates are in options.mesh_frame (the surface's frame)
// and converted to LPS, the image's frame (image_frame.hpp).
//
// Coverage: every node must lie inside the image's box (ct_image.hpp), within
// options.bounds_tolerance voxels (default a quarter voxel); otherwise InputError names "mesh",
// says whether the mesh misses the image or only partly overlaps it, and gives both bounding boxes
// in LPS mm. Air is never assigned silently.
//
// Metal: voxels above options.metal_threshold HU whose centres lie inside an
// element are counted with their physical bounding box (found from a coarse
// 8^3 block mask, so the cost is nil without metal).
//
// Input: mesh nodes and hexes (#H >= 1), the image, a checked DensityModulus.
// Output arrays have #H entries. Parallel over elements (oneTBB); no heap
// allocation per element (the median reuses a buffer per thread).
// Cost: voxel methods O(#H * voxels per element bounding box), Gauss methods
// O(#H * n^3); measured in bench/ct_materials_bench.cpp and docs/benchmarks.md.
#pragma once

#include <cstdint>
#include <string_view>
#include <vector>

#include "femesh/image/ct_image.hpp"
#include "femesh/image/density_modulus.hpp"
#include "femesh/image/image_frame.hpp"
#include "femesh/core/hex_mesh.hpp"

namespace femesh {

enum class SamplingMethod { voxel_mean, voxel_median, voxel_max, gauss_hu, gauss_modulus };

std::string_view sampling_method_name(SamplingMethod m);
// "voxel_mean" ... "gauss_modulus"; throws InputError naming `where` with the valid names.
SamplingMethod parse_sampling_method(std::string_view text, const std::string& where);

struct SamplingOptions {
  SamplingMethod method = SamplingMethod::gauss_hu;
  int gauss_points = 3;             // per direction, 1..5 (n^3 points an element)
  Frame mesh_frame = Frame::lps;    // the frame the mesh's coordinates are in
  double metal_threshold = 3000.0;  // HU
  // Nodes up to this many voxels outside the image's box count as inside (the
  // edge value is held there): a surface cut where the scan ends lies on the
  // box's face only up to the segmentation's and the mesher's tolerance.
  double bounds_tolerance = 0.25;
};

struct MetalReport {
  std::int64_t num_voxels = 0;  // voxel centres above the threshold inside elements
  Index num_elements = 0;       // elements holding at least one
  double max_hu = 0;            // the largest such value
  Bounds bounds;                // their physical bounding box, LPS mm
};

struct ElementCtValues {
  std::vector<double> hu;                // #H
  std::vector<double> density;           // #H, g/cm^3
  std::vector<double> modulus;           // #H, MPa
  std::vector<std::int32_t> num_voxels;  // #H voxel centres inside (voxel methods; else 0)
  Index num_fallback = 0;                // voxel methods: elements without a voxel centre
  MetalReport metal;
};

ElementCtValues sample_elements(const HexMesh& mesh, const CtImage& image,
                                const DensityModulus& density_modulus,
                                const SamplingOptions& options = {});

// Throws the coverage InputError described above unless every node (in
// `mesh_frame`) lies inside the image's box.
void check_mesh_inside_image(const std::vector<Vec3>& nodes, const CtImage& image, Frame mesh_frame,
                             double tolerance_voxels = 0.25);

}  // namespace femesh
