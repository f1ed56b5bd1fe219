// RAS <-> LPS; see image_frame.hpp.
#include "femesh/image/image_frame.hpp"

#include <algorithm>
#include <cctype>

#include "femesh/core/error.hpp"

namespace femesh {

Mat3 frame_change(Frame from, Frame to) {
  if (from == to) return Mat3::Identity();
  return Vec3(-1, -1, 1).asDiagonal();
}

Frame parse_frame(std::string_view text, const std::string& where) {
  std::string t(text);
  std::transform(t.begin(), t.end(), t.begin(), [](unsigned char c) { return std::tolower(c); });
  if (t == "lps") return Frame::lps;
  if (t == "ras") return Frame::ras;
  throw InputError(where, "unknown frame '" + std::string(text) + "' (valid: lps, ras)");
}

std::string_view frame_name(Frame f) { return f == Frame::lps ? "lps" : "ras"; }

}  // namespace femesh
