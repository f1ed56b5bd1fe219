#include "femesh/mesh/generate_multiblock_mesh.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <map>

#include "femesh/blocks/block_topology.hpp"
#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"
#include "femesh/mesh/block_grid.hpp"
#include "femesh/mesh/equalize_edge_chain.hpp"
#include "femesh/mesh/fill_transfinite.hpp"
#include "femesh/mesh/harmonic_nodes.hpp"
#include "femesh/mesh/node_adjacency.hpp"
#include "femesh/mesh/project_nodes.hpp"
#include "femesh/mesh/winslow_levels.hpp"
#include "femesh/mesh/winslow_nodes.hpp"

namespace femesh {
namespace {

// One block of the structure with its grid and the global node of each of its
// grid nodes.
struct BlockLayout {
  BlockId id;
  Block block;
  BlockGrid grid;
  std::array<std::vector<double>, 3> params;  // graded parameter of each grid line
  bool flip = false;
  std::vector<Index> global;  // grid.num_nodes()
};

// Node numbering by topology: one range per vertex, edge, face, block interior.
class Numbering {
 public:
  Numbering(const BlockStructure& s, const BlockTopology& topo) : s_(s), topo_(topo) {
    vertex_node_.assign(s.vertices.size(), -1);
    for (BlockId b : s.block_ids()) {
      for (VertexId v : s.block(b).vertices) {
        if (vertex_node_[v.value] < 0) vertex_node_[v.value] = next_++;
      }
    }
    edge_start_.resize(topo.edges.size());
    edge_div_.resize(topo.edges.size());
    for (size_t e = 0; e < topo.edges.size(); ++e) {
      edge_div_[e] = divisions(topo.edges[e].key);
      edge_start_[e] = next_;
      next_ += edge_div_[e] - 1;
    }
    face_start_.resize(topo.faces.size());
    face_frame_.resize(topo.faces.size());
    for (size_t f = 0; f < topo.faces.size(); ++f) {
      const BlockFace& use = topo.faces[f].uses.front();
      const auto v = face_vertices(s.block(use.block), use.side);  // cyclic order
      // Canonical frame: origin at the smallest vertex id, first axis towards
      // the smaller of its two neighbours on the face.
      const int o = static_cast<int>(std::min_element(v.begin(), v.end()) - v.begin());
      const VertexId n1 = v[(o + 1) % 4], n2 = v[(o + 3) % 4];
      FaceFrame frame{v[o], std::min(n1, n2), std::max(n1, n2), 0, 0};
      frame.nr = divisions(make_edge_key(frame.origin, frame.first));
      frame.ns = divisions(make_edge_key(frame.origin, frame.second));
      face_frame_[f] = frame;
      face_start_[f] = next_;
      next_ += (frame.nr - 1) * (frame.ns - 1);
    }
  }

  Index divisions(EdgeKey key) const {
    const auto it = s_.seeds.find(key);
    if (it == s_.seeds.end())
      throw InputError(item_name(key), "has no divisions (seed the structure)");
    return it->second.divisions;
  }

  // Fills layout.global for every grid node of the block.
  void number_block(BlockLayout& L) {
    const Divisions& D = L.grid.div;
    const Index interior_start = next_;
    next_ +=
        std::max<Index>(0, D[0] - 1) * std::max<Index>(0, D[1] - 1) * std::max<Index>(0, D[2] - 1);
    L.global.resize(L.grid.num_nodes());
    for (Index k = 0; k <= D[2]; ++k) {
      for (Index j = 0; j <= D[1]; ++j) {
        for (Index i = 0; i <= D[0]; ++i) {
          const std::array<Index, 3> p{i, j, k};
          std::array<int, 3> at{};  // -1 inside, 0 or 1 at that extreme
          int extremes = 0;
          for (int a = 0; a < 3; ++a) {
            at[a] = p[a] == 0 ? 0 : (p[a] == D[a] ? 1 : -1);
            extremes += at[a] >= 0;
          }
          Index g = -1;
          if (extremes == 3) {
            g = vertex_node_[L.block.vertices[hex::corner_at(at[0], at[1], at[2])].value];
          } else if (extremes == 2) {
            g = edge_node(L, p, at);
          } else if (extremes == 1) {
            g = face_node(L, p, at);
          } else {
            g = interior_start + (i - 1) + (D[0] - 1) * ((j - 1) + (D[1] - 1) * (k - 1));
          }
          L.global[L.grid.node(i, j, k)] = g;
        }
      }
    }
  }

