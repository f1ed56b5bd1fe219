// The faces of a hexahedral element by their Abaqus labels S1..S6, and the
// faces on a mesh's boundary.
//
// kFaceCorners[f] lists the corners (0-based, VTK = C3D8 order) of face S(f+1)
// counter-clockwise seen from outside, i.e. with the outward normal by the
// right-hand rule: the reverse of the order the Abaqus manual prints, whose
// normals point inward. For a C3D20, kFaceMidEdges[f] lists the face's 4
// mid-edge nodes (0-based element node numbers 8..19) in the same cycle: the
// mid-edge node between corners kFaceCorners[f][i] and kFaceCorners[f][i+1].
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "femesh/core/types.hpp"

namespace femesh {

// One face of a hex element: the element and its face label.
struct ElementFace {
  Index element = 0;      // model element index
  std::uint8_t face = 0;  // 0..5 = S1..S6
  bool operator==(const ElementFace&) const = default;
};

inline constexpr std::array<std::array<int, 4>, 6> kFaceCorners = {{
    {0, 3, 2, 1},  // S1: bottom (w = 0)
    {4, 5, 6, 7},  // S2: top (w = 1)
    {0, 1, 5, 4},  // S3: v = 0
    {1, 2, 6, 5},  // S4: u = 1
    {2, 3, 7, 6},  // S5: v = 1
    {3, 0, 4, 7},  // S6: u = 0
}};

// C3D20 mid-edge nodes 8..19 sit on edges 0-1, 1-2, 2-3, 3-0, 4-5, 5-6, 6-7,
// 7-4, 0-4, 1-5, 2-6, 3-7.
inline constexpr std::array<std::array<int, 4>, 6> kFaceMidEdges = {{
    {11, 10, 9, 8},    // S1: 0-3, 3-2, 2-1, 1-0
    {12, 13, 14, 15},  // S2: 4-5, 5-6, 6-7, 7-4
    {8, 17, 12, 16},   // S3: 0-1, 1-5, 5-4, 4-0
    {9, 18, 13, 17},   // S4: 1-2, 2-6, 6-5, 5-1
    {10, 19, 14, 18},  // S5: 2-3, 3-7, 7-6, 6-2
    {11, 16, 15, 19},  // S6: 3-0, 0-4, 4-7, 7-3
}};

// The faces of `hexes` (8 corners each) that no other hex shares, sorted by
// (hex, face); a face shared by 3 or more hexes is not on the boundary.
// Element indices are the positions in `hexes` plus `first_element`.
// Cost: O(#H log #H).
std::vector<ElementFace> boundary_element_faces(const std::vector<Hex>& hexes,
                                                Index first_element = 0);

}  // namespace femesh
