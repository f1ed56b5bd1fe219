// See insert_boundary_layer.hpp.
#include "femesh/mesh/insert_boundary_layer.hpp"

#include <algorithm>
#include <array>
#include <limits>

#include "femesh/core/element_faces.hpp"
#include "femesh/core/error.hpp"
#include "femesh/mesh/node_adjacency.hpp"

namespace femesh {

BoundaryLayer insert_boundary_layer(HexMesh& mesh, const BoundaryLayerOptions& options) {
  const Index num_nodes = mesh.num_nodes(), num_hexes = mesh.num_hexes();
  for (const Hex& h : mesh.hexes)
    for (Index n : h)
      if (n < 0 || n >= num_nodes) throw InputError("hex mesh", "a hex names a node out of range");

  BoundaryLayer layer;
  const std::vector<ElementFace> faces = boundary_element_faces(mesh.hexes);
  std::vector<std::array<Index, 4>> quads(faces.size());  // outward, counter-clockwise
  for (size_t q = 0; q < faces.size(); ++q)
    for (int i = 0; i < 4; ++i)
      quads[q][i] = mesh.hexes[faces[q].element][kFaceCorners[faces[q].face][i]];

  // Boundary nodes and their copies.
  std::vector<Index> copy(num_nodes, -1);
  for (const auto& q : quads)
    for (Index n : q) copy[n] = 0;
  layer.first_copy = num_nodes;
  for (Index n = 0; n < num_nodes; ++n) {
    if (copy[n] < 0) continue;
    copy[n] = num_nodes + static_cast<Index>(layer.outer_nodes.size());
    layer.outer_nodes.push_back(n);
  }
  const size_t B = layer.outer_nodes.size();
  auto slot = [&](Index n) { return static_cast<size_t>(copy[n] - num_nodes); };

  // Vertex normals (area vectors summed, then smoothed) and mean boundary edges.
  std::vector<Vec3> normal(B, Vec3::Zero());
  for (const auto& q : quads) {
    const Vec3& a = mesh.nodes[q[0]];
    const Vec3 area = 0.5 * (mesh.nodes[q[2]] - a).cross(mesh.nodes[q[3]] - mesh.nodes[q[1]]);
    for (Index n : q) normal[slot(n)] += area;
  }
  const NodeAdjacency ring = quad_edge_adjacency(num_nodes, quads);
  for (int pass = 0; pass < options.normal_smoothing; ++pass) {
    std::vector<Vec3> next(B);
    for (size_t k = 0; k < B; ++k) {
      const Index n = layer.outer_nodes[k];
      Vec3 sum = normal[k].normalized();
      for (Index i = ring.offsets[n]; i < ring.offsets[n + 1]; ++i)
        sum += normal[slot(ring.neighbours[i])].normalized();
      next[k] = sum;
    }
    normal = std::move(next);
  }
  // Offsets: thickness x mean boundary edge, bounded by the shortest inward edge.
  constexpr double kNone = std::numeric_limits<double>::infinity();
  std::vector<double> inward(B, kNone);
  const NodeAdjacency edges = hex_edge_adjacency(num_nodes, mesh.hexes);
  for (size_t k = 0; k < B; ++k) {
    const Index n = layer.outer_nodes[k];
    for (Index i = edges.offsets[n]; i < edges.offsets[n + 1]; ++i) {
      const Index m = edges.neighbours[i];
      if (copy[m] < 0) inward[k] = std::min(inward[k], (mesh.nodes[m] - mesh.nodes[n]).norm());
    }
  }
  std::vector<double> offset(B);
  layer.thickness.resize(B);
  for (size_t k = 0; k < B; ++k) {
    const Index n = layer.outer_nodes[k];
    double mean = 0, around = kNone;
    const Index deg = ring.degree(n);
    for (Index i = ring.offsets[n]; i < ring.offsets[n + 1]; ++i) {
      const Index m = ring.neighbours[i];
      mean += (mesh.nodes[m] - mesh.nodes[n]).norm();
      around = std::min(around, inward[slot(m)]);
    }
    const double bound = inward[k] != kNone ? inward[k] : around;
    mean /= std::max<Index>(deg, 1);
    offset[k] = options.thickness * mean;
    layer.thickness[k] = offset[k];
    if (bound != kNone) offset[k] = std::min(offset[k], options.max_inward * bound);
  }

  std::vector<Vec3> centroid(B, Vec3::Zero());
  std::vector<int> count(B, 0);
  if (options.placement == LayerPlacement::centroids) {
    for (const Hex& h : mesh.hexes) {
      Vec3 c = Vec3::Zero();
      for (Index n : h) c += mesh.nodes[n] / 8.0;
      for (Index n : h) {
        if (copy[n] < 0) continue;
        centroid[slot(n)] += c;
        ++count[slot(n)];
      }
    }
  }
  mesh.nodes.resize(num_nodes + B);
  if (options.placement == LayerPlacement::centroids) {
    for (size_t k = 0; k < B; ++k) {
      const Vec3& x = mesh.nodes[layer.outer_nodes[k]];
      const Vec3 c = centroid[k] / std::max(count[k], 1);
      mesh.nodes[num_nodes + k] = x + std::min(2 * options.thickness, 1.0) * (c - x);
    }
  }
  for (size_t k = 0; k < B && options.placement == LayerPlacement::normal; ++k) {
    const Index n = layer.outer_nodes[k];
    const double len = normal[k].norm();
    const Vec3 dir = len > 0 ? Vec3(normal[k] / len) : Vec3::Zero();
    mesh.nodes[num_nodes + k] = mesh.nodes[n] - offset[k] * dir;
  }
  if (!mesh.node_on_surface.empty()) mesh.node_on_surface.resize(num_nodes + B, 0);

  // The existing hexes move onto the copies; one new hex per boundary face.
  for (Hex& h : mesh.hexes)
    for (Index& n : h)
      if (copy[n] >= 0) n = copy[n];
  layer.first_hex = num_hexes;
  const bool block = !mesh.hex_block.empty(), ijk = !mesh.hex_ijk.empty();
  mesh.hexes.reserve(num_hexes + quads.size());
  if (block) mesh.hex_block.reserve(num_hexes + quads.size());
  if (ijk) mesh.hex_ijk.reserve(num_hexes + quads.size());
  for (size_t q = 0; q < quads.size(); ++q) {
    Hex h{};
    for (int i = 0; i < 4; ++i) {
      h[i] = copy[quads[q][i]];
      h[4 + i] = quads[q][i];
    }
    mesh.hexes.push_back(h);
    const Index base = faces[q].element;
    layer.base_hex.push_back(base);
    layer.base_face.push_back(faces[q].face);
    if (block) mesh.hex_block.push_back(mesh.hex_block[base]);
    if (ijk) mesh.hex_ijk.push_back(mesh.hex_ijk[base]);
  }
  return layer;
}

}  // namespace femesh
