// A label's binary mask, its largest component, its cavities filled; see label_mask.hpp.
#include "femesh/image/label_mask.hpp"

#include <algorithm>
#include <limits>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// Flood fill from `seed` through voxels with `value` in `grid` that still
// have component -1, giving them `id`; returns the count. Iterative (a stack
// of linear indices): a bone's label holds millions of voxels.
std::int64_t flood(const LabelMask& m, const std::vector<std::uint8_t>& grid, std::uint8_t value,
                   std::int64_t seed, std::int32_t id, std::vector<std::int32_t>& component,
                   std::vector<std::int64_t>& stack) {
  const std::int64_t nx = m.dims[0], nxy = nx * m.dims[1];
  const std::int64_t n = nxy * m.dims[2];
  const std::int64_t steps[6] = {1, -1, nx, -nx, nxy, -nxy};
  std::int64_t count = 0;
  stack.clear();
  stack.push_back(seed);
  component[seed] = id;
  while (!stack.empty()) {
    const std::int64_t v = stack.back();
    stack.pop_back();
    ++count;
    const std::int64_t i = v % nx, j = (v / nx) % m.dims[1], k = v / nxy;
    const bool inner[6] = {i + 1 < nx, i > 0, j + 1 < m.dims[1], j > 0, k + 1 < m.dims[2], k > 0};
    for (int d = 0; d < 6; ++d) {
      if (!inner[d]) continue;
      const std::int64_t w = v + steps[d];
      if (w < 0 || w >= n || component[w] != -1 || grid[w] != value) continue;
      component[w] = id;
      stack.push_back(w);
    }
  }
  return count;
}

}  // namespace

LabelMask make_label_mask(const CtImage& image, std::int32_t label,
                          const LabelMaskOptions& options) {
  const auto value = static_cast<float>(label);
  std::array<Index, 3> lo{std::numeric_limits<Index>::max(), std::numeric_limits<Index>::max(),
                          std::numeric_limits<Index>::max()};
  std::array<Index, 3> hi{-1, -1, -1};
  LabelMask m;
  for (Index k = 0; k < image.dims[2]; ++k) {
    for (Index j = 0; j < image.dims[1]; ++j) {
      const std::int64_t base = image.linear_index(0, j, k);
      for (Index i = 0; i < image.dims[0]; ++i) {
        if (image.values[base + i] != value) continue;
        ++m.label_voxels;
        const Index ijk[3] = {i, j, k};
        for (int a = 0; a < 3; ++a) {
          lo[a] = std::min(lo[a], ijk[a]);
          hi[a] = std::max(hi[a], ijk[a]);
        }
      }
    }
  }
  if (m.label_voxels == 0) {
    throw InputError("label " + std::to_string(label), "no voxel of this label in the image");
  }
  for (int a = 0; a < 3; ++a) {
    m.first[a] = lo[a] - 1;
    m.dims[a] = hi[a] - lo[a] + 3;
  }
  const std::int64_t n = std::int64_t{m.dims[0]} * m.dims[1] * m.dims[2];
  m.inside.assign(static_cast<size_t>(n), 0);
  for (Index k = 1; k + 1 < m.dims[2]; ++k) {
    for (Index j = 1; j + 1 < m.dims[1]; ++j) {
      const std::int64_t src = image.linear_index(m.first[0] + 1, m.first[1] + j, m.first[2] + k);
      const std::int64_t dst = m.linear_index(1, j, k);
      for (Index i = 0; i + 2 < m.dims[0]; ++i) {
        m.inside[dst + i] = image.values[src + i] == value ? 1 : 0;
      }
    }
  }

  std::vector<std::int32_t> component(static_cast<size_t>(n), -1);
  std::vector<std::int64_t> stack;
  std::int32_t best = -1;
  std::int64_t best_count = 0;
  for (std::int64_t v = 0; v < n; ++v) {
    if (m.inside[v] == 0 || component[v] != -1) continue;
    const auto id = static_cast<std::int32_t>(m.num_components++);
    const std::int64_t count = flood(m, m.inside, 1, v, id, component, stack);
    if (count > best_count) {
      best = id;
      best_count = count;
    }
  }
  if (options.keep_largest_component && m.num_components > 1) {
    for (std::int64_t v = 0; v < n; ++v) {
      if (m.inside[v] != 0 && component[v] != best) {
        m.inside[v] = 0;
        ++m.dropped_voxels;
      }
    }
  }
  if (options.fill_cavities) {
    // The background reachable from the border (voxel 0 is border and
    // background); whatever background is left is enclosed.
    std::fill(component.begin(), component.end(), -1);
    flood(m, m.inside, 0, 0, 0, component, stack);
    for (std::int64_t v = 0; v < n; ++v) {
      if (m.inside[v] == 0 && component[v] != 0) {
        m.inside[v] = 1;
        ++m.filled_voxels;
      }
    }
  }
  m.inside_voxels = std::count(m.inside.begin(), m.inside.end(), std::uint8_t{1});
  return m;
}

}  // namespace femesh
