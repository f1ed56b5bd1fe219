// Label maps: segmentations stored as images of integer labels, one label per
// tissue or bone (0 the background), in femesh's LPS frame.
//
// read_label_map(path) reads the file exactly as read_image (read_image.hpp)
// reads a CT image, with the same geometry (origin, spacing, direction, the
// RAS -> LPS conversion of NIfTI), and then refuses an image that is not a
// label map: every voxel value (after the file's rescale) must be an integer
// of magnitude below 2^24, which float holds exactly. An image of float type
// whose values are all integers (some tools write labels so) is accepted.
//
// label_statistics(image) lists every label but 0: its voxel count, volume
// (count x the voxel volume, mm^3) and the physical axis-aligned bounding box
// of its voxels' boxes (each voxel is the box of its centre +- half a voxel
// along each index axis; for a rotated direction the box of the union of the
// rotated voxel boxes, exact), plus the background's count.
//
// Errors (InputError naming the file): everything read_image throws, and "not
// a label map: voxel (i, j, k) holds V, not an integer". Nothing is printed.
// Cost: O(#voxels) time; 4 bytes a voxel.
#pragma once

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "femesh/image/read_image.hpp"

namespace femesh {

struct LabelStatistics {
  std::int32_t label = 0;
  std::int64_t num_voxels = 0;
  double volume = 0;  // mm^3
  Bounds bounds;      // LPS mm, of the voxels' boxes
};

struct LabelMapSummary {
  std::vector<LabelStatistics> labels;  // every label but 0, ascending
  std::int64_t background_voxels = 0;   // label 0
  double voxel_volume = 0;              // mm^3
};

// Reads `path` and checks that it is a label map (see above).
ImageReadResult read_label_map(const std::filesystem::path& path,
                               const ImageReadOptions& options = {});

// Throws InputError(where, ...) unless every value of `image` is an integer
// of magnitude below 2^24.
void check_label_values(const CtImage& image, const std::string& where);

LabelMapSummary label_statistics(const CtImage& image);

// The labels of `summary` as "1, 2, 5" (or "none" for an empty map), for
// error messages.
std::string label_list(const LabelMapSummary& summary);

// Throws InputError(where, "no label N in the label map; it holds labels ...")
// unless `label` is in `summary`, and refuses label 0 (the background).
const LabelStatistics& find_label(const LabelMapSummary& summary, std::int32_t label,
                                  const std::string& where);

}  // namespace femesh
