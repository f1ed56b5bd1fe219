// Every Verdict metric of one hexahedron in one pass, with its validity bounds.
//
// hex_element_quality(x, reference_volume) computes, from the 8 corners x in
// VTK order, the 20 metrics of kHexMetrics by the definitions of the Verdict
// manual (SAND2007-1751) as VTK 9.1's Verdict code evaluates them, plus
//   min_corner_det      the smallest of the 8 corner determinants alpha_i (the
//                       three edges at each corner, hex::kCornerFrames);
//   min_jacobian_bound  the smallest of the 27 Bernstein coefficients of det J
//                       (jacobian_bernstein.hpp): > 0 proves det J > 0 in the
//                       whole element, not only at its corners.
// Both are in the units of det J on the unit parameter cube [0,1]^3 (L^3),
// like Verdict's jacobian.
//
// Why femesh evaluates the metrics itself instead of calling Verdict's 20
// functions (verdict_api.hpp; the tests compare every metric with them):
//   * speed: each Verdict function rebuilds the corner matrices; all 20 take
//     3.5 to 7 us per hex here, this pass shares them and takes under 1 us;
//   * thread safety: VTK 9.1's v_hex_distortion writes Verdict's global
//     Gauss-point tables and v_hex_relative_size_squared (with shape_and_size,
//     shear_and_size) reads the global set by v_set_hex_size, so neither may
//     run in a parallel loop, nor while another thread measures another mesh;
//   * three defects of VTK 9.1's code, where femesh follows the definition:
//       edge_ratio             Verdict takes the longest of only 6 of the 12
//                              edges (0-1, 1-2, 2-3, 3-0, 4-5, 5-6);
//       max_aspect_frobenius,  when a corner determinant is <= 1e-30 the
//       condition              manual's value is DBL_MAX; Verdict returns
//                              DBL_MAX / 3 = 3.3e29 (it divides after the max);
//       mean_aspect_frobenius  likewise Verdict returns (sum with one or more
//                              DBL_MAX) / 24, about 4.2e28; femesh returns 1e30.
// Where the manual is the inconsistent one, femesh keeps Verdict's code:
//   dimension   V / sqrt(2 sum |dV/dx_i|^2) (V the exact trilinear volume),
//               sqrt(3)/3 for the unit cube (the manual's table says 1 and its
//               formula V / (2 grad V) gives 0.41); 0 when every gradient is 0;
//   distortion  the minimum of det J over the 2x2x2 Gauss points and the 8
//               corners (the manual names only the Gauss points; verdict.h
//               says min |J|), 1e30 when the volume is 0; a fully inverted
//               hex has distortion 1 (det and volume are both negative);
//   shape, shear  the 8 corners only (the manual's text; its formula's index
//               runs to 8, the centre, which the code never evaluates).
// relative_size_squared, shape_and_size and shear_and_size use
// reference_volume as Verdict's average hex size (v_set_hex_size); it is 0 (and
// so are they) when reference_volume < 1e-30, as in Verdict.
//
// Every value is clamped to [-1e30, 1e30] as Verdict does; 1e30 marks an
// undefined value (a zero-length edge or axis, a folded corner, ...).
// Cost: about 70 triple and cross products, no allocation; thread safe.
#pragma once

#include <array>

#include "femesh/quality/hex_metric.hpp"
#include "femesh/quality/jacobian_bernstein.hpp"

namespace femesh {

struct HexElementQuality {
  std::array<double, kHexMetrics.size()> values;  // by index_of(HexMetric)
  double min_corner_det;
  double min_jacobian_bound;
  double corner_det_sum;  // alpha_0 + ... + alpha_7: what the size metrics measure

  double operator[](HexMetric m) const { return values[index_of(m)]; }
};

HexElementQuality hex_element_quality(const HexCorners& x, double reference_volume);

// The three size metrics from the corner determinants' sum, shape and shear
// (the element's own values) and the reference volume, as hex_element_quality
// computes them: for a mesh whose reference is its mean volume, which is
// known only once every element has been measured.
struct HexSizeMetrics {
  double relative_size_squared, shape_and_size, shear_and_size;
};
HexSizeMetrics hex_size_metrics(double corner_det_sum, double shape, double shear,
                                double reference_volume);

// Verdict's volume alone (alpha_8 / 64, the centre determinant), which the
// mean volume of a mesh, the reference of the size metrics, is made of.
double hex_verdict_volume(const HexCorners& x);

}  // namespace femesh
