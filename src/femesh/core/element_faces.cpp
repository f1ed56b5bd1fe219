// Boundary faces by Abaqus label; see element_faces.hpp.
#include "femesh/core/element_faces.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>

namespace femesh {

std::vector<ElementFace> boundary_element_faces(const std::vector<Hex>& hexes,
                                                Index first_element) {
  // A face is its 4 nodes as a sorted key; equal keys are the same face.
  struct Key {
    std::array<Index, 4> nodes;
    Index hex;
    std::uint8_t face;
  };
  std::vector<Key> keys(6 * hexes.size());
  for (size_t h = 0; h < hexes.size(); ++h) {
    for (std::uint8_t f = 0; f < 6; ++f) {
      Key& k = keys[6 * h + f];
      for (int i = 0; i < 4; ++i) k.nodes[i] = hexes[h][kFaceCorners[f][i]];
      std::sort(k.nodes.begin(), k.nodes.end());
      k.hex = static_cast<Index>(h);
      k.face = f;
    }
  }
  tbb::parallel_sort(keys.begin(), keys.end(), [](const Key& a, const Key& b) {
    return a.nodes != b.nodes ? a.nodes < b.nodes
                              : (a.hex != b.hex ? a.hex < b.hex : a.face < b.face);
  });
  std::vector<ElementFace> out;
  for (size_t i = 0; i < keys.size();) {
    size_t j = i + 1;
    while (j < keys.size() && keys[j].nodes == keys[i].nodes) ++j;
    if (j == i + 1) out.push_back({keys[i].hex + first_element, keys[i].face});
    i = j;
  }
  std::sort(out.begin(), out.end(), [](const ElementFace& a, const ElementFace& b) {
    return a.element != b.element ? a.element < b.element : a.face < b.face;
  });
  return out;
}

}  // namespace femesh
