// The Stanford PLY reader of read_surface (VTK's corrupts memory on files
// whose counts do not match their contents).
//
// Reads ASCII, binary_little_endian and binary_big_endian 1.0: the "vertex"
// element's x, y, z (any numeric type) and the "face" element's list
// "vertex_indices" (or "vertex_index"); every other element and property is
// skipped. Every declared count is checked against the bytes left in the file
// before anything is allocated, so a file cannot make it allocate more than a
// small multiple of its own size. Errors: InputError(where, reason) naming the
// element, row or property: a bad header, a count the file cannot hold, a
// truncated row, a negative or out-of-range vertex index, trailing garbage is
// ignored as PLY readers do.
#pragma once

#include <string>
#include <string_view>

#include "femesh/surface/polygon_soup.hpp"

namespace femesh {

// `content` is the whole file; `where` names it in errors.
PolygonSoup read_ply(const std::string& where, std::string_view content);

}  // namespace femesh
