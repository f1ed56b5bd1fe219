// The hexahedron quality metrics of Verdict, and what each one means.
//
// One entry per metric of VTK 9.1's Verdict (libvtkverdict, `nm -D` lists
// vtkverdict__v_hex_*), in a fixed order that indexes HexQuality::values:
// the six metrics femesh had first (their indices are unchanged), then the
// others. kHexMetricInfo holds, per metric, the ranges of the Verdict manual
// (C. J. Stimpson, C. D. Ernst, P. Knupp, P. P. Pebay, D. Thompson, "The
// Verdict Geometric Quality Library", SAND2007-1751, chapter 5), the value
// for a unit cube and a one-line meaning, for reports, JSON and the CLI.
//
// Ranges use Verdict's own bounds: 1e30 is VERDICT_DBL_MAX (Verdict's
// "undefined" value, e.g. the skew of a hex with a zero-length principal
// axis), so [0.5, 1e30] reads [0.5, DBL_MAX]. A metric without an acceptable
// range in the manual (edge ratio, dimension) has has_acceptable == false.
// Where the manual contradicts itself (the full range of diagonal, the unit
// cube values of volume and dimension) the table holds the value the
// definition gives; docs/quality.md lists each case.
#pragma once

#include <array>
#include <cstddef>
#include <string_view>

