// Edge chains: the classes of edges that must carry the same divisions.
//
// Two edges are tied when they are parallel within a block (the 4 edges along
// one block axis) or when they are the same edge of two blocks (same vertex
// pair). The chains are the connected classes (union-find). Setting the
// divisions of one edge sets its whole chain, so neighbouring blocks match node
// to node (IA-FEMesh paper, Table 1).
//
// Each chain has a direction (that of its first edge, from key.a to key.b);
// every edge records whether it runs against it, so a grading ratio has one
// meaning along the chain. A chain whose edges cannot be directed consistently
// (a twisted loop of blocks) is not orientable: its grading must be 1.
//
// Chains are numbered by their smallest edge key, so the numbering depends only
// on the structure (but changes with edits; address a chain by one of its
// edges). Cost: O(B log B) for B blocks.
#pragma once

#include <array>
#include <map>
#include <vector>

#include "femesh/blocks/block_divisions.hpp"
#include "femesh/blocks/block_structure.hpp"

namespace femesh {

struct ChainEdge {
  EdgeKey edge;
  bool reversed = false;  // edge's key direction runs against the chain's
};
struct BlockAxis {
  BlockId block;
  int axis = 0;  // 0 = u (i), 1 = v (j), 2 = w (k)
  auto operator<=>(const BlockAxis&) const = default;
};

struct EdgeChain {
  std::vector<ChainEdge> edges;  // ascending key; edges[0] sets the direction
  std::vector<BlockAxis> axes;   // block axes in the chain, ascending
  bool orientable = true;
};

struct EdgeChains {
  std::vector<EdgeChain> chains;
  std::map<EdgeKey, Index> chain_of_edge;
  // Per block id (empty slots: {-1,-1,-1}): the chain of each axis.
  std::vector<std::array<Index, 3>> block_axis_chain;
};

EdgeChains edge_chains(const BlockStructure& s);

// A block's divisions and grading along its axes, read from the seeds of its
// edges 0, 4, 8 (one per axis; a consistent structure has equal seeds along
// each chain). Grading is first / last element length from the block's corner
// 0 side. An edge without a seed reads as 1 division.
struct BlockSeeds {
  Divisions divisions{1, 1, 1};
  std::array<double, 3> grading{1.0, 1.0, 1.0};
};
BlockSeeds block_seeds(const BlockStructure& s, BlockId b);

// Sum over blocks of I*J*K.
std::int64_t num_hexes(const BlockStructure& s);
// Quads on the exterior block faces (faces used by one block): the hexes a
// boundary layer adds.
std::int64_t num_boundary_quads(const BlockStructure& s);

// Gives every edge without a seed the seed of its chain: that of the chain's
// smallest seeded edge (its grading turned to the edge's direction), or
// `default_divisions` (grading 1) if no edge of the chain has one. Removes the
// seeds of edges no block uses. Seeded edges keep theirs (conflicts stay for
// check_block_structure to report).
void fill_chain_seeds(BlockStructure& s, const EdgeChains& chains, Index default_divisions = 4);
void fill_chain_seeds(BlockStructure& s, Index default_divisions = 4);

}  // namespace femesh
