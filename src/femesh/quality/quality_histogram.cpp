// Histograms of quality metrics; see quality_histogram.hpp.
#include "femesh/quality/quality_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>

#include "femesh/quality/hex_metric.hpp"

namespace femesh {
namespace {

bool defined(double x) { return std::abs(x) < verdict::kUndefined; }  // false for NaN

}  // namespace

Index Histogram::num_binned() const {
  return std::accumulate(counts.begin(), counts.end(), Index{0});
}

Histogram make_histogram(std::span<const double> values, const HistogramOptions& options) {
  Histogram h;
  std::vector<double> v;
  v.reserve(values.size());
  for (double x : values) {
    if (defined(x)) {
      v.push_back(x);
    } else {
      ++h.num_undefined;
    }
  }
  if (v.empty()) return h;
  const auto [min_it, max_it] = std::minmax_element(v.begin(), v.end());
  double lo = *min_it, hi = *max_it;
  if (lo == hi) {
    h.lo = h.hi = lo;
    h.counts.assign(1, static_cast<Index>(v.size()));
    return h;
  }

  // Tukey's far-out fences: values more than fence_iqr interquartile ranges
  // beyond the quartiles are outliers, counted but not binned. Without spread
  // (more than half the values equal) nothing is clipped.
  const size_t n = v.size();
  auto value_at_rank = [&v](size_t rank) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
    return v[rank];
  };
  const double q1 = value_at_rank((n - 1) / 4), q3 = value_at_rank(3 * (n - 1) / 4);
  const double iqr = q3 - q1;
  if (iqr > 0) {
    if (options.cut_below) lo = std::max(lo, q1 - options.fence_iqr * iqr);
    if (options.cut_above) hi = std::min(hi, q3 + options.fence_iqr * iqr);
  }

  const int rice = static_cast<int>(std::ceil(2.0 * std::cbrt(static_cast<double>(n))));
  const int num_bins = std::clamp(rice, 1, std::max(1, options.max_bins));
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(static_cast<size_t>(num_bins), 0);
  const double scale = num_bins / (hi - lo);
  for (double x : v) {
    if (x < lo) {
      ++h.num_below;
    } else if (x > hi) {
      ++h.num_above;
    } else {
      const int bin = std::min(num_bins - 1, static_cast<int>((x - lo) * scale));  // hi: last bin
      ++h.counts[static_cast<size_t>(bin)];
    }
  }
  return h;
}

nlohmann::json to_json(const Histogram& h) {
  return {{"lo", h.lo},
          {"hi", h.hi},
          {"counts", h.counts},
          {"num_below", h.num_below},
          {"num_above", h.num_above},
          {"num_undefined", h.num_undefined}};
}

}  // namespace femesh
