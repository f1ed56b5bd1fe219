// The edits of a block structure, as values.
//
// An Edit is one of the structs below; apply_edit.hpp applies it. Every edit
// names its items by stable ids (block_structure.hpp). The same value is what
// the CLI parses, the server receives and the history saves (blocks_json.hpp
// gives each a "type": "move_vertex", "split_block", ...).
//
// Faces are addressed as (block, side), side in 0..5 = hex::kFaces order
// (u=0, u=1, v=0, v=1, w=0, w=1); edges by their two vertex ids.
#pragma once

#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "femesh/blocks/block_structure.hpp"
#include "femesh/blocks/block_topology.hpp"

namespace femesh {

// Moves a vertex by a vector (`by`) or to a position (`to`); exactly one is
// set. Every block using the vertex follows.
struct MoveVertex {
  VertexId vertex;
  std::optional<Vec3> by;
  std::optional<Vec3> to;
  bool operator==(const MoveVertex&) const = default;
};

// Moves both vertices of an edge by a vector.
struct MoveEdge {
  EdgeKey edge;  // need not be ordered
  Vec3 by = Vec3::Zero();
  bool operator==(const MoveEdge&) const = default;
};

// Moves the 4 vertices of a block face by a vector.
struct MoveFace {
  BlockFace face;
  Vec3 by = Vec3::Zero();
  bool operator==(const MoveFace&) const = default;
};

struct LockVertex {
  VertexId vertex;
  bool operator==(const LockVertex&) const = default;
};
struct UnlockVertex {
  VertexId vertex;
  bool operator==(const UnlockVertex&) const = default;
};

// Splits a block across one axis at parameter t in (0, 1): the axis's 4
// parallel edges are divided, and the split propagates through every block
// sharing a divided edge, recursively, so that no hanging vertex remains.
// The axis is given either directly (t measured from the block's corner-0
// side) or by one of the block's edges [a, b] (t measured from a to b).
// Each divided chain of n elements becomes two chains of round(n t) and
// n - round(n t) elements (at least 1 each), keeping the total where n > 1.
struct SplitBlock {
  BlockId block;
  std::optional<int> axis;      // 0 = u, 1 = v, 2 = w
  std::optional<EdgeKey> edge;  // exactly one of axis and edge
  double t = 0.5;
  bool operator==(const SplitBlock&) const = default;
};

// Adds a block on an exterior face, extruded `distance` along the face's
// outward normal (its area-weighted normal; distance > 0). The new block
// shares the face's 4 vertices; its extrusion axis gets divisions matching
// the face's mean element size.
struct ExtrudeFace {
  BlockFace face;
  double distance = 1.0;
  bool operator==(const ExtrudeFace&) const = default;
};

// Removes a block; vertices no other block uses are removed with it.
struct DeleteBlock {
  BlockId block;
  bool operator==(const DeleteBlock&) const = default;
};

// Adds the mirror image of the selected blocks (all if empty) about the plane
// through `point` with unit normal `normal`; mirrored vertices within
// `tolerance` of an existing vertex are merged with it (default: 1e-3 times
// the mean edge length of the selected blocks), so the two halves share the
// vertices and faces on the plane. Mirrored blocks are reordered to stay
// right-handed; seeds and locks are copied.
struct Mirror {
  std::vector<BlockId> blocks;
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitX();
  std::optional<double> tolerance;
  bool operator==(const Mirror&) const = default;
};
// The plane x (axis 0), y (1) or z (2) = offset.
Mirror mirror_about_coordinate_plane(std::vector<BlockId> blocks, int axis, double offset);

// Replaces the selected blocks (all if empty) by an O-grid: a core and a layer
// of blocks on the region's boundary faces, except the faces normal to the
// block axis `axis` if given (one box: 7 blocks, or a 5-block butterfly around
// `axis`). `core` in (0, 1) is the core's size as a fraction of the block
// along each layered axis; `layer_divisions` the elements across the layer
// (default: its thickness over the faces' element size). See ogrid.hpp.
struct OGrid {
  std::vector<BlockId> blocks;
  double core = 0.5;
  std::optional<int> axis;
  std::optional<Index> layer_divisions;
  bool operator==(const OGrid&) const = default;
};

// Which chains an edit of divisions or grading applies to.
struct EdgeChainRef {
  EdgeKey edge;
  bool operator==(const EdgeChainRef&) const = default;
};
struct BlockAxisChainRef {
  BlockId block;
  int axis = 0;
  bool operator==(const BlockAxisChainRef&) const = default;
};
struct AllChains {
  bool operator==(const AllChains&) const = default;
};
using ChainTarget = std::variant<EdgeChainRef, BlockAxisChainRef, AllChains>;

// Sets the divisions of the target chains: a count, or an element size (each
// chain gets ceil(mean edge length / size), at least 1); exactly one is set.
struct SetDivisions {
  ChainTarget target = AllChains{};
  std::optional<Index> count;
  std::optional<double> element_size;
  bool operator==(const SetDivisions&) const = default;
};

// Sets the grading (first / last element length, > 0) of the target chains.
// With an edge target the ratio runs along that edge from edge.a to edge.b;
// with a block axis, from the block's corner-0 side; with all chains, along
// each chain's own direction (edge_chains.hpp).
struct SetGrading {
  ChainTarget target = AllChains{};
  double ratio = 1.0;
  bool operator==(const SetGrading&) const = default;
};

using Edit = std::variant<MoveVertex, MoveEdge, MoveFace, LockVertex, UnlockVertex, SplitBlock,
                          ExtrudeFace, DeleteBlock, Mirror, OGrid, SetDivisions, SetGrading>;

// "move_vertex", "split_block", ...: the edit's JSON "type" and CLI verb.
std::string edit_type_name(const Edit& edit);

}  // namespace femesh
