// Verdict quality of hexahedra and its summary; see hex_quality.hpp.
#include "femesh/quality/hex_quality.hpp"

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include "femesh/blocks/hex_convention.hpp"
#include "femesh/core/error.hpp"
#include "femesh/quality/verdict_api.hpp"

namespace femesh {
namespace {

constexpr size_t index_of(HexMetric m) { return static_cast<size_t>(m); }

// Smallest of the 8 corner determinants det[e1 e2 e3], e_k = x[frame[k]] - x[c].
double min_corner_determinant(const double x[8][3]) {
  double smallest = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 8; ++c) {
    const auto& f = hex::kCornerFrames[static_cast<size_t>(c)];
    double e[3][3];
    for (int k = 0; k < 3; ++k) {
      for (int d = 0; d < 3; ++d) e[k][d] = x[f[static_cast<size_t>(k)]][d] - x[c][d];
    }
    const double det = e[0][0] * (e[1][1] * e[2][2] - e[1][2] * e[2][1]) -
                       e[0][1] * (e[1][0] * e[2][2] - e[1][2] * e[2][0]) +
                       e[0][2] * (e[1][0] * e[2][1] - e[1][1] * e[2][0]);
    smallest = std::min(smallest, det);
  }
  return smallest;
}

// Longest over shortest of the 12 edges, Verdict's definition; 1e30 when an
// edge has zero length. Computed here because VTK 9.1's v_hex_edge_ratio takes
// its maximum over edges 0-1, 1-2, 2-3, 3-0, 4-5 and 5-6 only (a bug of that
// Verdict version: a hex stretched along 0-4 gets edge ratio 1).
double edge_ratio_of(const double x[8][3]) {
  double shortest = std::numeric_limits<double>::infinity(), longest = 0.0;
  for (const auto& e : hex::kEdges) {
    double l2 = 0.0;
    for (int d = 0; d < 3; ++d) {
      const double t = x[e[1]][d] - x[e[0]][d];
      l2 += t * t;
    }
    shortest = std::min(shortest, l2);
    longest = std::max(longest, l2);
  }
  if (shortest < 1e-30) return verdict::kUndefined;  // VERDICT_DBL_MIN
  return std::sqrt(longest / shortest);
}

}  // namespace

std::string_view metric_name(HexMetric m) {
  switch (m) {
    case HexMetric::volume:
      return "volume";
    case HexMetric::jacobian:
      return "jacobian";
    case HexMetric::scaled_jacobian:
      return "scaled_jacobian";
    case HexMetric::edge_ratio:
      return "edge_ratio";
    case HexMetric::max_aspect_frobenius:
      return "max_aspect_frobenius";
    case HexMetric::mean_aspect_frobenius:
      return "mean_aspect_frobenius";
  }
  return "unknown";
}

HexQuality compute_hex_quality(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes) {
  const size_t num_hexes = hexes.size();
  HexQuality q;
  for (auto& v : q.values) v.resize(num_hexes);
  q.min_corner_det.resize(num_hexes);

  const auto num_nodes = static_cast<Index>(nodes.size());
  double* volume = q.values[index_of(HexMetric::volume)].data();
  double* jacobian = q.values[index_of(HexMetric::jacobian)].data();
  double* scaled_jacobian = q.values[index_of(HexMetric::scaled_jacobian)].data();
  double* edge_ratio = q.values[index_of(HexMetric::edge_ratio)].data();
  double* max_aspect = q.values[index_of(HexMetric::max_aspect_frobenius)].data();
  double* mean_aspect = q.values[index_of(HexMetric::mean_aspect_frobenius)].data();
  double* min_corner_det = q.min_corner_det.data();

  tbb::parallel_for(
      tbb::blocked_range<size_t>(0, num_hexes, 1024), [&](const tbb::blocked_range<size_t>& range) {
        double x[8][3];
        for (size_t h = range.begin(); h != range.end(); ++h) {
          for (int c = 0; c < 8; ++c) {
            const Index n = hexes[h][static_cast<size_t>(c)];
            if (n < 0 || n >= num_nodes) {
              throw InputError("hex " + std::to_string(h),
                               "node index " + std::to_string(n) + " is outside the " +
                                   std::to_string(num_nodes) + " nodes");
            }
            const Vec3& p = nodes[static_cast<size_t>(n)];
            x[c][0] = p[0];
            x[c][1] = p[1];
            x[c][2] = p[2];
          }
          volume[h] = vtkverdict__v_hex_volume(8, x);
          jacobian[h] = vtkverdict__v_hex_jacobian(8, x);
          scaled_jacobian[h] = vtkverdict__v_hex_scaled_jacobian(8, x);
          edge_ratio[h] = edge_ratio_of(x);
          max_aspect[h] = vtkverdict__v_hex_max_aspect_frobenius(8, x);
          mean_aspect[h] = vtkverdict__v_hex_med_aspect_frobenius(8, x);
          min_corner_det[h] = min_corner_determinant(x);
        }
      });
  return q;
}

