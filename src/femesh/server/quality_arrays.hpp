// The per-hex quality arrays of a build, by name, for GET /api/quality.
//
// The names are those of kHexMetricInfo (hex_metric.hpp: "scaled_jacobian",
// "volume", ...) in its order, then "min_corner_det" and "min_jacobian_bound";
// a name's position in quality_array_names() is the index the quality buffer's
// header carries (mesh_buffers.hpp).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "femesh/quality/hex_quality.hpp"

namespace femesh {

std::vector<std::string> quality_array_names();

struct QualityArray {
  std::uint32_t index = 0;  // in quality_array_names()
  const std::vector<double>* values = nullptr;
};

// The array of that name in q; throws InputError("metric", "unknown metric
// \"...\"; valid: ...") for any other name.
QualityArray quality_array(const HexQuality& q, const std::string& name);

}  // namespace femesh
