// The few functions of VTK's Verdict library that femesh calls directly.
//
// Why this header exists: VTK 9.1 builds Verdict as its own shared library
// (libvtkverdict-9.1.so, CMake target VTK::verdict) with every symbol mangled
// by the prefix "vtkverdict_", but Debian's libvtk9-dev does not install
// verdict.h. The functions are plain C (extern "C", no C++ mangling), so we
// declare the ones we use here with the signature of VTK 9.1's verdict.h:
//   C_FUNC_DEF double v_hex_scaled_jacobian(int num_nodes, double coordinates[][3]);
// (checked with `nm -D libvtkverdict-9.1.so` and against verdict.h.in in VTK's
// ThirdParty/verdict). Calling them directly, rather than through
// vtkMeshQuality, avoids a vtkCell and virtual calls per element.
//
// Each takes num_nodes (8 for a linear hex) and the nodes' coordinates in VTK
// hex order, and returns the metric; coordinates are not modified (the C API
// just lacks const). Verdict returns 1e30 (VERDICT_DBL_MAX) where a metric is
// undefined, e.g. the scaled Jacobian of a hex with a zero-length edge.
// The functions keep no state (v_set_hex_size, not used, is the exception), so
// they may be called from several threads at once.
#pragma once

extern "C" {
double vtkverdict__v_hex_volume(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_jacobian(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_scaled_jacobian(int num_nodes, double coordinates[][3]);
// Not used for femesh's edge_ratio: VTK 9.1's version ignores 6 of the 12 edges
// for the maximum (see hex_quality.hpp); declared for the tests that show it.
double vtkverdict__v_hex_edge_ratio(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_max_aspect_frobenius(int num_nodes, double coordinates[][3]);
double vtkverdict__v_hex_med_aspect_frobenius(int num_nodes, double coordinates[][3]);
}

namespace femesh::verdict {

// Verdict's value for "undefined" (VERDICT_DBL_MAX in verdict.h).
inline constexpr double kUndefined = 1.0e30;

}  // namespace femesh::verdict
