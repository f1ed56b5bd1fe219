// The block structure: a value holding vertices, blocks and edge seeds.
//
// A multiblock structure is a set of hexahedral blocks sharing vertices (and so
// edges and faces). It is a plain value: vertices and blocks are referred to by
// integer ids, never by reference, so a copy is a snapshot (undo, history).
//
// Ids. vertices[i] is the vertex with id i and blocks[i] the block with id i;
// a removed item leaves an empty slot (std::nullopt), so no edit renumbers the
// others. Trailing empty slots are dropped (trim_tail), so an id larger than
// every live id may be reused by a later edit; ids printed for a structure
// therefore stay valid for it and for every snapshot of its history.
//
// Blocks list their 8 corner vertex ids in hex_convention (VTK / C3D8) order.
//
// Seeds. Divisions and grading are not stored per block but per edge, keyed
// by the edge's two vertex ids (smaller first): edges tied into one chain
// (edge_chains.hpp) carry the same divisions, so neighbouring blocks match node
// to node. A seed's grading is the ratio first / last element length along the
// edge directed from its smaller to its larger vertex id.
#pragma once

#include <array>
#include <compare>
#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "femesh/blocks/block_corners.hpp"
#include "femesh/core/types.hpp"

namespace femesh {

struct VertexId {
  std::int32_t value = -1;
  auto operator<=>(const VertexId&) const = default;
};
struct BlockId {
  std::int32_t value = -1;
  auto operator<=>(const BlockId&) const = default;
};

struct Vertex {
  Vec3 position = Vec3::Zero();
  bool locked = false;  // a locked vertex refuses to move
  bool operator==(const Vertex& o) const { return position == o.position && locked == o.locked; }
};

struct Block {
  std::array<VertexId, 8> vertices;  // hex_convention corner order
  bool operator==(const Block&) const = default;
};

// An undirected edge: its two vertex ids, smaller first.
struct EdgeKey {
  VertexId a, b;
  auto operator<=>(const EdgeKey&) const = default;
};
EdgeKey make_edge_key(VertexId p, VertexId q);

// Divisions (elements along the edge, > 0) and grading (first / last element
// length along the edge from key.a to key.b, > 0; 1 = uniform).
struct EdgeSeed {
  Index divisions = 1;
  double grading = 1.0;
  bool operator==(const EdgeSeed&) const = default;
};

struct BlockStructure {
  std::vector<std::optional<Vertex>> vertices;  // index = VertexId.value
  std::vector<std::optional<Block>> blocks;     // index = BlockId.value
  std::map<EdgeKey, EdgeSeed> seeds;            // per edge; see the header comment

  bool operator==(const BlockStructure&) const = default;

  // Lookup that throws InputError ("vertex 12: no such vertex (ids 0..40)").
  const Vertex& vertex(VertexId id) const;
  Vertex& vertex(VertexId id);
  const Block& block(BlockId id) const;
  bool has_vertex(VertexId id) const;
  bool has_block(BlockId id) const;

  VertexId add_vertex(const Vertex& v);
  BlockId add_block(const Block& b);

  std::vector<VertexId> vertex_ids() const;  // live ids, ascending
  std::vector<BlockId> block_ids() const;    // live ids, ascending
  Index num_vertices() const;                // live vertices
  Index num_blocks() const;                  // live blocks

  // The 8 corner positions of a block.
  BlockCorners corners(BlockId id) const;

  // Drops trailing empty slots of vertices and blocks.
  void trim_tail();
};

// Names used in messages: "vertex 12", "block 7", "edge 3-9".
std::string item_name(VertexId id);
std::string item_name(BlockId id);
std::string item_name(EdgeKey e);

// The edge of block b running along hex::kEdges[local_edge], as a key, and
// whether the block's direction (kEdges[e][0] -> [1]) is key.a -> key.b.
EdgeKey block_edge(const Block& b, int local_edge);
bool block_edge_forward(const Block& b, int local_edge);

}  // namespace femesh
