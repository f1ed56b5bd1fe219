#include "femesh/mesh/hexes_within_rings.hpp"

#include <algorithm>

namespace femesh {

std::vector<Index> hexes_within_rings(const std::vector<Index>& seeds, int rings,
                                      const std::vector<Hex>& hexes,
                                      const NodeHexIncidence& incidence) {
  const Index num_hexes = static_cast<Index>(hexes.size());
  std::vector<Index> region;
  if (rings < 0) {
    region.resize(static_cast<size_t>(num_hexes));
    for (Index h = 0; h < num_hexes; ++h) region[h] = h;
    return region;
  }
  std::vector<std::uint8_t> in_region(static_cast<size_t>(num_hexes), 0);
  std::vector<std::uint8_t> seen(incidence.offsets.size() - 1, 0);
  std::vector<Index> frontier, next;
  for (Index h : seeds) {
    if (in_region[h]) continue;
    in_region[h] = 1;
    frontier.push_back(h);
  }
  region = frontier;
  for (int r = 0; r < rings && !frontier.empty(); ++r) {
    next.clear();
    for (Index h : frontier)
      for (Index n : hexes[h]) {
        if (seen[n]) continue;
        seen[n] = 1;
        for (Index a = incidence.offsets[n]; a < incidence.offsets[n + 1]; ++a) {
          const Index g = incidence.slots[a] / 8;
          if (!in_region[g]) {
            in_region[g] = 1;
            next.push_back(g);
          }
        }
      }
    region.insert(region.end(), next.begin(), next.end());
    frontier.swap(next);
  }
  std::sort(region.begin(), region.end());
  return region;
}

std::vector<Index> corners_of_hexes(const std::vector<Index>& region, const std::vector<Hex>& hexes,
                                    const std::vector<std::uint8_t>& movable) {
  std::vector<std::uint8_t> taken(movable.size(), 0);
  std::vector<Index> corners;
  for (Index h : region)
    for (Index n : hexes[h])
      if (movable[n] && !taken[n]) {
        taken[n] = 1;
        corners.push_back(n);
      }
  std::sort(corners.begin(), corners.end());
  return corners;
}

}  // namespace femesh
