// Writing a triangle surface as a binary STL (the format every segmentation
// tool and mesher reads), atomically. Coordinates are stored as float32, as
// the format requires.
#pragma once

#include <filesystem>

#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

void write_surface_stl(const std::filesystem::path& path, const TriangleSurface& surface);

}  // namespace femesh