namespace femesh {

enum class HexMetric {
  volume,
  jacobian,
  scaled_jacobian,
  edge_ratio,
  max_aspect_frobenius,
  mean_aspect_frobenius,  // Verdict's "med" aspect Frobenius: the mean of the 8 corners
  max_edge_ratio,
  condition,
  shape,
  relative_size_squared,
  shape_and_size,
  shear,
  shear_and_size,
  skew,
  taper,
  stretch,
  diagonal,
  dimension,
  oddy,
  distortion,
};

inline constexpr std::array<HexMetric, 20> kHexMetrics = {HexMetric::volume,
                                                          HexMetric::jacobian,
                                                          HexMetric::scaled_jacobian,
                                                          HexMetric::edge_ratio,
                                                          HexMetric::max_aspect_frobenius,
                                                          HexMetric::mean_aspect_frobenius,
                                                          HexMetric::max_edge_ratio,
                                                          HexMetric::condition,
                                                          HexMetric::shape,
                                                          HexMetric::relative_size_squared,
                                                          HexMetric::shape_and_size,
                                                          HexMetric::shear,
                                                          HexMetric::shear_and_size,
                                                          HexMetric::skew,
                                                          HexMetric::taper,
                                                          HexMetric::stretch,
                                                          HexMetric::diagonal,
                                                          HexMetric::dimension,
                                                          HexMetric::oddy,
                                                          HexMetric::distortion};

constexpr std::size_t index_of(HexMetric m) { return static_cast<std::size_t>(m); }

namespace verdict {
// Verdict's value for "undefined" and its bound of every range
// (VERDICT_DBL_MAX in verdict.h; VERDICT_DBL_MIN = 1e-30 is its zero).
inline constexpr double kUndefined = 1.0e30;
inline constexpr double kMax = 1.0e30;
inline constexpr double kMin = 1.0e-30;
}  // namespace verdict

// A closed interval [lo, hi]; +-verdict::kMax stand for Verdict's +-DBL_MAX.
struct MetricRange {
  double lo = 0, hi = 0;
  constexpr bool contains(double x) const { return lo <= x && x <= hi; }  // false for NaN
};

struct HexMetricInfo {
  HexMetric metric;
  std::string_view name;          // snake_case, as in JSON, .vtu arrays and reports
  std::string_view verdict_name;  // the Verdict function (v_hex_*) of the same metric
  std::string_view units;         // "1" (dimensionless), "L", "L^3"
  bool has_acceptable;            // false: the manual gives none ("application-dependent")
  MetricRange acceptable;         // well-shaped elements lie here
  MetricRange normal;             // every element but degenerate ones
  MetricRange full;               // every element
  double unit_cube;               // the value for the unit cube (for a mesh of unit cubes
                                  // when the metric depends on the mean size)
  bool size_dependent;            // depends on the mean volume of the mesh
  std::string_view meaning;       // one line
};

inline constexpr double kVerdictMax = verdict::kMax;

// In the order of kHexMetrics: kHexMetricInfo[index_of(m)].metric == m.
inline constexpr std::array<HexMetricInfo, kHexMetrics.size()> kHexMetricInfo = {{
    {HexMetric::volume,
     "volume",
     "v_hex_volume",
     "L^3",
     true,
     {0, kVerdictMax},
     {0, kVerdictMax},
     {-kVerdictMax, kVerdictMax},
     1.0,
     false,
     "Jacobian determinant at the centre (alpha_8 / 64): the volume of a parallelepiped"},
    {HexMetric::jacobian,
     "jacobian",
     "v_hex_jacobian",
     "L^3",
     true,
     {0, kVerdictMax},
     {0, kVerdictMax},
     {-kVerdictMax, kVerdictMax},
     1.0,
     false,
     "smallest Jacobian determinant at the 8 corners and the centre"},
    {HexMetric::scaled_jacobian,
     "scaled_jacobian",
     "v_hex_scaled_jacobian",
     "1",
     true,
     {0.5, 1},
     {-1, 1},
     {-1, kVerdictMax},
     1.0,
     false,
     "smallest corner (or centre) determinant over its three edge lengths: 1 square, <= 0 "
     "folded"},
    {HexMetric::edge_ratio,
     "edge_ratio",
     "v_hex_edge_ratio",
     "1",
     false,
     {1, kVerdictMax},
     {1, kVerdictMax},
     {1, kVerdictMax},
     1.0,
     false,
     "longest over shortest of the 12 edges"},
    {HexMetric::max_aspect_frobenius,
     "max_aspect_frobenius",
     "v_hex_max_aspect_frobenius",
     "1",
     true,
     {1, 3},
     {1, kVerdictMax},
     {1, kVerdictMax},
     1.0,
     false,
     "largest Frobenius condition number |A||A^-1| / 3 of the 8 corner matrices"},
    {HexMetric::mean_aspect_frobenius,
     "mean_aspect_frobenius",
     "v_hex_med_aspect_frobenius",
     "1",
     true,
     {1, 3},
     {1, kVerdictMax},
     {1, kVerdictMax},
     1.0,
     false,
     "mean Frobenius condition number |A||A^-1| / 3 of the 8 corner matrices"},
    {HexMetric::max_edge_ratio,
     "max_edge_ratio",
     "v_hex_max_edge_ratio",
     "1",
     true,
     {1, 1.3},
     {1, kVerdictMax},
     {1, kVerdictMax},
     1.0,
     false,
     "largest ratio of the lengths of the 3 principal axes"},
    {HexMetric::condition,
     "condition",
     "v_hex_condition",
     "1",
     true,
     {1, 3},
     {1, kVerdictMax},
     {1, kVerdictMax},
     1.0,
     false,
     "Verdict's older name of max_aspect_frobenius (the same function, the same values)"},
    {HexMetric::shape,
     "shape",
     "v_hex_shape",
     "1",
     true,
     {0.3, 1},
     {0, 1},
     {0, 1},
     1.0,
     false,
     "smallest 3 det(A)^(2/3) / |A|^2 of the 8 corners: 1 cube, 0 folded"},
    {HexMetric::relative_size_squared,
     "relative_size_squared",
     "v_hex_relative_size_squared",
     "1",
     true,
     {0.5, 1},
     {0, 1},
     {0, 1},
     1.0,
     true,
     "min(D, 1/D)^2, D = mean corner determinant over the mean volume of the mesh"},
    {HexMetric::shape_and_size,
     "shape_and_size",
     "v_hex_shape_and_size",
     "1",
     true,
     {0.2, 1},
     {0, 1},
     {0, 1},
     1.0,
     true,
     "shape times relative_size_squared"},
    {HexMetric::shear,
     "shear",
     "v_hex_shear",
     "1",
     true,
     {0.3, 1},
     {0, 1},
     {0, 1},
     1.0,
     false,
     "smallest corner scaled Jacobian, 0 when any corner is folded"},
    {HexMetric::shear_and_size,
     "shear_and_size",
     "v_hex_shear_and_size",
     "1",
     true,
     {0.2, 1},
     {0, 1},
     {0, 1},
     1.0,
     true,
     "shear times relative_size_squared"},
    {HexMetric::skew,
     "skew",
     "v_hex_skew",
     "1",
     true,
     {0, 0.5},
     {0, 1},
     {0, kVerdictMax},
     0.0,
     false,
     "largest |cosine| of the angles between the principal axes"},
    {HexMetric::taper,
     "taper",
     "v_hex_taper",
     "1",
     true,
     {0, 0.5},
     {0, kVerdictMax},
     {0, kVerdictMax},
     0.0,
     false,
     "largest cross derivative over the shorter of its two principal axes"},
    {HexMetric::stretch,
     "stretch",
     "v_hex_stretch",
     "1",
     true,
     {0.25, 1},
     {0, 1},
     {0, kVerdictMax},
     1.0,
     false,
     "sqrt(3) shortest edge over longest diagonal"},
    {HexMetric::diagonal,
     "diagonal",
     "v_hex_diagonal",
     "1",
     true,
     {0.65, 1},
     {0, 1},
     {0, kVerdictMax},
     1.0,
     false,
     "shortest over longest of the 4 body diagonals"},
    {HexMetric::dimension,
     "dimension",
     "v_hex_dimension",
     "L",
     false,
     {0, kVerdictMax},
     {0, kVerdictMax},
     {0, kVerdictMax},
     0.57735026918962573,
     false,
     "Pronto's characteristic length V / sqrt(2 |grad V|^2) for stable time steps"},
    {HexMetric::oddy,
     "oddy",
     "v_hex_oddy",
     "1",
     true,
     {0, 0.5},
     {0, kVerdictMax},
     {0, kVerdictMax},
     0.0,
     false,
     "largest deviation of the metric tensor A^T A from a multiple of I, corners and centre"},
    {HexMetric::distortion,
     "distortion",
     "v_hex_distortion",
     "1",
     true,
     {0.5, 1},
     {0, 1},
     {-kVerdictMax, kVerdictMax},
     1.0,
     false,
     "8 times the smallest det J ([-1,1]^3) at the Gauss points and corners over the volume"},
}};

constexpr const HexMetricInfo& metric_info(HexMetric m) { return kHexMetricInfo[index_of(m)]; }

namespace detail {
constexpr bool metric_tables_agree() {
  for (std::size_t i = 0; i < kHexMetrics.size(); ++i) {
    if (index_of(kHexMetrics[i]) != i || kHexMetricInfo[i].metric != kHexMetrics[i]) return false;
  }
  return true;
}
}  // namespace detail
static_assert(detail::metric_tables_agree(), "kHexMetrics and kHexMetricInfo follow the enum");

// snake_case name used in JSON, VTU arrays and reports ("scaled_jacobian").
constexpr std::string_view metric_name(HexMetric m) { return metric_info(m).name; }

}  // namespace femesh
