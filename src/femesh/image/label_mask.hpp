// One label of a label map as a binary mask, cut to the label's box, made
// ready for surface extraction (label_surface.hpp).
//
// The mask covers the label's index bounding box grown by one voxel on every
// side, so that every voxel of the label has six neighbours in the mask and
// the mask's border is background. Optionally (both on by default):
//   largest component  only the largest 6-connected set of the label's voxels
//                      is kept (a segmentation's stray islands would otherwise
//                      each become a surface of their own);
//   fill cavities      background voxels not 6-connected to the mask's border
//                      (voids enclosed by the label) become label, so that
//                      the label has one surface, the outer one.
// Input: an image whose values are labels (label_map.hpp). Throws InputError
// naming `label N` when the image has no voxel of that label.
// Cost: O(#voxels) to find the box, then O(#box voxels) time and 5 bytes a
// box voxel.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "femesh/image/ct_image.hpp"

namespace femesh {

struct LabelMaskOptions {
  bool keep_largest_component = true;
  bool fill_cavities = true;
};

struct LabelMask {
  std::array<Index, 3> dims{0, 0, 0};   // of the box, grown by one voxel a side
  std::array<Index, 3> first{0, 0, 0};  // image index of the box's voxel (0, 0, 0)
  std::vector<std::uint8_t> inside;     // 1: label, i fastest
  std::int64_t label_voxels = 0;        // of the label in the image
  std::int64_t num_components = 0;      // 6-connected components of the label
  std::int64_t dropped_voxels = 0;      // in the components not kept
  std::int64_t filled_voxels = 0;       // enclosed background made label
  std::int64_t inside_voxels = 0;       // in the final mask

  std::int64_t linear_index(Index i, Index j, Index k) const {
    return i + std::int64_t{dims[0]} * (j + std::int64_t{dims[1]} * k);
  }
};

LabelMask make_label_mask(const CtImage& image, std::int32_t label,
                          const LabelMaskOptions& options = {});

}  // namespace femesh
