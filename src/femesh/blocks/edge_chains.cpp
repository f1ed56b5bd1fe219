// See edge_chains.hpp.
#include "femesh/blocks/edge_chains.hpp"

#include <algorithm>
#include <numeric>

#include "femesh/blocks/block_topology.hpp"

namespace femesh {
namespace {

// Union-find whose links carry a parity: parity(x) = direction of x relative
// to its root (true = reversed).
struct ParityUnionFind {
  std::vector<Index> parent;
  std::vector<char> parity;  // relative to parent
  std::vector<char> bad;     // per root: a parity conflict was found

  explicit ParityUnionFind(size_t n) : parent(n), parity(n, 0), bad(n, 0) {
    std::iota(parent.begin(), parent.end(), 0);
  }
  std::pair<Index, bool> find(Index x) {
    bool p = false;
    Index r = x;
    while (parent[static_cast<size_t>(r)] != r) {
      p ^= parity[static_cast<size_t>(r)] != 0;
      r = parent[static_cast<size_t>(r)];
    }
    // Path compression keeping parities.
    bool px = p;
    while (parent[static_cast<size_t>(x)] != x) {
      const Index next = parent[static_cast<size_t>(x)];
      const bool pnext = px ^ (parity[static_cast<size_t>(x)] != 0);
      parent[static_cast<size_t>(x)] = r;
      parity[static_cast<size_t>(x)] = px ? 1 : 0;
      x = next;
      px = pnext;
    }
    return {r, p};
  }
  // Ties x and y with direction(y) = direction(x) xor rel.
  void unite(Index x, Index y, bool rel) {
    auto [rx, px] = find(x);
    auto [ry, py] = find(y);
    if (rx == ry) {
      if ((px ^ py) != rel) bad[static_cast<size_t>(rx)] = 1;
      return;
    }
    if (rx > ry) {
      std::swap(rx, ry);
      std::swap(px, py);
    }
    parent[static_cast<size_t>(ry)] = rx;
    parity[static_cast<size_t>(ry)] = (px ^ py ^ rel) ? 1 : 0;
    bad[static_cast<size_t>(rx)] |= bad[static_cast<size_t>(ry)];
  }
};

}  // namespace

EdgeChains edge_chains(const BlockStructure& s) {
  // Edge nodes in ascending key order.
  std::map<EdgeKey, Index> node;
  const std::vector<BlockId> blocks = s.block_ids();
  for (const BlockId id : blocks) {
    const Block& b = s.block(id);
    for (int e = 0; e < 12; ++e) node.emplace(block_edge(b, e), 0);
  }
  std::vector<EdgeKey> keys;
  keys.reserve(node.size());
  for (auto& [key, index] : node) {
    index = static_cast<Index>(keys.size());
    keys.push_back(key);
  }
  ParityUnionFind uf(keys.size());
  for (const BlockId id : blocks) {
    const Block& b = s.block(id);
    for (int a = 0; a < 3; ++a) {
      const Index n0 = node.at(block_edge(b, 4 * a));
      const bool f0 = block_edge_forward(b, 4 * a);
      for (int k = 1; k < 4; ++k) {
        uf.unite(n0, node.at(block_edge(b, 4 * a + k)), f0 != block_edge_forward(b, 4 * a + k));
      }
    }
  }
  // Roots are the smallest node of their class (unite keeps the smaller), so
  // numbering chains in node order numbers them by smallest edge key.
  EdgeChains out;
  std::vector<Index> chain_of_root(keys.size(), -1);
  for (size_t i = 0; i < keys.size(); ++i) {
    const auto [root, reversed] = uf.find(static_cast<Index>(i));
    Index& c = chain_of_root[static_cast<size_t>(root)];
    if (c < 0) {
      c = static_cast<Index>(out.chains.size());
      out.chains.emplace_back();
      out.chains.back().orientable = uf.bad[static_cast<size_t>(root)] == 0;
    }
    out.chains[static_cast<size_t>(c)].edges.push_back({keys[i], reversed});
    out.chain_of_edge.emplace_hint(out.chain_of_edge.end(), keys[i], c);
  }
  out.block_axis_chain.assign(s.blocks.size(), {-1, -1, -1});
  for (const BlockId id : blocks) {
    const Block& b = s.block(id);
    for (int a = 0; a < 3; ++a) {
      const Index c = out.chain_of_edge.at(block_edge(b, 4 * a));
      out.block_axis_chain[static_cast<size_t>(id.value)][static_cast<size_t>(a)] = c;
      out.chains[static_cast<size_t>(c)].axes.push_back({id, a});
    }
  }
  return out;
}

BlockSeeds block_seeds(const BlockStructure& s, BlockId id) {
  const Block& b = s.block(id);
  BlockSeeds out;
  for (int a = 0; a < 3; ++a) {
    const auto it = s.seeds.find(block_edge(b, 4 * a));
    if (it == s.seeds.end()) continue;
    out.divisions[static_cast<size_t>(a)] = it->second.divisions;
    const double g = it->second.grading;
    out.grading[static_cast<size_t>(a)] = block_edge_forward(b, 4 * a) ? g : 1.0 / g;
  }
  return out;
}

std::int64_t num_hexes(const BlockStructure& s) {
  std::int64_t n = 0;
  for (const BlockId id : s.block_ids()) {
    const Divisions d = block_seeds(s, id).divisions;
    n += std::int64_t{d[0]} * d[1] * d[2];
  }
  return n;
}

std::int64_t num_boundary_quads(const BlockStructure& s) {
  std::int64_t n = 0;
  for (const TopologyFace& f : block_topology(s).faces) {
    if (f.uses.size() != 1) continue;
    const Divisions d = block_seeds(s, f.uses[0].block).divisions;
    const int normal = f.uses[0].side / 2;  // sides u=0, u=1, v=0, ...
    n += std::int64_t{d[(normal + 1) % 3]} * d[(normal + 2) % 3];
  }
  return n;
}

void fill_chain_seeds(BlockStructure& s, const EdgeChains& chains, Index default_divisions) {
  std::map<EdgeKey, EdgeSeed> seeds;
  for (const EdgeChain& chain : chains.chains) {
    // The chain's seed, in the chain's direction.
    std::optional<EdgeSeed> chain_seed;
    for (const ChainEdge& e : chain.edges) {
      const auto it = s.seeds.find(e.edge);
      if (it == s.seeds.end()) continue;
      chain_seed = it->second;
      if (e.reversed) chain_seed->grading = 1.0 / chain_seed->grading;
      break;
    }
    if (!chain_seed) chain_seed = EdgeSeed{default_divisions, 1.0};
    for (const ChainEdge& e : chain.edges) {
      const auto it = s.seeds.find(e.edge);
      if (it != s.seeds.end()) {
        seeds.emplace(e.edge, it->second);
      } else {
        EdgeSeed seed = *chain_seed;
        if (e.reversed) seed.grading = 1.0 / seed.grading;
        seeds.emplace(e.edge, seed);
      }
    }
  }
  s.seeds = std::move(seeds);
}

void fill_chain_seeds(BlockStructure& s, Index default_divisions) {
  fill_chain_seeds(s, edge_chains(s), default_divisions);
}

}  // namespace femesh
