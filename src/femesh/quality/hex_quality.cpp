// Quality of every hex of a mesh and its summary; see hex_quality.hpp.
#include "femesh/quality/hex_quality.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>

#include "femesh/core/error.hpp"
#include "femesh/core/huge_pages.hpp"
#include "femesh/quality/hex_element_quality.hpp"

namespace femesh {
namespace {

constexpr size_t kGrain = 1024;

void check_node_indices(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes) {
  const auto num_nodes = static_cast<Index>(nodes.size());
  for (size_t h = 0; h < hexes.size(); ++h) {
    for (Index n : hexes[h]) {
      if (n < 0 || n >= num_nodes) {
        throw InputError("hex " + std::to_string(h), "node index " + std::to_string(n) +
                                                         " is outside the " +
                                                         std::to_string(num_nodes) + " nodes");
      }
    }
  }
}

HexCorners corners_of(const std::vector<Vec3>& nodes, const Hex& hex) {
  HexCorners x;
  for (size_t c = 0; c < 8; ++c) x[c] = nodes[static_cast<size_t>(hex[c])];
  return x;
}

bool undefined(double x) { return !(std::abs(x) < verdict::kUndefined); }  // NaN too

}  // namespace

bool HexQuality::valid(size_t h) const {
  // Written as x > 0 so that a NaN (from a non-finite coordinate) is invalid.
  return values[index_of(HexMetric::jacobian)][h] > 0.0 && min_corner_det[h] > 0.0 &&
         min_jacobian_bound[h] > 0.0;
}

HexQuality compute_hex_quality(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                               const HexQualityOptions& options) {
  check_node_indices(nodes, hexes);
  const size_t num_hexes = hexes.size();
  HexQuality q;
  // 22 arrays of #H doubles (176 MB at 10^6 hexes): zeroed by both threads,
  // on huge pages (first touching them 4 kB at a time cost 0.5 to 0.9 s).
  tbb::parallel_for(size_t{0}, kHexMetrics.size() + 2, [&](size_t i) {
    if (i < kHexMetrics.size()) {
      resize_with_huge_pages(q.values[i], num_hexes);
    } else {
      resize_with_huge_pages(i == kHexMetrics.size() ? q.min_corner_det : q.min_jacobian_bound,
                             num_hexes);
    }
  });

  // With the mesh's own mean volume as the reference (vtkMeshQuality's
  // choice), the size metrics wait for every volume: one pass measures all
  // the rest and keeps each hex's corner determinant sum where its relative
  // size goes, a second pass over those arrays (not the corners) finishes.
  // Why not a pass of volumes first: it gathered every hex's corners twice.
  const bool mean_reference = !options.reference_volume;
  q.reference_volume = mean_reference ? 0.0 : *options.reference_volume;
  std::array<double*, kHexMetrics.size()> out;
  for (size_t m = 0; m < out.size(); ++m) out[m] = q.values[m].data();
  double* min_corner_det = q.min_corner_det.data();
  double* min_jacobian_bound = q.min_jacobian_bound.data();
  double* corner_det_sum = out[index_of(HexMetric::relative_size_squared)];
  const double reference_volume = q.reference_volume;
  tbb::parallel_for(tbb::blocked_range<size_t>(0, num_hexes, kGrain),
                    [&](const tbb::blocked_range<size_t>& range) {
                      for (size_t h = range.begin(); h != range.end(); ++h) {
                        const HexElementQuality e =
                            hex_element_quality(corners_of(nodes, hexes[h]), reference_volume);
                        for (size_t m = 0; m < out.size(); ++m) out[m][h] = e.values[m];
                        min_corner_det[h] = e.min_corner_det;
                        min_jacobian_bound[h] = e.min_jacobian_bound;
                        if (mean_reference) corner_det_sum[h] = e.corner_det_sum;
                      }
                    });
  if (mean_reference) {
    // The mean of Verdict's volumes, summed in hex order so that the result
    // does not depend on the thread count.
    double sum = 0.0;
    for (double v : q.values[index_of(HexMetric::volume)]) sum += v;
    q.reference_volume = num_hexes > 0 ? sum / static_cast<double>(num_hexes) : 0.0;
    double* shape_and_size = out[index_of(HexMetric::shape_and_size)];
    double* shear_and_size = out[index_of(HexMetric::shear_and_size)];
    const double* shape = out[index_of(HexMetric::shape)];
    const double* shear = out[index_of(HexMetric::shear)];
    const double mean_volume = q.reference_volume;
    tbb::parallel_for(tbb::blocked_range<size_t>(0, num_hexes, 8 * kGrain),
                      [&](const tbb::blocked_range<size_t>& range) {
                        for (size_t h = range.begin(); h != range.end(); ++h) {
                          const HexSizeMetrics s =
                              hex_size_metrics(corner_det_sum[h], shape[h], shear[h], mean_volume);
                          corner_det_sum[h] = s.relative_size_squared;
                          shape_and_size[h] = s.shape_and_size;
                          shear_and_size[h] = s.shear_and_size;
                        }
                      });
  }
  return q;
}

namespace {

// min / mean / max and counts of one array; value_of maps a raw value to the
// one summarized (the scaled Jacobian's 1e30 to -1).
template <class ValueOf>
MetricSummary summarize(const std::vector<double>& v, const MetricRange* acceptable,
                        ValueOf&& value_of) {
  MetricSummary m{std::numeric_limits<double>::infinity(), 0.0,
                  -std::numeric_limits<double>::infinity()};
  double sum = 0.0;
  size_t num_defined = 0;
  for (double raw : v) {
    const double x = value_of(raw);
    m.min = std::min(m.min, x);
    m.max = std::max(m.max, x);
    if (undefined(raw)) ++m.num_undefined;
    if (acceptable != nullptr && !acceptable->contains(x)) ++m.num_outside_acceptable;
    // Verdict's 1e30 ("undefined", a degenerate hex) shows in the maximum
    // but would swamp the mean, which is over the defined values.
    if (!undefined(x)) {
      sum += x;
      ++num_defined;
    }
  }
  m.mean = num_defined > 0 ? sum / static_cast<double>(num_defined) : verdict::kUndefined;
  return m;
}

// Verdict's "undefined" scaled Jacobian belongs to a degenerate, invalid hex.
double scaled_jacobian_value(double x) { return x >= verdict::kUndefined ? -1.0 : x; }

}  // namespace

QualitySummary summarize_quality(const HexQuality& q) {
  QualitySummary s;
  const size_t num_hexes = q.min_corner_det.size();
  s.num_hexes = static_cast<Index>(num_hexes);
  s.reference_volume = q.reference_volume;
  if (q.min_jacobian_bound.size() != num_hexes) {
    throw InputError("min_jacobian_bound", "quality arrays have different lengths");
  }
  for (HexMetric m : kHexMetrics) {
    if (q[m].size() != num_hexes) {
      throw InputError(std::string(metric_name(m)), "quality arrays have different lengths");
    }
  }
  if (num_hexes == 0) return s;

  // One array per task; each is summed in order, so the result is deterministic.
  auto identity = [](double x) { return x; };
  tbb::parallel_for(size_t{0}, kHexMetrics.size() + 2, [&](size_t i) {
    if (i == kHexMetrics.size()) {
      s.min_corner_det = summarize(q.min_corner_det, nullptr, identity);
    } else if (i == kHexMetrics.size() + 1) {
      s.min_jacobian_bound = summarize(q.min_jacobian_bound, nullptr, identity);
    } else {
      const HexMetricInfo& info = kHexMetricInfo[i];
      const MetricRange* acceptable = info.has_acceptable ? &info.acceptable : nullptr;
      s.metrics[i] = info.metric == HexMetric::scaled_jacobian
                         ? summarize(q.values[i], acceptable, scaled_jacobian_value)
                         : summarize(q.values[i], acceptable, identity);
    }
  });

  const std::vector<double>& jacobian = q[HexMetric::jacobian];
  const std::vector<double>& scaled_jacobian = q[HexMetric::scaled_jacobian];
  for (size_t h = 0; h < num_hexes; ++h) {
    if (!q.valid(h)) ++s.num_invalid;
    if (!(jacobian[h] > 0.0) || !(q.min_corner_det[h] > 0.0)) ++s.num_invalid_at_corners;
    if (scaled_jacobian_value(scaled_jacobian[h]) < 0.2) ++s.num_scaled_jacobian_below_0_2;
  }
  s.num_nonpositive_jacobian = s.num_invalid;
  return s;
}

nlohmann::json to_json(const QualitySummary& s) {
  auto summary_json = [](const MetricSummary& m, const HexMetricInfo* info) {
    nlohmann::json j{{"min", m.min},
                     {"mean", m.mean},
                     {"max", m.max},
                     {"num_undefined", m.num_undefined},
                     {"num_outside_acceptable", m.num_outside_acceptable}};
    if (info != nullptr && info->has_acceptable) {
      j["acceptable"] = {info->acceptable.lo, info->acceptable.hi};
    } else {
      j["acceptable"] = nullptr;
    }
    return j;
  };
  nlohmann::json metrics = nlohmann::json::object();
  for (HexMetric m : kHexMetrics) {
    metrics[std::string(metric_name(m))] = summary_json(s[m], &metric_info(m));
  }
  metrics["min_corner_det"] = summary_json(s.min_corner_det, nullptr);
  metrics["min_jacobian_bound"] = summary_json(s.min_jacobian_bound, nullptr);
  return {{"num_hexes", s.num_hexes},
          {"num_invalid", s.num_invalid},
          {"num_nonpositive_jacobian", s.num_nonpositive_jacobian},
          {"num_invalid_at_corners", s.num_invalid_at_corners},
          {"num_scaled_jacobian_below_0_2", s.num_scaled_jacobian_below_0_2},
          {"reference_volume", s.reference_volume},
          {"metrics", metrics}};
}

}  // namespace femesh
