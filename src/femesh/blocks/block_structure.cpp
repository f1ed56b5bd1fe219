// See block_structure.hpp.
#include "femesh/blocks/block_structure.hpp"

#include "femesh/core/error.hpp"

namespace femesh {

EdgeKey make_edge_key(VertexId p, VertexId q) { return p < q ? EdgeKey{p, q} : EdgeKey{q, p}; }

std::string item_name(VertexId id) { return "vertex " + std::to_string(id.value); }
std::string item_name(BlockId id) { return "block " + std::to_string(id.value); }
std::string item_name(EdgeKey e) {
  return "edge " + std::to_string(e.a.value) + "-" + std::to_string(e.b.value);
}

namespace {
template <class T>
std::string id_range(const std::vector<std::optional<T>>& items) {
  if (items.empty()) return "there are none";
  return "ids are 0.." + std::to_string(items.size() - 1);
}
}  // namespace

bool BlockStructure::has_vertex(VertexId id) const {
  return id.value >= 0 && static_cast<size_t>(id.value) < vertices.size() &&
         vertices[static_cast<size_t>(id.value)].has_value();
}
bool BlockStructure::has_block(BlockId id) const {
  return id.value >= 0 && static_cast<size_t>(id.value) < blocks.size() &&
         blocks[static_cast<size_t>(id.value)].has_value();
}

const Vertex& BlockStructure::vertex(VertexId id) const {
  if (!has_vertex(id))
    throw InputError(item_name(id), "no such vertex (" + id_range(vertices) + ")");
  return *vertices[static_cast<size_t>(id.value)];
}
Vertex& BlockStructure::vertex(VertexId id) {
  if (!has_vertex(id))
    throw InputError(item_name(id), "no such vertex (" + id_range(vertices) + ")");
  return *vertices[static_cast<size_t>(id.value)];
}
const Block& BlockStructure::block(BlockId id) const {
  if (!has_block(id)) throw InputError(item_name(id), "no such block (" + id_range(blocks) + ")");
  return *blocks[static_cast<size_t>(id.value)];
}

VertexId BlockStructure::add_vertex(const Vertex& v) {
  vertices.emplace_back(v);
  return VertexId{static_cast<std::int32_t>(vertices.size() - 1)};
}
BlockId BlockStructure::add_block(const Block& b) {
  blocks.emplace_back(b);
  return BlockId{static_cast<std::int32_t>(blocks.size() - 1)};
}

std::vector<VertexId> BlockStructure::vertex_ids() const {
  std::vector<VertexId> ids;
  for (size_t i = 0; i < vertices.size(); ++i) {
    if (vertices[i]) ids.push_back(VertexId{static_cast<std::int32_t>(i)});
  }
  return ids;
}
std::vector<BlockId> BlockStructure::block_ids() const {
  std::vector<BlockId> ids;
  for (size_t i = 0; i < blocks.size(); ++i) {
    if (blocks[i]) ids.push_back(BlockId{static_cast<std::int32_t>(i)});
  }
  return ids;
}
Index BlockStructure::num_vertices() const { return static_cast<Index>(vertex_ids().size()); }
Index BlockStructure::num_blocks() const { return static_cast<Index>(block_ids().size()); }

BlockCorners BlockStructure::corners(BlockId id) const {
  const Block& b = block(id);
  BlockCorners c;
  for (size_t k = 0; k < 8; ++k) c[k] = vertex(b.vertices[k]).position;
  return c;
}

void BlockStructure::trim_tail() {
  while (!vertices.empty() && !vertices.back()) vertices.pop_back();
  while (!blocks.empty() && !blocks.back()) blocks.pop_back();
}

EdgeKey block_edge(const Block& b, int local_edge) {
  const auto& e = hex::kEdges[static_cast<size_t>(local_edge)];
  return make_edge_key(b.vertices[static_cast<size_t>(e[0])],
                       b.vertices[static_cast<size_t>(e[1])]);
}
bool block_edge_forward(const Block& b, int local_edge) {
  const auto& e = hex::kEdges[static_cast<size_t>(local_edge)];
  return b.vertices[static_cast<size_t>(e[0])] < b.vertices[static_cast<size_t>(e[1])];
}

}  // namespace femesh
