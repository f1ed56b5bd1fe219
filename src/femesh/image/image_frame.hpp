// Patient coordinate frames: RAS (NIfTI, 3D Slicer's world, many surface
// tools) and LPS (DICOM, ITK, MetaImage, NRRD's "left-posterior-superior").
//
// Both are right-handed, millimetres, with the same origin; they differ by
// the sign of x and y: LPS = diag(-1, -1, 1) * RAS, and back. femesh keeps
// images in LPS (ct_image.hpp); a mesh given in RAS is converted to LPS for
// sampling only (the mesh written out keeps its own coordinates).
//
// parse_frame("lps" | "ras", where) is case-insensitive; anything else throws
// InputError naming `where` and the valid choices.
#pragma once

#include <string>
#include <string_view>

#include "femesh/core/types.hpp"

namespace femesh {

enum class Frame { lps, ras };

// The matrix that takes coordinates in `from` to coordinates in `to`:
// identity or diag(-1, -1, 1) (its own inverse).
Mat3 frame_change(Frame from, Frame to);

inline Vec3 convert_point(const Vec3& p, Frame from, Frame to) {
  return frame_change(from, to) * p;
}

Frame parse_frame(std::string_view text, const std::string& where);
std::string_view frame_name(Frame f);  // "lps" / "ras"

}  // namespace femesh