QualitySummary summarize_quality(const HexQuality& q) {
  QualitySummary s;
  const size_t num_hexes = q.min_corner_det.size();
  s.num_hexes = static_cast<Index>(num_hexes);
  if (num_hexes == 0) return s;

  auto summarize = [num_hexes](const std::vector<double>& v, auto&& value_of) {
    MetricSummary m{std::numeric_limits<double>::infinity(), 0.0,
                    -std::numeric_limits<double>::infinity()};
    double sum = 0.0;
    size_t num_defined = 0;
    for (size_t h = 0; h < num_hexes; ++h) {
      const double x = value_of(v[h]);
      m.min = std::min(m.min, x);
      m.max = std::max(m.max, x);
      // Verdict's 1e30 ("undefined", a degenerate hex) shows in the maximum
      // but would swamp the mean, which is over the defined values.
      if (x < verdict::kUndefined) {
        sum += x;
        ++num_defined;
      }
    }
    m.mean = num_defined > 0 ? sum / static_cast<double>(num_defined) : verdict::kUndefined;
    return m;
  };
  auto identity = [](double x) { return x; };
  // Verdict's "undefined" scaled Jacobian belongs to a degenerate, invalid hex.
  auto scaled_jacobian_value = [](double x) { return x >= verdict::kUndefined ? -1.0 : x; };

  for (HexMetric m : kHexMetrics) {
    const std::vector<double>& v = q[m];
    if (v.size() != num_hexes) {
      throw InputError(std::string(metric_name(m)), "quality arrays have different lengths");
    }
    s.metrics[index_of(m)] = m == HexMetric::scaled_jacobian ? summarize(v, scaled_jacobian_value)
                                                             : summarize(v, identity);
  }
  s.min_corner_det = summarize(q.min_corner_det, identity);

  const std::vector<double>& jacobian = q[HexMetric::jacobian];
  const std::vector<double>& scaled_jacobian = q[HexMetric::scaled_jacobian];
  for (size_t h = 0; h < num_hexes; ++h) {
    // Written as !(x > 0) so that a NaN (from a non-finite coordinate) counts as invalid.
    if (!(jacobian[h] > 0.0) || !(q.min_corner_det[h] > 0.0)) ++s.num_nonpositive_jacobian;
    if (scaled_jacobian_value(scaled_jacobian[h]) < 0.2) ++s.num_scaled_jacobian_below_0_2;
  }
  return s;
}

nlohmann::json to_json(const QualitySummary& s) {
  auto summary_json = [](const MetricSummary& m) {
    return nlohmann::json{{"min", m.min}, {"mean", m.mean}, {"max", m.max}};
  };
  nlohmann::json metrics = nlohmann::json::object();
  for (HexMetric m : kHexMetrics) metrics[std::string(metric_name(m))] = summary_json(s[m]);
  metrics["min_corner_det"] = summary_json(s.min_corner_det);
  return {{"num_hexes", s.num_hexes},
          {"num_nonpositive_jacobian", s.num_nonpositive_jacobian},
          {"num_scaled_jacobian_below_0_2", s.num_scaled_jacobian_below_0_2},
          {"metrics", metrics}};
}

}  // namespace femesh
