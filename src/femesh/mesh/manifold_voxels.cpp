#include "femesh/mesh/manifold_voxels.hpp"

#include <algorithm>
#include <limits>

namespace femesh {
namespace {

struct Grid {
  std::array<Index, 3> n;
  std::int64_t cell(Index i, Index j, Index k) const {
    return i + std::int64_t(n[0]) * (j + std::int64_t(n[1]) * k);
  }
  bool inner(Index i, Index j, Index k) const {
    return i > 0 && j > 0 && k > 0 && i < n[0] - 1 && j < n[1] - 1 && k < n[2] - 1;
  }
};

// Are the cells of the 2x2x2 block (bit c = x + 2y + 4z) in `mask` face-connected?
bool face_connected(unsigned mask) {
  if (mask == 0) return true;
  unsigned seen = mask & (~mask + 1);  // the lowest cell
  for (;;) {
    unsigned grow = seen;
    for (int c = 0; c < 8; ++c) {
      if (!(seen >> c & 1)) continue;
      for (int bit : {1, 2, 4}) grow |= (1u << (c ^ bit)) & mask;
    }
    if (grow == seen) break;
    seen = grow;
  }
  return seen == mask;
}

// The 256 configurations of the 2x2x2 block around a vertex: 1 if the
// boundary is not a manifold there (kept or empty cells not face-connected).
std::array<std::uint8_t, 256> bad_vertex_table() {
  std::array<std::uint8_t, 256> t{};
  for (unsigned m = 0; m < 256; ++m) t[m] = !face_connected(m) || !face_connected(~m & 0xFFu);
  return t;
}

enum class Defect { none, edge, vertex, thin };

}  // namespace

namespace {

// One scan: the defects found, each mended at once by adding one cell (if
// `mend`). Returns how many were found.
Index scan(const Grid& g, std::vector<std::uint8_t>& keep,
           const std::function<double(std::int64_t)>* closeness, VoxelRepairReport* report) {
  static const std::array<std::uint8_t, 256> bad = bad_vertex_table();
  Index found = 0;
  auto add_best = [&](const std::array<std::int64_t, 8>& cells, const std::array<bool, 8>& can,
                      Defect kind) {
    ++found;
    if (closeness == nullptr) return;
    std::int64_t best = -1;
    double best_score = std::numeric_limits<double>::infinity();
    for (int c = 0; c < 8; ++c) {
      if (!can[c]) continue;
      const double s = (*closeness)(cells[c]);
      if (best < 0 || s < best_score) {
        best = cells[c];
        best_score = s;
      }
    }
    if (best < 0) return;
    keep[static_cast<size_t>(best)] = 1;
    ++report->added;
    if (kind == Defect::edge) ++report->edge_defects;
    if (kind == Defect::vertex) ++report->vertex_defects;
    if (kind == Defect::thin) ++report->thin_defects;
  };
  // Vertices (i, j, k) with the cells (i-1..i, j-1..j, k-1..k) around them.
  for (Index k = 1; k < g.n[2]; ++k)
    for (Index j = 1; j < g.n[1]; ++j)
      for (Index i = 1; i < g.n[0]; ++i) {
        std::array<std::int64_t, 8> cells;
        std::array<Index, 8> ci, cj, ck;
        unsigned mask = 0;
        for (int c = 0; c < 8; ++c) {
          ci[c] = i - 1 + (c & 1);
          cj[c] = j - 1 + (c >> 1 & 1);
          ck[c] = k - 1 + (c >> 2 & 1);
          cells[c] = g.cell(ci[c], cj[c], ck[c]);
          if (keep[static_cast<size_t>(cells[c])]) mask |= 1u << c;
        }
        if (mask == 0 || mask == 0xFF) continue;
        // Edge configurations: on each of the 12 edges of the block's centre
        // lines... the 4 cells around each of the 6 grid edges at this vertex
        // are the 6 faces' 2x2 of the block: a diagonal pair alone is a defect.
        std::array<bool, 8> can{};
        for (int c = 0; c < 8; ++c) {
          can[c] = !(mask >> c & 1) && g.inner(ci[c], cj[c], ck[c]);
        }
        Defect kind = Defect::none;
        for (int axis = 0; axis < 3 && kind == Defect::none; ++axis) {
          const int bit = 1 << axis;
          // The four cells around the grid edge from this vertex along +axis
          // (or -axis) are the block's cells with that bit 0 (1).
          for (int side = 0; side < 2 && kind == Defect::none; ++side) {
            std::array<int, 4> q;
            int m = 0;
            for (int c = 0; c < 8; ++c)
              if (((c & bit) != 0) == (side == 1)) q[m++] = c;
            // q in bit order: q[0], q[3] diagonal and q[1], q[2] diagonal.
            const bool a0 = mask >> q[0] & 1, a1 = mask >> q[1] & 1, a2 = mask >> q[2] & 1,
                       a3 = mask >> q[3] & 1;
            if ((a0 && a3 && !a1 && !a2) || (a1 && a2 && !a0 && !a3)) kind = Defect::edge;
          }
        }
        if (kind == Defect::none && bad[mask]) kind = Defect::vertex;
        if (kind != Defect::none) add_best(cells, can, kind);
      }
  // One-cell necks: a kept cell whose two neighbours along an axis are empty.
  for (Index k = 1; k < g.n[2] - 1; ++k)
    for (Index j = 1; j < g.n[1] - 1; ++j)
      for (Index i = 1; i < g.n[0] - 1; ++i) {
        if (!keep[static_cast<size_t>(g.cell(i, j, k))]) continue;
        const std::array<Index, 3> p{i, j, k};
        for (int a = 0; a < 3; ++a) {
          std::array<Index, 3> lo = p, hi = p;
          --lo[a];
          ++hi[a];
          const std::int64_t cl = g.cell(lo[0], lo[1], lo[2]), ch = g.cell(hi[0], hi[1], hi[2]);
          if (keep[static_cast<size_t>(cl)] || keep[static_cast<size_t>(ch)]) continue;
          std::array<std::int64_t, 8> cells{cl, ch};
          std::array<bool, 8> can{g.inner(lo[0], lo[1], lo[2]), g.inner(hi[0], hi[1], hi[2])};
          add_best(cells, can, Defect::thin);
          break;
        }
      }
  return found;
}

}  // namespace

VoxelRepairReport make_voxels_manifold(const std::array<Index, 3>& cells,
                                       std::vector<std::uint8_t>& keep,
                                       const std::function<double(std::int64_t)>& closeness,
                                       int max_passes) {
  const Grid g{cells};
  VoxelRepairReport r;
  for (r.passes = 0; r.passes < max_passes; ++r.passes) {
    const Index before = r.added;
    scan(g, keep, &closeness, &r);
    if (r.added == before) break;
  }
  r.left = count_voxel_defects(cells, keep);
  return r;
}

Index count_voxel_defects(const std::array<Index, 3>& cells,
                          const std::vector<std::uint8_t>& keep) {
  std::vector<std::uint8_t> copy = keep;
  return scan(Grid{cells}, copy, nullptr, nullptr);
}

}  // namespace femesh
