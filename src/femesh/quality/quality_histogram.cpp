// Histograms of quality metrics; see quality_histogram.hpp.
#include "femesh/quality/quality_histogram.hpp"

#include <algorithm>
#include <array>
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

constexpr size_t kBuckets = 4096;
constexpr size_t kCollect = 1 << 15;  // few enough values to copy and order

size_t bucket_of(double x, double a, double scale) {
  return static_cast<size_t>(std::min(static_cast<double>(kBuckets - 1), (x - a) * scale));
}

bool in_range(double x, double a, double b) { return defined(x) && a <= x && x <= b; }

// The values of ranks[0] <= ranks[1] (0-based) among the count defined
// values in [a, b], by selection on equal-width buckets: one pass counts the
// values per bucket, a second copies the (few) values of the two buckets that
// hold the ranks, and nth_element orders those. A bucket too full to copy
// (a heavy tail puts almost everything in the first one) is narrowed to its
// smallest and largest value and selected in again.
// Why not nth_element on a copy of all the values: the copy (8 MB per metric
// at 10^6 hexes, 20 metrics) is fresh memory, and first touching it costs
// more than the comparisons; these passes only read. The bucket of x,
// floor((x - a) * scale), never decreases with x (every floating-point step
// is monotonic), so a bucket holds exactly the values between its smallest
// and largest, and the ranks carry over. The results are the values
// nth_element would return.
std::array<double, 2> values_at_ranks(std::span<const double> values, double a, double b,
                                      std::array<size_t, 2> ranks, size_t count) {
  if (!(a < b)) return {a, a};  // every value in the range is equal
  const double scale = static_cast<double>(kBuckets) / (b - a);
  if (count <= kCollect || !std::isfinite(scale)) {
    std::vector<double> v;
    v.reserve(count);
    for (double x : values)
      if (in_range(x, a, b)) v.push_back(x);
    const auto r0 = v.begin() + static_cast<std::ptrdiff_t>(ranks[0]);
    std::nth_element(v.begin(), r0, v.end());
    const double first = *r0;
    if (ranks[1] == ranks[0]) return {first, first};
    const auto r1 = v.begin() + static_cast<std::ptrdiff_t>(ranks[1]);
    std::nth_element(r0 + 1, r1, v.end());  // everything after r0 is >= it
    return {first, *r1};
  }
  std::vector<size_t> counts(kBuckets, 0);
  for (double x : values)
    if (in_range(x, a, b)) ++counts[bucket_of(x, a, scale)];
  std::array<size_t, 2> bucket{}, rest{};
  for (size_t i = 0; i < 2; ++i) {
    size_t k = 0, r = ranks[i];
    while (r >= counts[k]) r -= counts[k++];
    bucket[i] = k;
    rest[i] = r;
  }
  std::array<double, 2> out{};
  std::array<std::vector<double>, 2> kept;
  for (size_t i = 0; i < 2; ++i)
    if (counts[bucket[i]] <= kCollect) kept[i].reserve(counts[bucket[i]]);
  const bool collect0 = counts[bucket[0]] <= kCollect, collect1 = counts[bucket[1]] <= kCollect;
  if (collect0 || collect1) {
    for (double x : values) {
      if (!in_range(x, a, b)) continue;
      const size_t k = bucket_of(x, a, scale);
      if (collect0 && k == bucket[0]) kept[0].push_back(x);
      if (collect1 && k == bucket[1] && bucket[1] != bucket[0]) kept[1].push_back(x);
    }
    if (collect1 && bucket[1] == bucket[0]) kept[1] = kept[0];
  }
  for (size_t i = 0; i < 2; ++i) {
    if (counts[bucket[i]] <= kCollect) {
      std::vector<double>& v = kept[i];
      const auto at = v.begin() + static_cast<std::ptrdiff_t>(rest[i]);
      std::nth_element(v.begin(), at, v.end());
      out[i] = *at;
      continue;
    }
    double lo = std::numeric_limits<double>::infinity(), hi = -lo;
    for (double x : values) {
      if (in_range(x, a, b) && bucket_of(x, a, scale) == bucket[i]) {
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
    out[i] = values_at_ranks(values, lo, hi, {rest[i], rest[i]}, counts[bucket[i]])[0];
  }
  return out;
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
  const auto [q1, q3] = values_at_ranks(values, lo, hi, {(n - 1) / 4, 3 * (n - 1) / 4}, n);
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
