// The numbering of a hexahedron's corners, edges and faces, drawn once.
//
// Used by blocks (8 corner vertices), by meshing (structured grids inside a
// block) and by quality and export (VTK_HEXAHEDRON = Abaqus C3D8 order).
//
//          w
//          |
//        7-----------6          corner c sits at parametric (u,v,w) = kCornerUvw[c]
//       /|          /|          in the unit cube [0,1]^3 of the block;
//      4-----------5 |   v      u runs 0->1, v runs 0->3, w runs 0->4.
//      | |         | | /
//      | 3---------|-2
//      |/          |/
//      0-----------1 --- u
//
// Faces are listed with outward normals (counter-clockwise seen from outside),
// in the order u=0, u=1, v=0, v=1, w=0, w=1; Abaqus face labels S1..S6 differ
// and live with the exporters.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace femesh::hex {

inline constexpr std::array<std::array<int, 3>, 8> kCornerUvw = {
    {{0, 0, 0}, {1, 0, 0}, {1, 1, 0}, {0, 1, 0}, {0, 0, 1}, {1, 0, 1}, {1, 1, 1}, {0, 1, 1}}};

// Corner of the unit cube at (u,v,w) in {0,1}^3.
constexpr int corner_at(int u, int v, int w) {
  constexpr std::array<std::array<int, 2>, 4> bottom_top = {{{0, 4}, {1, 5}, {3, 7}, {2, 6}}};
  return bottom_top[static_cast<std::size_t>(u + 2 * v)][static_cast<std::size_t>(w)];
}

// The 12 edges as corner pairs; edges 4*a .. 4*a+3 run along axis a (u, v, w).
inline constexpr std::array<std::array<int, 2>, 12> kEdges = {{{0, 1},
                                                               {3, 2},
                                                               {4, 5},
                                                               {7, 6},  // along u
                                                               {0, 3},
                                                               {1, 2},
                                                               {4, 7},
                                                               {5, 6},  // along v
                                                               {0, 4},
                                                               {1, 5},
                                                               {3, 7},
                                                               {2, 6}}};  // along w

// The 6 faces, outward oriented.
inline constexpr std::array<std::array<int, 4>, 6> kFaces = {{{0, 4, 7, 3},    // u = 0
                                                              {1, 2, 6, 5},    // u = 1
                                                              {0, 1, 5, 4},    // v = 0
                                                              {3, 7, 6, 2},    // v = 1
                                                              {0, 3, 2, 1},    // w = 0
                                                              {4, 5, 6, 7}}};  // w = 1

// For each corner, its three neighbours along +u, +v, +w directions of the
// corner's own right-handed frame, so that det[e1 e2 e3] > 0 at every corner
// of a positively oriented hex (Verdict's corner Jacobians use the same).
inline constexpr std::array<std::array<int, 3>, 8> kCornerFrames = {
    {{1, 3, 4}, {2, 0, 5}, {3, 1, 6}, {0, 2, 7}, {7, 5, 0}, {4, 6, 1}, {5, 7, 2}, {6, 4, 3}}};

}  // namespace femesh::hex
