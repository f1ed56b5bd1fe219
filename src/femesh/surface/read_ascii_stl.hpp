// The ASCII STL reader of read_surface (vtkSTLReader ran for minutes on a
// few malformed lines: fuzz_stl, a timeout).
//
// Reads "solid NAME", then facets: "facet normal nx ny nz", "outer loop",
// "vertex x y z" (three or more), "endloop", "endfacet"; then "endsolid
// [NAME]", possibly followed by further solids. Keywords are case-insensitive;
// the normals are ignored (read_surface orients the surface itself). Each
// vertex becomes a point of its own, as vtkSTLReader with merging off gave:
// clean_surface welds and counts them. Errors: InputError(where, "line N:
// ...") naming what was expected.
#pragma once

#include <string>
#include <string_view>

#include "femesh/surface/polygon_soup.hpp"

namespace femesh {

// `content` is the whole file; `where` names it in errors.
PolygonSoup read_ascii_stl(const std::string& where, std::string_view content);

}  // namespace femesh
