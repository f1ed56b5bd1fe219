// See split_block.hpp.
#include "femesh/blocks/split_block.hpp"

#include <cmath>
#include <deque>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

std::string edges_of(const Block& b) {
  std::string list;
  for (int k = 0; k < 12; ++k) {
    const EdgeKey e = block_edge(b, k);
    list +=
        (list.empty() ? "" : ", ") + std::to_string(e.a.value) + "-" + std::to_string(e.b.value);
  }
  return list;
}

// Seeds of the two halves of an edge of n elements graded g (along a -> b),
// divided so that the first half has n1 elements.
std::pair<EdgeSeed, EdgeSeed> split_seed(const EdgeSeed& seed, double param) {
  const Index n = seed.divisions;
  if (n < 2) return {EdgeSeed{1, 1.0}, EdgeSeed{1, 1.0}};
  const Index n1 = std::clamp<Index>(static_cast<Index>(std::lround(n * param)), 1, n - 1);
  const Index n2 = n - n1;
  // Element lengths l_i = l_0 q^i with first/last = q^-(n-1).
  const double log_q = -std::log(seed.grading) / (n - 1);
  return {EdgeSeed{n1, std::exp(-log_q * (n1 - 1))}, EdgeSeed{n2, std::exp(-log_q * (n2 - 1))}};
}

}  // namespace

BlockStructure edit_structure(const BlockStructure& s, const SplitBlock& e) {
  const std::string where = item_name(e.block);
  const Block& start = s.block(e.block);
  if (e.axis.has_value() == e.edge.has_value()) {
    throw InputError(where, "give exactly one of an axis (0, 1, 2) and an edge to split across");
  }
  if (!(e.t > 0 && e.t < 1)) {
    throw InputError(where, "split parameter t must lie strictly between 0 and 1");
  }
  int axis = 0;
  double t = e.t;  // from the block's corner-0 side
  if (e.axis) {
    if (*e.axis < 0 || *e.axis > 2) {
      throw InputError(where, "has no axis " + std::to_string(*e.axis) + "; axes are 0, 1, 2");
    }
    axis = *e.axis;
  } else {
    const EdgeKey key = make_edge_key(e.edge->a, e.edge->b);
    int local = -1;
    for (int k = 0; k < 12; ++k) {
      if (block_edge(start, k) == key) local = k;
    }
    if (local < 0) {
      throw InputError(where,
                       item_name(key) + " is not one of its edges (" + edges_of(start) + ")");
    }
    axis = local / 4;
    const bool along =
        start.vertices[static_cast<size_t>(hex::kEdges[static_cast<size_t>(local)][0])] ==
        e.edge->a;
    if (!along) t = 1 - t;
  }

  // Edge uses, to find the blocks sharing a divided edge.
  std::map<EdgeKey, std::vector<BlockEdge>> uses;
  for (const BlockId b : s.block_ids()) {
    for (int k = 0; k < 12; ++k) uses[block_edge(s.block(b), k)].push_back({b, k});
  }

  std::map<EdgeKey, double> divided;  // parameter from key.a to key.b
  std::map<BlockId, int> split_axis;
  std::deque<std::pair<BlockId, std::pair<int, double>>> queue;
  queue.push_back({e.block, {axis, t}});
  while (!queue.empty()) {
    const auto [id, at] = queue.front();
    const auto [a, ta] = at;
    queue.pop_front();
    if (const auto it = split_axis.find(id); it != split_axis.end()) {
      if (it->second != a) {
        throw InputError(item_name(id), "would be split along two axes (" +
                                            std::to_string(it->second) + " and " +
                                            std::to_string(a) + "); the split cannot propagate");
      }
      continue;
    }
    split_axis.emplace(id, a);
    const Block& b = s.block(id);
    for (int k = 4 * a; k < 4 * a + 4; ++k) {
      const EdgeKey key = block_edge(b, k);
      const double param = block_edge_forward(b, k) ? ta : 1 - ta;
      const auto [it, inserted] = divided.emplace(key, param);
      if (!inserted) {
        if (std::abs(it->second - param) > 1e-9) {
          throw InputError(item_name(key),
                           "would be divided at two places; the split cannot "
                           "propagate consistently (use t = 0.5)");
        }
        continue;
      }
      for (const BlockEdge& u : uses.at(key)) {
        if (u.block == id) continue;
        const Block& nb = s.block(u.block);
        const double tn = block_edge_forward(nb, u.local_edge) ? param : 1 - param;
        queue.push_back({u.block, {u.local_edge / 4, tn}});
      }
    }
  }

  BlockStructure out = s;
  std::map<EdgeKey, VertexId> mid;
  for (const auto& [key, param] : divided) {
    const Vec3 pa = s.vertex(key.a).position;
    const Vec3 pb = s.vertex(key.b).position;
    const VertexId m = out.add_vertex(Vertex{(1 - param) * pa + param * pb, false});
    mid.emplace(key, m);
    const auto old = s.seeds.find(key);
    const auto [first, second] = split_seed(old != s.seeds.end() ? old->second : EdgeSeed{}, param);
    out.seeds.erase(key);
    out.seeds[make_edge_key(key.a, m)] = first;  // a -> m, forward
    // m > b, so the key of (m, b) is (b, m), running against a -> b.
    out.seeds[make_edge_key(m, key.b)] = EdgeSeed{second.divisions, 1.0 / second.grading};
  }
  for (const auto& [id, a] : split_axis) {
    const Block b = s.block(id);
    Block lower = b, upper = b;
    for (int k = 4 * a; k < 4 * a + 4; ++k) {
      const auto& ends = hex::kEdges[static_cast<size_t>(k)];
      const VertexId m = mid.at(block_edge(b, k));
      lower.vertices[static_cast<size_t>(ends[1])] = m;
      upper.vertices[static_cast<size_t>(ends[0])] = m;
    }
    out.blocks[static_cast<size_t>(id.value)] = lower;
    out.add_block(upper);
  }
  return out;
}

}  // namespace femesh