  Index num_nodes() const { return next_; }

 private:
  struct FaceFrame {
    VertexId origin, first, second;
    Index nr, ns;
  };

  Index edge_node(const BlockLayout& L, const std::array<Index, 3>& p,
                  const std::array<int, 3>& at) const {
    int axis = 0;
    while (at[axis] >= 0) ++axis;
    // The block edge along `axis` at the other two coordinates' extremes.
    int local = -1;
    for (int e = 4 * axis; e < 4 * axis + 4; ++e) {
      const auto& c = hex::kCornerUvw[hex::kEdges[e][0]];
      bool match = true;
      for (int a = 0; a < 3; ++a) match = match && (a == axis || c[a] == at[a]);
      if (match) local = e;
    }
    const EdgeKey key = block_edge(L.block, local);
    const Index e = topo_.edge_index.at(key);
    const Index n = edge_div_[e];
    if (n != L.grid.div[axis]) {
      throw InputError(item_name(L.id),
                       fmt::format("its edges along axis {} have different divisions "
                                   "({} on {} against {})",
                                   axis, n, item_name(key), L.grid.div[axis]));
    }
    const Index t = block_edge_forward(L.block, local) ? p[axis] : n - p[axis];
    return edge_start_[e] + t - 1;
  }

  Index face_node(const BlockLayout& L, const std::array<Index, 3>& p,
                  const std::array<int, 3>& at) const {
    int axis = 0;
    while (at[axis] < 0) ++axis;
    const int side = 2 * axis + at[axis];
    const Index f = topo_.face_index.at(face_key(L.block, side));
    const FaceFrame& fr = face_frame_[f];
    const int a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    // The block's corner at the frame's origin, and which free axis leads to `first`.
    std::array<int, 3> uvw{};
    uvw[axis] = at[axis];
    int o1 = -1, o2 = -1;
    for (int x = 0; x < 2 && o1 < 0; ++x) {
      for (int y = 0; y < 2; ++y) {
        uvw[a1] = x;
        uvw[a2] = y;
        if (L.block.vertices[hex::corner_at(uvw[0], uvw[1], uvw[2])] == fr.origin) {
          o1 = x;
          o2 = y;
          break;
        }
      }
    }
    uvw[a1] = 1 - o1;
    uvw[a2] = o2;
    const bool first_along_a1 =
        L.block.vertices[hex::corner_at(uvw[0], uvw[1], uvw[2])] == fr.first;
    const Index x = o1 ? L.grid.div[a1] - p[a1] : p[a1];
    const Index y = o2 ? L.grid.div[a2] - p[a2] : p[a2];
    const Index r = first_along_a1 ? x : y, s = first_along_a1 ? y : x;
    return face_start_[f] + (r - 1) + (s - 1) * (fr.nr - 1);
  }

