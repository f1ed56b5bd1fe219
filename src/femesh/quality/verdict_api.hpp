// Verdict's hexahedron functions, as VTK 9.1 ships them, for the tests and
// benchmarks that compare femesh's metrics with Verdict's own code.
//
// Why this header exists: VTK 9.1 builds Verdict as its own shared library
// (libvtkverdict-9.1.so, CMake target VTK::verdict) with every symbol mangled
// by the prefix "vtkverdict_", but Debian's libvtk9-dev does not install
// verdict.h. The functions are plain C (extern "C", no C++ mangling), so we
// declare them here with the signature of VTK 9.1's verdict.h:
//   C_FUNC_DEF double v_hex_scaled_jacobian(int num_nodes, double coordinates[][3]);
// (checked with `nm -D libvtkverdict-9.1.so | grep hex`: these 20 metrics,
// v_hex_quality and v_set_hex_size are all of its hex symbols).
//
// The library does not call them per element (hex_element_quality.hpp says
// why: speed, three defects, and global state); link VTK::verdict to use them.
// Each takes num_nodes (8 for a linear hex) and the nodes' coordinates in VTK
// hex order, and returns the metric; coordinates are not modified (the C API
// just lacks const). Verdict returns 1e30 (VERDICT_DBL_MAX) where a metric is
// undefined, e.g. the scaled Jacobian of a hex with a zero-length edge.
// Not thread safe: v_hex_distortion writes Verdict's global Gauss-point tables,
// and the size metrics read the global set by v_set_hex_size (Verdict's
// average hex volume, 0 until set).
#pragma once

extern "C" {
double vtkverdict__v_hex_volume(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_jacobian(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_scaled_jacobian(int num_nodes, double coordinates[][3]);
// VTK 9.1's version ignores 6 of the 12 edges for the maximum (see
// hex_element_quality.hpp); declared for the tests that show it.
double vtkverdict__v_hex_edge_ratio(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_max_edge_ratio(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_max_aspect_frobenius(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_med_aspect_frobenius(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_condition(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_shape(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_relative_size_squared(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_shape_and_size(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_shear(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_shear_and_size(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_skew(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_taper(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_stretch(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_diagonal(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_dimension(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_oddy(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_distortion(int num_nodes, double coordinates[][3]);
void vtkverdict__v_set_hex_size(double size);
}

#include "femesh/quality/hex_metric.hpp"  // verdict::kUndefined, HexMetric

namespace femesh::verdict {

using HexFunction = double (*)(int, double[][3]);

// Verdict's function of metric m (the definitions femesh computes).
inline HexFunction hex_function(HexMetric m) {
  switch (m) {
    case HexMetric::volume:
      return vtkverdict__v_hex_volume;
    case HexMetric::jacobian:
      return vtkverdict__v_hex_jacobian;
    case HexMetric::scaled_jacobian:
      return vtkverdict__v_hex_scaled_jacobian;
    case HexMetric::edge_ratio:
      return vtkverdict__v_hex_edge_ratio;
    case HexMetric::max_aspect_frobenius:
      return vtkverdict__v_hex_max_aspect_frobenius;
    case HexMetric::mean_aspect_frobenius:
      return vtkverdict__v_hex_med_aspect_frobenius;
    case HexMetric::max_edge_ratio:
      return vtkverdict__v_hex_max_edge_ratio;
    case HexMetric::condition:
      return vtkverdict__v_hex_condition;
    case HexMetric::shape:
      return vtkverdict__v_hex_shape;
    case HexMetric::relative_size_squared:
      return vtkverdict__v_hex_relative_size_squared;
    case HexMetric::shape_and_size:
      return vtkverdict__v_hex_shape_and_size;
    case HexMetric::shear:
      return vtkverdict__v_hex_shear;
    case HexMetric::shear_and_size:
      return vtkverdict__v_hex_shear_and_size;
    case HexMetric::skew:
      return vtkverdict__v_hex_skew;
    case HexMetric::taper:
      return vtkverdict__v_hex_taper;
    case HexMetric::stretch:
      return vtkverdict__v_hex_stretch;
    case HexMetric::diagonal:
      return vtkverdict__v_hex_diagonal;
    case HexMetric::dimension:
      return vtkverdict__v_hex_dimension;
    case HexMetric::oddy:
      return vtkverdict__v_hex_oddy;
    case HexMetric::distortion:
      return vtkverdict__v_hex_distortion;
  }
  return nullptr;
}

}  // namespace femesh::verdict
