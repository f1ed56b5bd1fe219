// See set_chain_seeds.hpp.
#include "femesh/blocks/set_chain_seeds.hpp"

#include <cmath>

#include "femesh/blocks/edge_chains.hpp"
#include "femesh/core/error.hpp"

namespace femesh {
namespace {

constexpr Index kMaxDivisions = 1'000'000;

// A directed edge picking a chain: the chain and whether (from -> to) runs
// against the chain's direction.
struct ChainPick {
  Index chain = -1;
  bool reversed = false;
};

ChainPick pick_edge(const BlockStructure& s, const EdgeChains& chains, VertexId from, VertexId to) {
  const EdgeKey key = make_edge_key(from, to);
  const auto it = chains.chain_of_edge.find(key);
  if (it == chains.chain_of_edge.end()) {
    (void)s.vertex(from);
    (void)s.vertex(to);
    throw InputError(item_name(EdgeKey{from, to}), "is not an edge of any block");
  }
  bool reversed = from != key.a;
  for (const ChainEdge& ce : chains.chains[static_cast<size_t>(it->second)].edges) {
    if (ce.edge == key) reversed = reversed != ce.reversed;
  }
  return {it->second, reversed};
}

std::vector<ChainPick> pick(const BlockStructure& s, const EdgeChains& chains,
                            const ChainTarget& target) {
  if (const auto* e = std::get_if<EdgeChainRef>(&target)) {
    return {pick_edge(s, chains, e->edge.a, e->edge.b)};
  }
  if (const auto* ba = std::get_if<BlockAxisChainRef>(&target)) {
    const Block& b = s.block(ba->block);
    if (ba->axis < 0 || ba->axis > 2) {
      throw InputError(item_name(ba->block), "has no axis " + std::to_string(ba->axis) +
                                                 "; axes are 0 (i), 1 (j), 2 (k)");
    }
    const auto& ends = hex::kEdges[static_cast<size_t>(4 * ba->axis)];
    return {pick_edge(s, chains, b.vertices[static_cast<size_t>(ends[0])],
                      b.vertices[static_cast<size_t>(ends[1])])};
  }
  std::vector<ChainPick> all;
  for (size_t c = 0; c < chains.chains.size(); ++c) all.push_back({static_cast<Index>(c), false});
  return all;
}

}  // namespace

BlockStructure edit_structure(const BlockStructure& s, const SetDivisions& e) {
  if (e.count.has_value() == e.element_size.has_value()) {
    throw InputError("set_divisions", "give exactly one of a count and an element size");
  }
  if (e.count && (*e.count < 1 || *e.count > kMaxDivisions)) {
    throw InputError("divisions", "must be between 1 and " + std::to_string(kMaxDivisions) +
                                      ", not " + std::to_string(*e.count));
  }
  if (e.element_size && !(std::isfinite(*e.element_size) && *e.element_size > 0)) {
    throw InputError("element size", "must be a positive number");
  }
  const EdgeChains chains = edge_chains(s);
  BlockStructure out = s;
  for (const ChainPick& p : pick(s, chains, e.target)) {
    const EdgeChain& chain = chains.chains[static_cast<size_t>(p.chain)];
    Index n = e.count.value_or(1);
    if (e.element_size) {
      double sum = 0;
      for (const ChainEdge& ce : chain.edges) {
        sum += (s.vertex(ce.edge.a).position - s.vertex(ce.edge.b).position).norm();
      }
      const double len = sum / static_cast<double>(chain.edges.size());
      const double k = std::ceil(len / *e.element_size - 1e-9);
      if (!(k <= kMaxDivisions)) {
        throw InputError("element size", "gives more than " + std::to_string(kMaxDivisions) +
                                             " divisions along " + item_name(chain.edges[0].edge));
      }
      n = std::max<Index>(1, static_cast<Index>(k));
    }
    for (const ChainEdge& ce : chain.edges) out.seeds[ce.edge].divisions = n;
  }
  return out;
}

BlockStructure edit_structure(const BlockStructure& s, const SetGrading& e) {
  if (!(std::isfinite(e.ratio) && e.ratio > 0)) {
    throw InputError("grading", "must be a positive number (first / last element length)");
  }
  const EdgeChains chains = edge_chains(s);
  BlockStructure out = s;
  for (const ChainPick& p : pick(s, chains, e.target)) {
    const EdgeChain& chain = chains.chains[static_cast<size_t>(p.chain)];
    if (!chain.orientable && e.ratio != 1.0) {
      throw InputError(item_name(chain.edges[0].edge),
                       "its chain cannot be directed consistently, so it cannot be graded");
    }
    const double along_chain = p.reversed ? 1.0 / e.ratio : e.ratio;
    for (const ChainEdge& ce : chain.edges) {
      out.seeds[ce.edge].grading = ce.reversed ? 1.0 / along_chain : along_chain;
    }
  }
  return out;
}

}  // namespace femesh
