// See hex_submesh.hpp.
#include "femesh/mesh/hex_submesh.hpp"

#include "femesh/mesh/hexes_within_rings.hpp"

namespace femesh {

HexSubmesh extract_hex_submesh(const HexMesh& mesh, const NodeHexIncidence& incidence,
                               const std::vector<Index>& region,
                               const std::vector<std::uint8_t>& fixed) {
  HexSubmesh sub;
  const size_t num_nodes = mesh.nodes.size();
  // Each node's local index (+1; 0: not in the region), then in ascending
  // original order.
  std::vector<Index> local(num_nodes, 0);
  std::vector<std::uint8_t> in_region(mesh.hexes.size(), 0);
  for (Index h : region) {
    in_region[h] = 1;
    for (Index n : mesh.hexes[h]) local[n] = 1;
  }
  for (size_t n = 0; n < num_nodes; ++n)
    if (local[n]) {
      sub.node_of.push_back(static_cast<Index>(n));
      local[n] = static_cast<Index>(sub.node_of.size());
    }
  const size_t m = sub.node_of.size();
  sub.mesh.nodes.resize(m);
  sub.fixed.assign(m, 0);
  const bool surface = !mesh.node_on_surface.empty();
  if (surface) sub.mesh.node_on_surface.resize(m);
  for (size_t k = 0; k < m; ++k) {
    const Index n = sub.node_of[k];
    sub.mesh.nodes[k] = mesh.nodes[n];
    if (surface) sub.mesh.node_on_surface[k] = mesh.node_on_surface[n];
    bool held = !fixed.empty() && fixed[n] != 0;
    for (Index a = incidence.offsets[n]; a < incidence.offsets[n + 1] && !held; ++a)
      held = !in_region[incidence.slots[a] / 8];
    sub.fixed[k] = held ? 1 : 0;
  }
  sub.hex_of = region;
  sub.mesh.hexes.resize(region.size());
  for (size_t q = 0; q < region.size(); ++q)
    for (int c = 0; c < 8; ++c) sub.mesh.hexes[q][c] = local[mesh.hexes[region[q]][c]] - 1;
  return sub;
}

void write_back(const HexSubmesh& sub, HexMesh& mesh) {
  for (size_t k = 0; k < sub.node_of.size(); ++k)
    if (!sub.fixed[k]) mesh.nodes[sub.node_of[k]] = sub.mesh.nodes[k];
}

std::vector<Index> region_below(const std::vector<double>& scaled_jacobian,
                                const std::vector<std::uint8_t>& valid, double below, int rings,
                                const std::vector<Hex>& hexes, const NodeHexIncidence& incidence) {
  std::vector<Index> seeds;
  for (size_t h = 0; h < scaled_jacobian.size(); ++h)
    if (scaled_jacobian[h] < below || (!valid.empty() && !valid[h]))
      seeds.push_back(static_cast<Index>(h));
  if (seeds.empty()) return {};
  return hexes_within_rings(seeds, rings, hexes, incidence);
}

}  // namespace femesh
