// Face and edge structure of a hex mesh: what a solver needs to be sound.
//
// check_hex_topology(mesh) counts
//   num_faces                        unique quad faces (a face is its 4 nodes as a set),
//   num_boundary_faces               faces used by exactly one hex,
//   num_faces_shared_by_more_than_two faces used by 3 or more hexes (non-manifold),
//   num_boundary_edges_not_shared_by_two
//                                    edges of boundary quads not used by exactly
//                                    2 boundary quads (0 for a closed boundary),
//   num_unused_nodes                 nodes no hex refers to,
//   num_duplicate_hexes              hexes with the same 8 nodes (as a set) as an
//                                    earlier hex.
// boundary_quads(mesh) returns the boundary faces, oriented outward (counter-
// clockwise seen from outside the hex that owns them, hex::kFaces), ordered by
// hex then by face of hex::kFaces.
//
// Input: mesh.nodes (#N) and mesh.hexes (#H, VTK order); nothing else is read.
// Throws InputError if a hex refers to a node outside [0, #N).
// Cost: O(#H) time (face uses grouped by their smallest node by counting, a
// dozen per group sorted; likewise hexes), O(#H) memory; parallel.
#pragma once

#include <array>
#include <nlohmann/json.hpp>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/core/hex_mesh.hpp"

namespace femesh {

struct HexTopologyReport {
  Index num_faces = 0;  // unique
  Index num_boundary_faces = 0;
  Index num_faces_shared_by_more_than_two = 0;
  Index num_boundary_edges_not_shared_by_two =
      0;  // boundary quad edges not used by exactly 2 boundary quads
  Index num_unused_nodes = 0;
  Index num_duplicate_hexes = 0;

  // Every boundary edge is shared by exactly two boundary quads (true for an
  // empty mesh). Non-manifold faces are reported separately.
  bool boundary_closed() const { return num_boundary_edges_not_shared_by_two == 0; }
};

HexTopologyReport check_hex_topology(const HexMesh& mesh);

std::vector<std::array<Index, 4>> boundary_quads(const HexMesh& mesh);

// The report as JSON, every count by its field name plus "boundary_closed".
nlohmann::json to_json(const HexTopologyReport& r);

}  // namespace femesh
