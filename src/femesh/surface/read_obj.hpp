// The Wavefront OBJ reader of read_surface (VTK's dereferenced a null array on
// a face naming a texture coordinate the file does not hold: fuzz_obj).
//
// Reads the vertex positions ("v x y z [w]") and faces ("f a b c ...", each
// corner "v", "v/vt", "v//vn" or "v/vt/vn"; only the vertex index is used,
// counted from 1, or from the end when negative, as OBJ does). Every other
// statement (vt, vn, g, o, s, usemtl, mtllib, l, p, comments) is skipped, and
// a line ending in a backslash continues on the next. A face index is stored
// as given minus one, so index 0 is -1 and read_surface names it in the file's
// own numbering. Errors: InputError(where, "line N: ...").
#pragma once

#include <string>
#include <string_view>

#include "femesh/surface/polygon_soup.hpp"

namespace femesh {

// `content` is the whole file; `where` names it in errors.
PolygonSoup read_obj(const std::string& where, std::string_view content);

}  // namespace femesh