  const BlockStructure& s_;
  const BlockTopology& topo_;
  Index next_ = 0;
  std::vector<Index> vertex_node_;
  std::vector<Index> edge_start_, edge_div_;
  std::vector<Index> face_start_;
  std::vector<FaceFrame> face_frame_;
};

// Grid nodes of side `side` of a block grid as (first free axis, second free axis) rows.
template <class F>
void for_face_nodes(const BlockGrid& g, int side, F&& f) {
  const int axis = side / 2, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
  std::array<Index, 3> p{};
  p[axis] = side % 2 ? g.div[axis] : 0;
  for (Index y = 0; y <= g.div[a2]; ++y) {
    for (Index x = 0; x <= g.div[a1]; ++x) {
      p[a1] = x;
      p[a2] = y;
      f(x, y, g.node(p[0], p[1], p[2]));
    }
  }
}

// Coons patch of a face grid of (n1+1) x (n2+1) nodes whose border is set,
// with the parameters of its grid lines.
void fill_coons(std::vector<Vec3>& x, const std::vector<double>& pu,
                const std::vector<double>& pv) {
  const Index n1 = static_cast<Index>(pu.size()) - 1, n2 = static_cast<Index>(pv.size()) - 1;
  auto at = [&](Index i, Index j) -> Vec3& { return x[i + (n1 + 1) * j]; };
  for (Index j = 1; j < n2; ++j) {
    const double v = pv[j];
    for (Index i = 1; i < n1; ++i) {
      const double u = pu[i];
      at(i, j) = (1 - u) * at(0, j) + u * at(n1, j) + (1 - v) * at(i, 0) + v * at(i, n2) -
                 ((1 - u) * (1 - v) * at(0, 0) + u * (1 - v) * at(n1, 0) + (1 - u) * v * at(0, n2) +
                  u * v * at(n1, n2));
    }
  }
}

// The shared faces: each between at most two blocks.
BlockTopology checked_topology(const BlockStructure& s) {
  if (s.num_blocks() == 0) throw InputError("block structure", "has no blocks");
  BlockTopology topo = block_topology(s);
  for (const TopologyFace& f : topo.faces) {
    if (f.uses.size() > 2) {
      throw InputError("block structure",
                       fmt::format("a face is shared by {} blocks", f.uses.size()));
    }
  }
  return topo;
}

// Every block's grid, graded parameters, orientation and global node numbers.
std::vector<BlockLayout> lay_out_blocks(const BlockStructure& s, Numbering& numbering) {
  std::vector<BlockLayout> layouts;
  for (BlockId b : s.block_ids()) {
    BlockLayout L;
    L.id = b;
    L.block = s.block(b);
    Divisions d{};
    for (int a = 0; a < 3; ++a) d[a] = numbering.divisions(block_edge(L.block, 4 * a));
    L.grid = BlockGrid{d};
    const BlockSeeds seeds = block_seeds(s, b);
    for (int a = 0; a < 3; ++a) L.params[a] = graded_parameters(d[a], seeds.grading[a]);
    const double orientation = block_orientation(s.corners(b));
    if (!(orientation != 0)) throw InputError(item_name(b), "is degenerate (zero volume)");
    L.flip = orientation < 0;
    numbering.number_block(L);
    layouts.push_back(std::move(L));
  }
  return layouts;
}

// Every node where its block's trilinear map puts it.
void place_trilinear_nodes(const BlockStructure& s, const std::vector<BlockLayout>& layouts,
                           std::vector<Vec3>& nodes) {
  for (const BlockLayout& L : layouts) {
    const BlockCorners c = s.corners(L.id);
    const Divisions& D = L.grid.div;
    for (Index k = 0; k <= D[2]; ++k)
      for (Index j = 0; j <= D[1]; ++j)
        for (Index i = 0; i <= D[0]; ++i)
          nodes[L.global[L.grid.node(i, j, k)]] =
              trilinear_point(c, L.params[0][i], L.params[1][j], L.params[2][k]);
  }
}

// The structure's outside: exterior faces, their nodes and outward quads, the
// blocks whose exterior faces meet at each exterior edge (one block twice: a
// feature edge; two blocks: a seam).
struct Exterior {
  std::vector<std::uint8_t> node;  // 1 on an exterior face
  // Where each exterior node's projection line points (summed over its faces):
  // the node of the opposite face on the same grid line when that face is
  // inside the structure (an O-grid's layer: the radial line), else the
  // block's centre.
  std::vector<Vec3> towards;
  std::vector<int> towards_count;
  std::vector<std::array<Index, 4>> quads;
  std::map<EdgeKey, std::vector<BlockId>> edge_faces;
};

Exterior collect_exterior(const BlockStructure& s, const BlockTopology& topo,
                          const std::vector<BlockLayout>& layouts,
                          const MultiblockMeshOptions& options, MultiblockMesh& out) {
  const HexMesh& mesh = out.mesh;
  Exterior ext;
  ext.node.assign(mesh.nodes.size(), 0);
  ext.towards.assign(mesh.nodes.size(), Vec3::Zero());
  ext.towards_count.assign(mesh.nodes.size(), 0);
  for (const BlockLayout& L : layouts) {
    for (int side = 0; side < 6; ++side) {
      const TopologyFace& f = topo.faces[topo.face_index.at(face_key(L.block, side))];
      if (f.uses.size() != 1) continue;
      ExteriorBlockFace ef{L.id, side, {}, {}};
      const int axis = side / 2, a1 = (axis + 1) % 3;
      const Index n1 = L.grid.div[a1];
      std::vector<Index> face_nodes;
      const bool opposite_inside =
          topo.faces[topo.face_index.at(face_key(L.block, side ^ 1))].uses.size() == 2;
      const BlockCorners corners = s.corners(L.id);
      for_face_nodes(L.grid, side, [&](Index x, Index y, Index local) {
        const Index g = L.global[local];
        face_nodes.push_back(g);
        std::array<Index, 3> p{};
        p[axis] = side % 2 ? 0 : L.grid.div[axis];
        p[(axis + 1) % 3] = x;
        p[(axis + 2) % 3] = y;
        if (opposite_inside) {
          ext.towards[g] += mesh.nodes[L.global[L.grid.node(p[0], p[1], p[2])]];
        } else {
          // The block's own virtual core: its grid shrunk about the centre.
          p[axis] = side % 2 ? L.grid.div[axis] : 0;
          const double c = options.line_core;
          double t[3];
          for (int a = 0; a < 3; ++a) t[a] = 0.5 + c * (L.params[a][p[a]] - 0.5);
          ext.towards[g] += trilinear_point(corners, t[0], t[1], t[2]);
        }
        ++ext.towards_count[g];
      });
      for (Index g : face_nodes) ext.node[g] = 1;
      const Index n2 = static_cast<Index>(face_nodes.size()) / (n1 + 1) - 1;
      // Wound outwards (improve_surface_quads measures corners by it): away
      // from the block's centre, judged on the block as interpolated.
      Vec3 centre = Vec3::Zero();
      for (const Vec3& c : corners) centre += c / 8.0;
      for (Index y = 0; y < n2; ++y)
        for (Index x = 0; x < n1; ++x) {
          std::array<Index, 4> q{face_nodes[x + (n1 + 1) * y], face_nodes[x + 1 + (n1 + 1) * y],
                                 face_nodes[x + 1 + (n1 + 1) * (y + 1)],
                                 face_nodes[x + (n1 + 1) * (y + 1)]};
          const auto& p = mesh.nodes;
          const Vec3 normal = (p[q[2]] - p[q[0]]).cross(p[q[3]] - p[q[1]]);
          const Vec3 mid = (p[q[0]] + p[q[1]] + p[q[2]] + p[q[3]]) / 4.0;
          if (normal.dot(mid - centre) < 0) std::swap(q[1], q[3]);
          ext.quads.push_back(q);
        }
      ef.nodes = face_nodes;
      std::sort(ef.nodes.begin(), ef.nodes.end());
      out.exterior_faces.push_back(std::move(ef));
      for (int c = 0; c < 4; ++c) {
        const auto& fv = hex::kFaces[side];
        ext.edge_faces[make_edge_key(L.block.vertices[fv[c]], L.block.vertices[fv[(c + 1) % 4]])]
            .push_back(L.id);
      }
    }
  }
  return ext;
}

// The node chains of the structure's edges (from key.a to key.b) through the
// first block the topology lists for them.
class StructureEdgeChains {
 public:
  StructureEdgeChains(const BlockTopology& topo, const std::vector<BlockLayout>& layouts)
      : topo_(topo) {
    for (const BlockLayout& L : layouts) layout_of_[L.id] = &L;
  }

