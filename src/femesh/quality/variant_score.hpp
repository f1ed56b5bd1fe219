// The one acceptance rule every retry, fallback and alternative of femesh is
// judged by, and the figures it judges.
//
// A variant (another surface-quad pass, the other interior, a layer's extra
// optimization, the grid instead of the block, a finer grid) is better than
// the incumbent when it leaves
//   1. fewer invalid hexes (HexQuality::valid), then
//   2. a higher minimum scaled Jacobian (Verdict's, as the quality report
//      shows it: summarize_quality's min, a degenerate hex counted as -1), then
//   3. a smaller volume error (|mesh volume - target| / target).
// Ties keep the incumbent, so a retry must earn its place.
//
// The figures come from the same HexQuality the report is made of, so the
// value a decision used is the value the user reads (score_quality).
#pragma once

#include <string>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh {

struct VariantScore {
  Index invalid = 0;                 // hexes not proven valid
  double min_scaled_jacobian = 0.0;  // as summarize_quality reports it
  double volume_error = 0.0;         // relative; 0 where no target volume is known
};

// True if candidate is strictly better than incumbent by the rule above.
bool better_variant(const VariantScore& candidate, const VariantScore& incumbent);

// One retry judged by the rule: the incumbent's figures, the variant's, and
// whether the variant is the result. Every fallback reports one of these.
struct VariantTrial {
  bool ran = false;
  VariantScore first;  // the result before the retry
  VariantScore after;  // the retry's own
  bool kept = false;   // the retry is the result (better_variant)
};

// The trial of candidate against incumbent (ran = true).
VariantTrial judge_variant(const VariantScore& incumbent, const VariantScore& candidate);

// The score of a mesh from its quality and summary. target_volume <= 0: no
// volume error (0).
VariantScore score_quality(const HexQuality& quality, const QualitySummary& summary,
                           double target_volume);

// The same for a mesh not yet measured (compute_hex_quality, summarize_quality).
VariantScore score_hexes(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                         double target_volume);

// The sum of the hexes' Verdict volumes (the quality's volume metric).
double total_volume(const HexQuality& quality);

// "3 invalid, min SJ 0.412, volume error 1.2 %" for reports and warnings.
std::string describe(const VariantScore& score);

}  // namespace femesh
