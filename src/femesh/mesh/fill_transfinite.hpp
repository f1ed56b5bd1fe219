// Interior nodes of a block by transfinite interpolation.
//
// The Gordon-Hall Boolean sum of linear blends in the three directions:
//   X = (Pu + Pv + Pw - PuPv - PvPw - PuPw + PuPvPw) [boundary]
// where Pu blends the two faces i = 0 and i = I, PuPv the four edges along k,
// and PuPvPw the eight corners. It reproduces every boundary node exactly and,
// for flat faces from a trilinear block, reproduces the trilinear map.
//
// Parameters: (u, v, w) = (i/I, j/J, k/K). Input: `nodes` indexed by `grid`
// with every boundary node set; output: every interior node overwritten.
// Cost: O(#nodes), parallel over k-layers.
#pragma once

#include <vector>

#include "femesh/mesh/block_grid.hpp"

namespace femesh {

void fill_transfinite(const BlockGrid& grid, std::vector<Vec3>& nodes);

// The same with the parameter of each grid line given: params[a][t] in [0, 1],
// increasing, params[a][0] = 0 and params[a][div[a]] = 1 (graded seeds). With
// graded flat faces it reproduces the graded trilinear map.
void fill_transfinite(const BlockGrid& grid, const std::array<std::vector<double>, 3>& params,
                      std::vector<Vec3>& nodes);

// Uniform parameters t / n, t = 0..n, or graded ones whose element lengths form
// a geometric series with first / last = ratio (ratio 1: uniform).
std::vector<double> graded_parameters(Index n, double ratio);

}  // namespace femesh
