// Per-element quality of hexahedra, computed by Verdict as VTK ships it.
//
// Metrics are those of vtkMeshQuality / Verdict with their usual meanings:
//   volume, jacobian (minimum corner Jacobian determinant, Verdict's hex
//   Jacobian), scaled_jacobian (in [-1, 1]; Verdict returns 1e30 for a
//   degenerate hex), edge_ratio, max_aspect_frobenius, mean_aspect_frobenius
//   (Verdict's "med" aspect Frobenius: the mean over the 8 corners).
// All but edge_ratio come from Verdict's C functions (verdict_api.hpp).
// edge_ratio (longest / shortest of the 12 edges, 1e30 for a zero-length edge)
// is computed by femesh: VTK 9.1's Verdict takes the longest of only 6 edges
// (0-1, 1-2, 2-3, 3-0, 4-5, 5-6), so vtkMeshQuality::HexEdgeRatio of VTK 9.1
// can be smaller than femesh's (newer Verdict releases agree with femesh).
// min_corner_det is femesh's own: the smallest determinant of the 8 corner
// Jacobians (the three edges at each corner), which is what decides validity.
// An element is invalid if jacobian <= 0 or min_corner_det <= 0; the scaled
// Jacobian alone never decides (1e30 for a degenerate hex).
//
// Cost: O(#H), parallel over hexes with oneTBB, no allocation per element.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <string_view>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

enum class HexMetric {
  volume,
  jacobian,
  scaled_jacobian,
  edge_ratio,
  max_aspect_frobenius,
  mean_aspect_frobenius,
};
inline constexpr std::array<HexMetric, 6> kHexMetrics = {HexMetric::volume,
                                                         HexMetric::jacobian,
                                                         HexMetric::scaled_jacobian,
                                                         HexMetric::edge_ratio,
                                                         HexMetric::max_aspect_frobenius,
                                                         HexMetric::mean_aspect_frobenius};

// snake_case name used in JSON, VTU arrays and reports ("scaled_jacobian").
std::string_view metric_name(HexMetric m);

struct HexQuality {
  // values[m][h]: metric m (index into kHexMetrics) of hex h.
  std::array<std::vector<double>, kHexMetrics.size()> values;
  std::vector<double> min_corner_det;  // #H

  const std::vector<double>& operator[](HexMetric m) const {
    return values[static_cast<size_t>(m)];
  }
};

// nodes: #N coordinates; hexes: #H hexes in VTK order. Returns every metric of
// every hex. Throws InputError if a hex refers to a node index outside [0, #N).
HexQuality compute_hex_quality(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes);

struct MetricSummary {
  double min = 0, mean = 0, max = 0;
};

struct QualitySummary {
  Index num_hexes = 0;
  std::array<MetricSummary, kHexMetrics.size()> metrics;
  MetricSummary min_corner_det;
  Index num_nonpositive_jacobian = 0;       // jacobian <= 0 or min_corner_det <= 0
  Index num_scaled_jacobian_below_0_2 = 0;  // among all hexes, invalid ones included

  const MetricSummary& operator[](HexMetric m) const { return metrics[static_cast<size_t>(m)]; }
};

// Summary over all hexes; means are over the values Verdict defines (a 1e30
// shows in the maximum only). For the scaled Jacobian, Verdict's 1e30 of a
// degenerate hex is counted as -1 (it is invalid), so min/mean stay meaningful.
QualitySummary summarize_quality(const HexQuality& q);

// The summary as JSON: {"num_hexes", "num_nonpositive_jacobian",
// "num_scaled_jacobian_below_0_2", "metrics": {"<metric_name>": {"min", "mean",
// "max"}, ..., "min_corner_det": {...}}}.
nlohmann::json to_json(const QualitySummary& s);

}  // namespace femesh
