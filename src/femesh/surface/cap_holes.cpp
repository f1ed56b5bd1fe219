#include "femesh/surface/cap_holes.hpp"

#include <unordered_map>
#include <vector>

namespace femesh {

Index cap_holes(TriangleSurface& s) {
  auto key = [](Index a, Index b) {
    return (std::uint64_t(std::uint32_t(a)) << 32) | std::uint32_t(b);
  };
  // Directed edges; a boundary edge a->b has no b->a.
  std::unordered_map<std::uint64_t, int> directed;
  for (const Tri& t : s.triangles)
    for (int c = 0; c < 3; ++c) ++directed[key(t[c], t[(c + 1) % 3])];
  // The cap runs each boundary edge a->b as b->a: next[b] = a.
  std::unordered_map<Index, Index> next;
  std::unordered_map<Index, int> starts;
  for (const auto& [k, n] : directed) {
    const Index a = static_cast<Index>(k >> 32), b = static_cast<Index>(k & 0xFFFFFFFFu);
    if (directed.count(key(b, a))) continue;
    next[b] = a;
    ++starts[b];
  }
  Index capped = 0;
  std::unordered_map<Index, bool> used;
  for (const auto& [first, unused] : next) {
    if (used[first] || starts[first] != 1) continue;
    std::vector<Index> loop;
    Index v = first;
    bool closed = false;
    while (!used[v] && starts[v] == 1 && next.count(v)) {
      used[v] = true;
      loop.push_back(v);
      v = next[v];
      if (v == first) {
        closed = true;
        break;
      }
    }
    if (!closed || loop.size() < 3) continue;
    if (loop.size() == 3) {
      s.triangles.push_back({loop[0], loop[1], loop[2]});
    } else {
      Vec3 centre = Vec3::Zero();
      for (Index p : loop) centre += s.points[p];
      centre /= double(loop.size());
      const Index c = s.num_points();
      s.points.push_back(centre);
      for (size_t i = 0; i < loop.size(); ++i)
        s.triangles.push_back({loop[i], loop[(i + 1) % loop.size()], c});
    }
    ++capped;
  }
  return capped;
}

}  // namespace femesh
