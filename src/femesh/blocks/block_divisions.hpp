// Mesh seeds of a block: the number of elements along each block axis.
//
// Given either explicit divisions (one number for all axes, or I,J,K) or a
// target element size H (each axis gets ceil(length / H), the length being the
// mean of the axis's 4 parallel edges). The total is checked against a stated
// element limit before any memory is allocated.
#pragma once

#include <array>
#include <optional>
#include <string>

#include "femesh/blocks/block_corners.hpp"

namespace femesh {

using Divisions = std::array<Index, 3>;

struct SeedOptions {
  std::optional<Divisions> divisions;  // at most one of divisions and element_size
  std::optional<double> element_size;
  // With neither: the element size that gives about this many hexes.
  std::int64_t default_num_hexes = 8000;
  // Refuse meshes beyond this many hexes. At about 250 bytes per hex through the
  // pipeline (nodes, connectivity, quality, export buffers), 2e7 hexes is ~5 GB.
  std::int64_t max_hexes = 20'000'000;
};

// Parses "N" or "I,J,K" (positive integers). Throws InputError on "--divisions".
Divisions parse_divisions(const std::string& text);

// Throws InputError naming the option if divisions are <= 0, the size is not a
// positive finite number, or the total exceeds max_hexes.
Divisions block_divisions(const BlockCorners& corners, const SeedOptions& options);

}  // namespace femesh
