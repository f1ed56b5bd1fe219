// Derived topology of a block structure: its unique edges and faces, each with
// the blocks that use it.
//
// An edge is a vertex pair (EdgeKey); a face is the sorted set of its 4 vertex
// ids. Both are listed in ascending key order, so the lists (and the indices
// into them) depend only on the structure. Edges and faces are named by their
// vertex ids, which are stable across edits; the indices here are not.
//
// Preconditions: blocks refer to live vertices (check_block_structure reports
// the others; they are skipped here). Cost: O(B log B) for B blocks.
#pragma once

#include <array>
#include <map>
#include <vector>

#include "femesh/blocks/block_structure.hpp"

namespace femesh {

using FaceKey = std::array<VertexId, 4>;  // sorted ascending

// A face of a block: side in 0..5 = the index into hex::kFaces
// (u=0, u=1, v=0, v=1, w=0, w=1).
struct BlockFace {
  BlockId block;
  int side = 0;
  auto operator<=>(const BlockFace&) const = default;
};
struct BlockEdge {
  BlockId block;
  int local_edge = 0;  // index into hex::kEdges
};

struct TopologyEdge {
  EdgeKey key;
  std::vector<BlockEdge> uses;
};
struct TopologyFace {
  FaceKey key;
  std::vector<BlockFace> uses;  // 1 = exterior, 2 = interior, > 2 is an error
};

struct BlockTopology {
  std::vector<TopologyEdge> edges;  // ascending key
  std::vector<TopologyFace> faces;  // ascending key
  std::map<EdgeKey, Index> edge_index;
  std::map<FaceKey, Index> face_index;
};

FaceKey face_key(const Block& b, int side);
// The 4 vertex ids of a block face in its outward (counter-clockwise) order.
std::array<VertexId, 4> face_vertices(const Block& b, int side);

BlockTopology block_topology(const BlockStructure& s);

}  // namespace femesh
