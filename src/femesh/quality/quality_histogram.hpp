// A histogram of one quality metric over a mesh, for reports.
//
// make_histogram(values) bins the defined values (finite, |x| < 1e30) into
// equal-width bins over [lo, hi]:
//   * [lo, hi] is [min, max] of the defined values, cut at Tukey's far-out
//     fences Q1 - 3 IQR and Q3 + 3 IQR (quartiles Q1, Q3, IQR = Q3 - Q1): the
//     few outliers beyond them (an oddy of 10^4 among values below 1) are
//     counted in num_below / num_above instead of squeezing every bar into
//     one; a normal distribution is cut only 4.7 standard deviations out, a
//     uniform one never; without spread (IQR = 0) nothing is cut;
//   * the number of bins is Rice's rule 2 n^(1/3), at most options.max_bins, 1
//     when every value is the same;
//   * Verdict's undefined values (1e30) and NaNs are counted in num_undefined,
//     never binned: a bar at 1e30 would flatten the rest.
// Input: #H values. Cost: O(#H): a few passes that only read the values (the
// quartiles by selection on buckets), no copy of them.
#pragma once

#include <nlohmann/json.hpp>
#include <span>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

struct HistogramOptions {
  int max_bins = 40;
  double fence_iqr = 3.0;  // outliers lie this many interquartile ranges beyond the quartiles
  // Which sides may be cut. The report cuts only where the metric's normal
  // range is unbounded (edge ratios above, not scaled Jacobians below 0: the
  // few folded elements are what matters there).
  bool cut_below = true;
  bool cut_above = true;
};

struct Histogram {
  double lo = 0, hi = 0;      // the binned range
  std::vector<Index> counts;  // equal-width bins over [lo, hi]; empty without defined values
  Index num_below = 0;        // defined values < lo (clipped)
  Index num_above = 0;        // defined values > hi (clipped)
  Index num_undefined = 0;    // |x| >= 1e30 or NaN

  double bin_width() const {
    return counts.empty() ? 0.0 : (hi - lo) / static_cast<double>(counts.size());
  }
  Index num_binned() const;
};

Histogram make_histogram(std::span<const double> values, const HistogramOptions& options = {});

// {"lo", "hi", "counts": [...], "num_below", "num_above", "num_undefined"}.
nlohmann::json to_json(const Histogram& h);

}  // namespace femesh
