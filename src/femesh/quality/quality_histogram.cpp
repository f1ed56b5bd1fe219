// Histograms of quality metrics; see quality_histogram.hpp.
#include "femesh/quality/quality_histogram.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

#include "femesh/quality/hex_metric.hpp"

namespace femesh {
namespace {

bool defined(double x) { return std::abs(x) < verdict::kUndefined; }  // false for NaN

}  // namespace

Index Histogram::num_binned() const {
  return std::accumulate(counts.begin(), counts.end(), Index{0});
}

namespace {

// The rank-th smallest (0-based) of the count defined values in [a, b], by
// selection on equal-width buckets: count the values per bucket (and each
// bucket's smallest and largest), keep the bucket that holds the rank, and
// repeat inside it until few values are left, which nth_element then orders.
// Why not nth_element on a copy of all the values: the copy (8 MB per metric
// at 10^6 hexes, 20 metrics) is fresh memory, and first touching it costs
// more than the comparisons; these passes only read. The bucket of x,
// floor((x - a) * scale), never decreases with x (every floating-point step
// is monotonic), so a bucket holds exactly the values between its smallest
// and largest and the ranks carry over. The result is the value nth_element
// would return: an element of the values at that rank.
double value_at_rank(std::span<const double> values, double a, double b, size_t rank,
                     size_t count) {
  constexpr size_t kBuckets = 4096;
  constexpr size_t kCollect = 1 << 15;  // few enough to copy and order
  std::vector<size_t> counts(kBuckets);
  std::vector<double> lows(kBuckets), highs(kBuckets);
  for (;;) {
    if (!(a < b)) return a;  // every value in the range is equal
    const double scale = static_cast<double>(kBuckets) / (b - a);
    if (count <= kCollect || !std::isfinite(scale)) {
      std::vector<double> v;
      v.reserve(count);
      for (double x : values)
        if (defined(x) && a <= x && x <= b) v.push_back(x);
      std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
      return v[rank];
    }
    std::fill(counts.begin(), counts.end(), 0);
    std::fill(lows.begin(), lows.end(), std::numeric_limits<double>::infinity());
    std::fill(highs.begin(), highs.end(), -std::numeric_limits<double>::infinity());
    for (double x : values) {
      if (!(defined(x) && a <= x && x <= b)) continue;
      const auto k = static_cast<size_t>(std::min(double(kBuckets - 1), (x - a) * scale));
      ++counts[k];
      lows[k] = std::min(lows[k], x);
      highs[k] = std::max(highs[k], x);
    }
    size_t k = 0;
    while (rank >= counts[k]) rank -= counts[k++];
    a = lows[k];
    b = highs[k];
    count = counts[k];
  }
}

}  // namespace

Histogram make_histogram(std::span<const double> values, const HistogramOptions& options) {
  Histogram h;
  double lo = std::numeric_limits<double>::infinity(), hi = -lo;
  for (double x : values) {
    if (defined(x)) {
      lo = std::min(lo, x);
      hi = std::max(hi, x);
    } else {
      ++h.num_undefined;
    }
  }
  const size_t n = values.size() - static_cast<size_t>(h.num_undefined);
  if (n == 0) return h;
  if (lo == hi) {
    h.lo = h.hi = lo;
    h.counts.assign(1, static_cast<Index>(n));
    return h;
  }

  // Tukey's far-out fences: values more than fence_iqr interquartile ranges
  // beyond the quartiles are outliers, counted but not binned. Without spread
  // (more than half the values equal) nothing is clipped.
  const double q1 = value_at_rank(values, lo, hi, (n - 1) / 4, n);
  const double q3 = value_at_rank(values, lo, hi, 3 * (n - 1) / 4, n);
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
  for (double x : values) {
    if (!defined(x)) continue;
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
