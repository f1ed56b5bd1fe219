// Reading a bone (or implant) surface from a file, scaled and cleaned.
//
// Formats, chosen by the extension (case-insensitive):
//   .stl  binary (checked and read here: 80-byte header, uint32 count, 50 bytes
//         a triangle; the size must match exactly) or ASCII ("solid ...", read
//         by vtkSTLReader);
//   .obj  Wavefront (vtkOBJReader);
//   .ply  Stanford, ASCII or binary (read_ply.hpp: every count checked first);
//   .vtk  legacy VTK: polydata or an unstructured grid of surface cells,
//         checked by check_legacy_vtk (core/) first, then read by
//         vtkGenericDataObjectReader;
//   .vtp  VTK XML polydata (vtkXMLPolyDataReader).
// Triangles, quads, polygons, pixels and triangle strips are read; vertices and
// lines are ignored; volume cells are an error.
// Units: the file's, times options.scale. The result is cleaned by
// clean_surface (welded, polygons split, degenerate and duplicate triangles
// dropped), whose report is returned with it. Orientation is kept as in the
// file. Complexity: linear in the file size plus the cleaning.
//
// Errors: InputError(path, reason) for a missing file, an unknown extension
// (listing the supported ones), a truncated or corrupt binary STL, an ASCII
// STL that does not parse, a reader error, a non-finite coordinate, or no
// triangles; InputError("--scale", ...) unless the scale is finite and > 0.
// Nothing is printed: VTK's messages are captured and become the reason.
#pragma once

#include <filesystem>

#include "femesh/surface/clean_surface.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct ReadSurfaceOptions {
  double scale = 1.0;  // multiplies every coordinate, e.g. 1000 for metres to mm
  CleanSurfaceOptions clean = {};
};

struct LoadedSurface {
  TriangleSurface surface;
  SurfaceCleanReport clean;
};

LoadedSurface read_surface(const std::filesystem::path& path,
                           const ReadSurfaceOptions& options = {});

}  // namespace femesh
