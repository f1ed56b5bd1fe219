// Quality numbers for people; see quality_format.hpp.
#include "femesh/quality/quality_format.hpp"

#include <fmt/format.h>

#include <cmath>

namespace femesh {

std::string format_quality_number(double x) {
  if (std::isnan(x)) return "NaN";
  if (x >= verdict::kMax) return "\u221e";
  if (x <= -verdict::kMax) return "\u2212\u221e";
  if (x == 0) return "0";
  return fmt::format("{:.4g}", x);
}

std::string format_range(const MetricRange& r) {
  return "[" + format_quality_number(r.lo) + ", " + format_quality_number(r.hi) + "]";
}

}  // namespace femesh
