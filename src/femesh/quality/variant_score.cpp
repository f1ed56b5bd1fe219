// See variant_score.hpp.
#include "femesh/quality/variant_score.hpp"

#include <fmt/format.h>

#include <cmath>

namespace femesh {

bool better_variant(const VariantScore& candidate, const VariantScore& incumbent) {
  if (candidate.invalid != incumbent.invalid) return candidate.invalid < incumbent.invalid;
  if (candidate.min_scaled_jacobian != incumbent.min_scaled_jacobian)
    return candidate.min_scaled_jacobian > incumbent.min_scaled_jacobian;
  return candidate.volume_error < incumbent.volume_error;
}

VariantTrial judge_variant(const VariantScore& incumbent, const VariantScore& candidate) {
  return {.ran = true,
          .first = incumbent,
          .after = candidate,
          .kept = better_variant(candidate, incumbent)};
}

double total_volume(const HexQuality& quality) {
  double v = 0.0;
  for (double x : quality[HexMetric::volume])
    if (std::abs(x) < verdict::kUndefined) v += x;
  return v;
}

VariantScore score_quality(const HexQuality& quality, const QualitySummary& summary,
                           double target_volume) {
  VariantScore s;
  s.invalid = summary.num_invalid;
  s.min_scaled_jacobian = summary[HexMetric::scaled_jacobian].min;
  if (target_volume > 0)
    s.volume_error = std::abs(total_volume(quality) - target_volume) / target_volume;
  return s;
}

VariantScore score_hexes(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                         double target_volume) {
  const HexQuality q = compute_hex_quality(nodes, hexes);
  return score_quality(q, summarize_quality(q), target_volume);
}

std::string describe(const VariantScore& s) {
  return fmt::format("{} invalid, min SJ {:.3f}, volume error {:.2f} %", s.invalid,
                     s.min_scaled_jacobian, 100 * s.volume_error);
}

}  // namespace femesh
