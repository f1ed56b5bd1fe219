// Pillowing: one layer of hexes inserted along the whole boundary of a hex mesh
// (Mitchell & Tautges 1995, "Pillowing doublets"; the "buffer layer" of
// polycube meshers).
//
// A hex of a block projected onto a smooth surface whose two or three faces
// lie on it (a block edge or corner) has its faces' dihedral angle driven to
// about 180°: no placement of its nodes on the surface makes it valid. After
// the layer every hex with a node on the boundary has exactly one face there
// (the layer's), and the hexes that had several are inside, free to move.
//
// Topology: the boundary is the set of hex faces used by one hex. Every node on
// it (B of them) keeps its index and stays on the boundary; it gets an inner
// copy, numbered num_nodes + k for the k-th boundary node in ascending order,
// and every existing hex refers to the copies instead. Every boundary face
// (hex h, face f; sorted by hex, then face) becomes one new hex, numbered
// num_hexes + q: the copies of the face's corners as its bottom face, the face
// itself as its top (so it is positively oriented when h is), i.e. its face S2
// (corners 4-5-6-7) is on the boundary. Existing hexes keep their indices.
// Provenance is extended: hex_block and hex_ijk of a new hex are those of the
// hex it sits on; node_on_surface of a copy is 0.
//
// Geometry (LayerPlacement): each copy starts on the segment from its node to
// the mean centroid of the node's hexes, 2 x thickness of the way (the
// default: inside the node's hexes wherever they are star-shaped from it; on a
// grid of cubes a face node's copy is thickness x the edge inward); or moved
// inward along the boundary's vertex normal (area-weighted quad normals,
// smoothed over the boundary's edges normal_smoothing times), by thickness
// times the mean length of the node's boundary edges, and by at most
// max_inward times its shortest edge into the old interior (a node with no
// such edge, a block's own corner, takes the smallest of its boundary
// neighbours' bounds). On the shared bones the centroids did better after
// optimization (docs/benchmarks.md).
// Deterministic; cost O(#H log #H) for the boundary faces plus O(#N).
#pragma once

#include <vector>

#include "femesh/core/hex_mesh.hpp"

namespace femesh {

// Where a copy starts.
enum class LayerPlacement {
  normal,     // along the smoothed vertex normal (below)
  centroids,  // towards the mean centroid of the node's hexes, 2 x thickness of the way
};

struct BoundaryLayerOptions {
  LayerPlacement placement = LayerPlacement::centroids;
  double thickness = 0.3;    // see above
  double max_inward = 0.5;   // normal: of the node's shortest edge into the interior
  int normal_smoothing = 2;  // normal
};

struct BoundaryLayer {
  std::vector<Index> outer_nodes;  // the boundary nodes, ascending; copy of k: first_copy + k
  Index first_copy = 0;
  Index first_hex = 0;          // the new hexes are first_hex .. first_hex + base_hex.size()
  std::vector<Index> base_hex;  // per new hex: the hex it sits on
  std::vector<int> base_face;   // ... and that hex's face (element_faces.hpp numbering)
  // Per copy: the layer's thickness there, its distance from the outer node
  // to keep (thickness x the mean length of the node's boundary edges;
  // layer_thickness.hpp keeps it).
  std::vector<double> thickness;
};

// Throws InputError if a hex names a node out of range.
BoundaryLayer insert_boundary_layer(HexMesh& mesh, const BoundaryLayerOptions& options = {});

}  // namespace femesh
