#include "femesh/mesh/winslow_levels.hpp"

#include <algorithm>
#include <cstdint>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// How many times every division of every block halves to whole numbers of
// at least min_divisions.
int number_of_levels(const std::vector<StructuredBlockNodes>& blocks, Index min_divisions) {
  if (blocks.empty()) return 0;
  int levels = 0;
  for (;;) {
    const Index stride = Index{2} << levels;
    for (const StructuredBlockNodes& b : blocks)
      for (Index d : b.grid->div)
        if (d % stride != 0 || d / stride < min_divisions) return levels;
    ++levels;
  }
}

// Level s (stride 2^s): the block's hexes of that stride, and the nodes of
// stride 2^(s-1) that are not on it, with their parents.
void add_block(const StructuredBlockNodes& b, Index stride, std::vector<std::uint8_t>& seen,
               WinslowLevel& level) {
  const BlockGrid& fine = *b.grid;
  const auto& global = *b.global;
  const BlockGrid coarse{{fine.div[0] / stride, fine.div[1] / stride, fine.div[2] / stride}};
  auto fine_node = [&](Index coarse_local) {
    const Index ci = coarse_local % coarse.ni();
    const Index cj = (coarse_local / coarse.ni()) % coarse.nj();
    const Index ck = coarse_local / (coarse.ni() * coarse.nj());
    return global[fine.node(ci * stride, cj * stride, ck * stride)];
  };
  for (Index k = 0; k < coarse.div[2]; ++k)
    for (Index j = 0; j < coarse.div[1]; ++j)
      for (Index i = 0; i < coarse.div[0]; ++i) {
        Hex h = coarse.hex(i, j, k, b.flip);
        for (Index& n : h) n = fine_node(n);
        level.hexes.push_back(h);
      }
  const Index half = stride / 2;
  for (Index k = 0; k <= fine.div[2]; k += half)
    for (Index j = 0; j <= fine.div[1]; j += half)
      for (Index i = 0; i <= fine.div[0]; i += half) {
        const Index p[3] = {i, j, k};
        const bool odd[3] = {i % stride != 0, j % stride != 0, k % stride != 0};
        if (!odd[0] && !odd[1] && !odd[2]) continue;
        const Index n = global[fine.node(i, j, k)];
        if (seen[n]) continue;  // a shared face's node, from the block before
        seen[n] = 1;
        level.fine.push_back(n);
        // The corners of the coarse cell (edge, face) whose centre it is.
        for (int c = 0; c < 8; ++c) {
          Index q[3];
          bool used = true;
          for (int a = 0; a < 3; ++a) {
            const int side = (c >> a) & 1;
            if (!odd[a] && side) used = false;
            q[a] = odd[a] ? p[a] + (side ? half : -half) : p[a];
          }
          if (used) level.parents.push_back(global[fine.node(q[0], q[1], q[2])]);
        }
        level.parent_offsets.push_back(static_cast<Index>(level.parents.size()));
      }
}

}  // namespace

std::vector<WinslowLevel> coarser_block_levels(const std::vector<StructuredBlockNodes>& blocks,
                                               Index num_nodes, Index min_divisions) {
  for (const StructuredBlockNodes& b : blocks)
    if (b.grid == nullptr || b.global == nullptr ||
        static_cast<Index>(b.global->size()) != b.grid->num_nodes())
      throw InputError("elliptic interior", "a block's nodes do not match its grid");
  const int count = number_of_levels(blocks, min_divisions);
  std::vector<WinslowLevel> levels(static_cast<size_t>(count));
  std::vector<std::uint8_t> seen(static_cast<size_t>(num_nodes), 0);
  for (int s = 1; s <= count; ++s) {
    std::fill(seen.begin(), seen.end(), 0);
    for (const StructuredBlockNodes& b : blocks) add_block(b, Index{1} << s, seen, levels[s - 1]);
  }
  return levels;
}

}  // namespace femesh
