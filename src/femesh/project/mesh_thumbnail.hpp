// A small picture of a hex mesh for reports: its boundary faces drawn as an
// inline SVG, seen along the mesh's thinnest principal axis (so the picture
// shows its largest silhouette), each face shaded by how squarely it faces the
// viewer and coloured by its hex's scaled Jacobian (grey >= 0.3, orange below,
// red <= 0). Faces turned away are culled, the rest painted back to front.
// Input: #N nodes, #H hexes, a scaled Jacobian per hex (or empty: all grey).
// Cost: O(#H log #H). The root is <svg class="thumbnail" viewBox=...>.
#pragma once

#include <span>
#include <string>

#include "femesh/core/hex_mesh.hpp"

namespace femesh {

std::string mesh_thumbnail_svg(const HexMesh& mesh, std::span<const double> scaled_jacobian,
                               int width_px = 220);

}  // namespace femesh
