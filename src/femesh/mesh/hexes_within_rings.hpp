// The hexes near a set of hexes: within k node rings.
//
// Ring 0 is the seeds; ring r + 1 adds every hex sharing a node with ring r.
// Input: seeds (hex indices), rings (k >= 0, or < 0 for the whole mesh), the
// mesh's hexes and its node-hex incidence. Output: the hexes within k rings,
// ascending. Cost: O(size of the output times the node degree); two marker
// arrays of #H and #N bytes.
#pragma once

#include <cstdint>
#include <vector>

#include "femesh/mesh/node_hex_incidence.hpp"

namespace femesh {

std::vector<Index> hexes_within_rings(const std::vector<Index>& seeds, int rings,
                                      const std::vector<Hex>& hexes,
                                      const NodeHexIncidence& incidence);

// The corners of `region`'s hexes with movable[n] != 0, ascending.
std::vector<Index> corners_of_hexes(const std::vector<Index>& region, const std::vector<Hex>& hexes,
                                    const std::vector<std::uint8_t>& movable);

}  // namespace femesh
