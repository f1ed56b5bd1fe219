// See quality_arrays.hpp.
#include "femesh/server/quality_arrays.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include "femesh/core/error.hpp"

namespace femesh {

std::vector<std::string> quality_array_names() {
  std::vector<std::string> names;
  for (const HexMetricInfo& info : kHexMetricInfo) names.emplace_back(info.name);
  names.emplace_back("min_corner_det");
  names.emplace_back("min_jacobian_bound");
  return names;
}

QualityArray quality_array(const HexQuality& q, const std::string& name) {
  for (std::size_t i = 0; i < kHexMetricInfo.size(); ++i) {
    if (kHexMetricInfo[i].name == name) {
      return {static_cast<std::uint32_t>(i), &q[kHexMetricInfo[i].metric]};
    }
  }
  const auto n = static_cast<std::uint32_t>(kHexMetricInfo.size());
  if (name == "min_corner_det") return {n, &q.min_corner_det};
  if (name == "min_jacobian_bound") return {n + 1, &q.min_jacobian_bound};
  throw InputError("metric", fmt::format("unknown metric \"{}\"; valid: {}", name,
                                         fmt::join(quality_array_names(), ", ")));
}

}  // namespace femesh
