// See ogrid.hpp.
#include "femesh/blocks/ogrid.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>

#include "femesh/core/error.hpp"

namespace femesh {

BlockStructure edit_structure(const BlockStructure& s, const OGrid& e) {
  if (!(e.core > 0 && e.core < 1)) throw InputError("ogrid core", "must be in (0, 1)");
  if (e.axis && (*e.axis < 0 || *e.axis > 2)) {
    throw InputError("ogrid axis", "must be u, v or w (0, 1 or 2)");
  }
  if (e.layer_divisions && *e.layer_divisions < 1) {
    throw InputError("ogrid layer divisions", "must be >= 1");
  }
  std::vector<BlockId> selected = e.blocks.empty() ? s.block_ids() : e.blocks;
  std::sort(selected.begin(), selected.end());
  if (std::adjacent_find(selected.begin(), selected.end()) != selected.end()) {
    throw InputError("ogrid blocks", "a block is listed twice");
  }
  if (selected.empty()) throw InputError("ogrid", "the structure has no blocks");
  for (BlockId b : selected) (void)s.block(b);  // throws for an unknown id

  // Faces of the region: used once by the selection = on its boundary.
  std::map<FaceKey, int> uses;
  for (BlockId b : selected)
    for (int side = 0; side < 6; ++side) ++uses[face_key(s.block(b), side)];
  auto layered = [&](BlockId b, int side) {
    if (e.axis && side / 2 == *e.axis) return false;
    return uses.at(face_key(s.block(b), side)) == 1;
  };

  // Inner copies: the mean of each selected block's shrunk parametric point.
  struct Sum {
    Vec3 position = Vec3::Zero();
    int count = 0;
  };
  std::map<VertexId, Sum> inner;
  for (BlockId b : selected) {
    for (int side = 0; side < 6; ++side) {
      if (!layered(b, side)) continue;
      for (int k = 0; k < 4; ++k) inner[s.block(b).vertices[hex::kFaces[side][k]]];
    }
  }
  if (inner.empty()) throw InputError("ogrid", "no face of the selected blocks is left to layer");
  const double lo = 0.5 - 0.5 * e.core, hi = 0.5 + 0.5 * e.core;
  for (BlockId b : selected) {
    const Block& blk = s.block(b);
    const BlockCorners corners = s.corners(b);
    for (int c = 0; c < 8; ++c) {
      const auto it = inner.find(blk.vertices[c]);
      if (it == inner.end()) continue;
      double t[3];
      bool shrunk = false;
      for (int a = 0; a < 3; ++a) {
        const int bit = hex::kCornerUvw[c][a];
        const bool layer = layered(b, 2 * a + bit);
        t[a] = layer ? (bit ? hi : lo) : bit;
        shrunk = shrunk || layer;
      }
      // A block whose faces at this vertex are all inside the region still
      // uses the copy, but does not pull it back to the vertex.
      if (!shrunk) continue;
      it->second.position += trilinear_point(corners, t[0], t[1], t[2]);
      ++it->second.count;
    }
  }

  BlockStructure out = s;
  std::map<VertexId, VertexId> copy;
  for (const auto& [v, sum] : inner) {
    copy[v] = out.add_vertex(Vertex{sum.position / std::max(sum.count, 1), false});
  }

  // The layer, built from the original blocks' faces.
  double radial = 0, size = 0;
  int faces = 0;
  std::vector<Block> layer;
  for (BlockId b : selected) {
    const Block& blk = s.block(b);
    for (int side = 0; side < 6; ++side) {
      if (!layered(b, side)) continue;
      const auto f = face_vertices(blk, side);
      Block nb;
      Vec3 outer = Vec3::Zero(), inside = Vec3::Zero();
      for (int k = 0; k < 4; ++k) {
        nb.vertices[k] = copy.at(f[k]);
        nb.vertices[k + 4] = f[k];
        const Vec3& p = s.vertex(f[k]).position;
        const Vec3& q = s.vertex(f[(k + 1) % 4]).position;
        const auto seed = s.seeds.find(make_edge_key(f[k], f[(k + 1) % 4]));
        const Index n = seed != s.seeds.end() ? std::max<Index>(seed->second.divisions, 1) : 1;
        size += (q - p).norm() / double(n);
        outer += p;
        inside += out.vertex(copy.at(f[k])).position;
      }
      // The layer's thickness: between the centres of its outer and inner
      // faces (its corner edges run diagonally, longer than the layer is thick).
      radial += (outer - inside).norm() / 4;
      faces += 1;
      layer.push_back(nb);
    }
  }
  // The selected blocks now use the copies.
  for (BlockId b : selected) {
    Block& blk = *out.blocks[static_cast<size_t>(b.value)];
    for (VertexId& v : blk.vertices) {
      const auto it = copy.find(v);
      if (it != copy.end()) v = it->second;
    }
  }
  for (const Block& nb : layer) out.add_block(nb);

  const double mean_size = size / (4.0 * faces), mean_radial = radial / faces;
  const Index divisions =
      e.layer_divisions
          ? *e.layer_divisions
          : std::max<Index>(
                1, mean_size > 0 ? static_cast<Index>(std::lround(mean_radial / mean_size)) : 1);
  for (const auto& [v, w] : copy) out.seeds[make_edge_key(v, w)] = EdgeSeed{divisions, 1.0};
  // The inner edges join the chains of the outer edges they face across the
  // layer and take their seeds in fill_chain_seeds (after every edit), which
  // also drops the seeds of edges no block uses any more.
  return out;
}

}  // namespace femesh