  std::vector<Index> operator()(EdgeKey key) const {
    const BlockEdge& use = topo_.edges[topo_.edge_index.at(key)].uses.front();
    const BlockLayout& L = *layout_of_.at(use.block);
    const int e = use.local_edge, axis = e / 4;
    const BlockGrid& g = L.grid;
    const auto& c0 = hex::kCornerUvw[hex::kEdges[e][0]];
    std::array<Index, 3> p{};
    for (int a = 0; a < 3; ++a) p[a] = c0[a] ? g.div[a] : 0;
    std::vector<Index> chain;
    for (Index t = 0; t <= g.div[axis]; ++t) {
      p[axis] = t;
      chain.push_back(L.global[g.node(p[0], p[1], p[2])]);
    }
    if (!block_edge_forward(L.block, e)) std::reverse(chain.begin(), chain.end());
    return chain;
  }

  const BlockLayout& layout(BlockId b) const { return *layout_of_.at(b); }

 private:
  const BlockTopology& topo_;
  std::map<BlockId, const BlockLayout*> layout_of_;
};

// The exterior nodes onto the surface: to the closest point, or along the
// lines towards each node's core (Exterior::towards).
void project_exterior(const SurfaceConstraint& surface, const Exterior& ext,
                      const std::vector<Index>& exterior_nodes,
                      const MultiblockMeshOptions& options, MultiblockMesh& out) {
  HexMesh& mesh = out.mesh;
  if (options.projection == Projection::closest_point) {
    project_nodes(surface.index, exterior_nodes, mesh.nodes);
    return;
  }
  const RaySurfaceIndex rays(surface.surface);
  std::vector<Vec3> to(exterior_nodes.size());
  for (size_t q = 0; q < to.size(); ++q) {
    const Index n = exterior_nodes[q];
    to[q] = ext.towards[n] / double(std::max(ext.towards_count[n], 1));
  }
  out.projection_fallbacks =
      project_nodes_along(rays, surface.index, exterior_nodes, to, mesh.nodes);
}

// Feature edges evened out along the surface, structure vertices held, the
// other exterior nodes smoothed on the surface. Returns the nodes that end a
// feature edge.
std::vector<std::uint8_t> smooth_exterior(const SurfaceConstraint& surface, const Exterior& ext,
                                          const StructureEdgeChains& edge_chain,
                                          const std::vector<Index>& exterior_nodes,
                                          const MultiblockMeshOptions& options,
                                          MultiblockMesh& out) {
  HexMesh& mesh = out.mesh;
  std::vector<std::uint8_t> ends_feature(mesh.nodes.size(), 0);
  // Features: exterior edges whose two exterior faces are one block's.
  std::vector<std::uint8_t> fixed(mesh.nodes.size(), 0);
  for (const auto& [key, blocks] : ext.edge_faces) {
    const bool seam = blocks.size() == 2 && blocks[0] != blocks[1];
    if (seam) continue;
    const std::vector<Index> chain = edge_chain(key);
    equalize_edge_chain(surface.index, chain, 5, mesh.nodes);
    for (Index n : chain) fixed[n] = 1;
    ends_feature[chain.front()] = ends_feature[chain.back()] = 1;
  }
  // Structure vertices stay where projection put them, seams' ends
  // included: they anchor the grid. A closed grid smoothed freely (an
  // O-grid has no feature edges) slides off the bone's protrusions: the
  // phalanx's O-grid lost 26 % of its volume that way.
  for (const auto& [key, blocks] : ext.edge_faces) {
    const std::vector<Index> chain = edge_chain(key);
    fixed[chain.front()] = fixed[chain.back()] = kStructureVertexNode;
  }
  out.feature_node = fixed;
  std::vector<Index> free_nodes;
  for (Index n : exterior_nodes)
    if (!fixed[n]) free_nodes.push_back(n);
  const NodeAdjacency adjacency = quad_edge_adjacency(mesh.num_nodes(), ext.quads);
  out.surface_smoothing =
      smooth_surface_nodes(surface, adjacency, free_nodes, options.smooth, mesh.nodes);
  return ends_feature;
}

// Smoothing leaves the quads where three blocks' faces meet almost
// flat-angled; a max-min angle search opens them. Vertices ending feature
// edges stay (the edges' chains are evened out from them); the others (an
// O-grid's, a seam's ends) move as well, for a corner vertex is where the
// worst angles are.
void open_surface_quads(const SurfaceConstraint& surface, const Exterior& ext,
                        const std::vector<Index>& exterior_nodes,
                        const std::vector<std::uint8_t>& ends_feature,
                        const MultiblockMeshOptions& options, MultiblockMesh& out) {
  std::vector<Index> movable;
  for (Index n : exterior_nodes) {
    const std::uint8_t f = out.feature_node[n];
    if (f == 0 || (f == kStructureVertexNode && !ends_feature[n])) movable.push_back(n);
  }
  out.surface_quads =
      improve_surface_quads(surface, ext.quads, movable, options.surface_quads, out.mesh.nodes);
}

// Inside the structure, from its (moved) outside: edges straight between
// their ends, faces as Coons patches of their edges, blocks transfinite.
void interpolate_interior(const BlockStructure& s, const BlockTopology& topo,
                          const std::vector<BlockLayout>& layouts, const Exterior& ext,
                          const StructureEdgeChains& edge_chain, std::vector<Vec3>& nodes) {
  for (const TopologyEdge& e : topo.edges) {
    if (ext.edge_faces.count(e.key)) continue;
    const std::vector<Index> chain = edge_chain(e.key);
    const Index n = static_cast<Index>(chain.size()) - 1;
    const std::vector<double> t = graded_parameters(n, s.seeds.at(e.key).grading);
    for (Index q = 1; q < n; ++q)
      nodes[chain[q]] = (1 - t[q]) * nodes[chain.front()] + t[q] * nodes[chain.back()];
  }
  for (const TopologyFace& f : topo.faces) {
    if (f.uses.size() != 2) continue;
    const BlockLayout& L = edge_chain.layout(f.uses[0].block);
    const int side = f.uses[0].side, axis = side / 2;
    std::vector<Index> ids;
    std::vector<Vec3> x;
    for_face_nodes(L.grid, side, [&](Index, Index, Index local) {
      ids.push_back(L.global[local]);
      x.push_back(nodes[L.global[local]]);
    });
    fill_coons(x, L.params[(axis + 1) % 3], L.params[(axis + 2) % 3]);
    for (size_t q = 0; q < ids.size(); ++q) nodes[ids[q]] = x[q];
  }
  for (const BlockLayout& L : layouts) {
    std::vector<Vec3> x(L.global.size());
    for (size_t q = 0; q < x.size(); ++q) x[q] = nodes[L.global[q]];
    fill_transfinite(L.grid, L.params, x);
    for (size_t q = 0; q < x.size(); ++q) nodes[L.global[q]] = x[q];
  }
}

// The hexes, block by block, with their provenance (block, i j k).
void build_hexes(const std::vector<BlockLayout>& layouts, HexMesh& mesh) {
  for (const BlockLayout& L : layouts) {
    const Divisions& D = L.grid.div;
    for (Index k = 0; k < D[2]; ++k)
      for (Index j = 0; j < D[1]; ++j)
        for (Index i = 0; i < D[0]; ++i) {
          Hex h = L.grid.hex(i, j, k, L.flip);
          for (Index& n : h) n = L.global[n];
          mesh.hexes.push_back(h);
          mesh.hex_block.push_back(L.id.value);
          mesh.hex_ijk.push_back({i, j, k});
        }
  }
}

// The hexes on each exterior block face: block b's hexes start where the
// blocks before it end, numbered i + I (j + J k) like the grid's.
void record_exterior_face_hexes(const std::vector<BlockLayout>& layouts,
                                const StructureEdgeChains& edge_chain, MultiblockMesh& out) {
  std::map<BlockId, Index> first_hex;
  Index start = 0;
  for (const BlockLayout& L : layouts) {
    first_hex[L.id] = start;
    start += L.grid.num_hexes();
  }
  for (ExteriorBlockFace& ef : out.exterior_faces) {
    const BlockLayout& L = edge_chain.layout(ef.block);
    const Index first = first_hex.at(ef.block);
    const Divisions& D = L.grid.div;
    const int axis = ef.side / 2, a1 = (axis + 1) % 3, a2 = (axis + 2) % 3;
    std::array<Index, 3> ijk{};
    ijk[axis] = ef.side % 2 ? D[axis] - 1 : 0;
    for (ijk[a2] = 0; ijk[a2] < D[a2]; ++ijk[a2])
      for (ijk[a1] = 0; ijk[a1] < D[a1]; ++ijk[a1])
        ef.hexes.push_back(first + ijk[0] + D[0] * (ijk[1] + D[1] * ijk[2]));
  }
}

// The interior nodes relaxed from the transfinite interpolation: harmonic,
// then (InteriorMethod::elliptic) Winslow's equations.
void relax_interior(const std::vector<BlockLayout>& layouts,
                    const std::vector<std::uint8_t>& exterior, const MultiblockMeshOptions& options,
                    MultiblockMesh& out, PhaseLog& log) {
  HexMesh& mesh = out.mesh;
  std::vector<Index> inner;
  for (Index n = 0; n < mesh.num_nodes(); ++n)
    if (!exterior[n]) inner.push_back(n);
  if (options.interior_method != InteriorMethod::transfinite &&
      options.interior.max_iterations > 0) {
    log.run("smooth interior", [&] {
      out.interior_smoothing = harmonic_nodes(hex_edge_adjacency(mesh.num_nodes(), mesh.hexes),
                                              inner, options.interior, mesh.nodes);
    });
  }
  if (options.interior_method == InteriorMethod::elliptic) {
    log.run("elliptic interior", [&] {
      // The blocks' coarser grids for the nested start (winslow_levels.hpp).
      std::vector<StructuredBlockNodes> blocks;
      for (const BlockLayout& L : layouts) blocks.push_back({&L.grid, L.flip, &L.global});
      const std::vector<WinslowLevel> levels = options.winslow.nested
                                                   ? coarser_block_levels(blocks, mesh.num_nodes())
                                                   : std::vector<WinslowLevel>{};
      out.elliptic = winslow_nodes(mesh.hexes, inner, options.winslow, mesh.nodes, levels);
    });
  }
}

}  // namespace

const char* interior_method_name(InteriorMethod m) {
  switch (m) {
    case InteriorMethod::transfinite:
      return "transfinite";
    case InteriorMethod::harmonic:
      return "harmonic";
    case InteriorMethod::elliptic:
      return "elliptic";
  }
  return "?";
}

std::optional<InteriorMethod> interior_method_from_name(std::string_view name) {
  for (InteriorMethod m :
       {InteriorMethod::transfinite, InteriorMethod::harmonic, InteriorMethod::elliptic})
    if (name == interior_method_name(m)) return m;
  return std::nullopt;
}

MultiblockMesh generate_multiblock_mesh(const BlockStructure& s, const SurfaceConstraint* surface,
                                        const MultiblockMeshOptions& options, PhaseLog& log) {
  const BlockTopology topo = checked_topology(s);
  Numbering numbering(s, topo);
  const std::vector<BlockLayout> layouts = lay_out_blocks(s, numbering);
  MultiblockMesh out;
  HexMesh& mesh = out.mesh;
  mesh.nodes.assign(numbering.num_nodes(), Vec3::Zero());
  log.run("trilinear nodes", [&] { place_trilinear_nodes(s, layouts, mesh.nodes); });
  const Exterior ext = collect_exterior(s, topo, layouts, options, out);
  const StructureEdgeChains edge_chain(topo, layouts);
  if (surface != nullptr) {
    std::vector<Index> exterior_nodes;
    for (Index n = 0; n < static_cast<Index>(ext.node.size()); ++n)
      if (ext.node[n]) exterior_nodes.push_back(n);
    log.run("project", [&] { project_exterior(*surface, ext, exterior_nodes, options, out); });
    const std::vector<std::uint8_t> ends_feature = log.run("smooth", [&] {
      return smooth_exterior(*surface, ext, edge_chain, exterior_nodes, options, out);
    });
    if (options.smooth.iterations > 0 && options.surface_quads.sweeps > 0) {
      log.run("surface quads", [&] {
        open_surface_quads(*surface, ext, exterior_nodes, ends_feature, options, out);
      });
    }
  }
  log.run("interpolate interior",
          [&] { interpolate_interior(s, topo, layouts, ext, edge_chain, mesh.nodes); });
  build_hexes(layouts, mesh);
  record_exterior_face_hexes(layouts, edge_chain, out);
  mesh.node_on_surface.assign(mesh.nodes.size(), 0);
  if (surface != nullptr) {
    for (Index n = 0; n < mesh.num_nodes(); ++n) mesh.node_on_surface[n] = ext.node[n];
    relax_interior(layouts, ext.node, options, out, log);
  }
  return out;
}

}  // namespace femesh
