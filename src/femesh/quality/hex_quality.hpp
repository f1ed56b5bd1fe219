// Per-element quality of hexahedra: every Verdict metric, validity, a summary.
//
// compute_hex_quality(nodes, hexes) evaluates, for every hex, the 20 metrics
// of kHexMetrics (hex_metric.hpp: names, Verdict's acceptable and full ranges,
// meanings) by the definitions of the Verdict manual, as VTK 9.1's Verdict
// evaluates them except where that code contradicts its own definition
// (edge_ratio, max/mean_aspect_frobenius, condition: hex_element_quality.hpp
// lists each case and why femesh does not call Verdict per element), and
//   min_corner_det      the smallest of the 8 corner determinants;
//   min_jacobian_bound  the smallest of the 27 Bernstein coefficients of det J
//                       (jacobian_bernstein.hpp), a lower bound of det J over
//                       the whole element.
// Verdict returns 1e30 where a metric is undefined (verdict::kUndefined), e.g.
// the scaled Jacobian of a hex with a zero-length edge.
//
// The size metrics (relative_size_squared, shape_and_size, shear_and_size)
// need Verdict's "average hex size". Verdict keeps it in a global
// (v_set_hex_size), which a parallel loop, or two meshes measured at once,
// cannot share; femesh passes it to each element instead: by default the mean
// Verdict volume of the hexes, as vtkMeshQuality computes it, or
// options.reference_volume. HexQuality::reference_volume records the value used.
//
// Validity: an element is invalid unless Verdict's jacobian (corners and
// centre), min_corner_det and min_jacobian_bound are all > 0, i.e. unless its
// det J is proven positive everywhere. Eight positive corners do not prove it
// (a twisted hex can fold inside, where the solver's Gauss points are); the
// bound is conservative (a coefficient <= 0 does not prove a fold, but is
// where the untangler works until none is left). The scaled Jacobian alone
// never decides (1e30 for a degenerate hex). NaN coordinates make a hex invalid.
//
// Cost: O(#H), parallel over hexes with oneTBB, no allocation per element,
// deterministic (the mean volume is summed in hex order).
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <optional>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/quality/hex_metric.hpp"

namespace femesh {

struct HexQualityOptions {
  // Verdict's average hex size for the size metrics; empty: the mean Verdict
  // volume of the hexes measured (vtkMeshQuality's choice).
  std::optional<double> reference_volume;
};

struct HexQuality {
  // values[index_of(m)][h]: metric m of hex h.
  std::array<std::vector<double>, kHexMetrics.size()> values;
  std::vector<double> min_corner_det;      // #H
  std::vector<double> min_jacobian_bound;  // #H
  double reference_volume = 0.0;           // the average size the size metrics used

  const std::vector<double>& operator[](HexMetric m) const { return values[index_of(m)]; }
  size_t num_hexes() const { return min_corner_det.size(); }
  // det J of hex h is proven positive everywhere (see the header comment).
  bool valid(size_t h) const;
};

// nodes: #N coordinates; hexes: #H hexes in VTK order. Returns every metric of
// every hex. Throws InputError naming the first hex that refers to a node
// index outside [0, #N).
HexQuality compute_hex_quality(const std::vector<Vec3>& nodes, const std::vector<Hex>& hexes,
                               const HexQualityOptions& options = {});

struct MetricSummary {
  double min = 0, mean = 0, max = 0;
  // Values Verdict leaves undefined (|value| >= 1e30) or NaN: not in the mean.
  Index num_undefined = 0;
  // Values outside the metric's acceptable range (undefined ones included);
  // 0 for a metric without one (edge_ratio, dimension, the two determinants).
  Index num_outside_acceptable = 0;
};

struct QualitySummary {
  Index num_hexes = 0;
  std::array<MetricSummary, kHexMetrics.size()> metrics;
  MetricSummary min_corner_det;
  MetricSummary min_jacobian_bound;
  double reference_volume = 0.0;
  Index num_invalid = 0;                    // not proven valid: HexQuality::valid is false
  Index num_nonpositive_jacobian = 0;       // the same count, by its older name
  Index num_invalid_at_corners = 0;         // jacobian <= 0 or min_corner_det <= 0 (a subset)
  Index num_scaled_jacobian_below_0_2 = 0;  // among all hexes, invalid ones included

  const MetricSummary& operator[](HexMetric m) const { return metrics[index_of(m)]; }
};

// Summary over all hexes; means are over the values Verdict defines (a 1e30
// shows in the maximum only). For the scaled Jacobian, Verdict's 1e30 of a
// degenerate hex is counted as -1 (it is invalid), so min/mean stay meaningful.
// Throws InputError if the arrays of q have different lengths.
QualitySummary summarize_quality(const HexQuality& q);

// The summary as JSON: {"num_hexes", "num_invalid", "num_nonpositive_jacobian",
// "num_invalid_at_corners", "num_scaled_jacobian_below_0_2", "reference_volume",
// "metrics": {"<metric_name>": {"min", "mean", "max", "num_undefined",
// "num_outside_acceptable", "acceptable": [lo, hi] or null}, ...,
// "min_corner_det": {...}, "min_jacobian_bound": {...}}}.
nlohmann::json to_json(const QualitySummary& s);

}  // namespace femesh
