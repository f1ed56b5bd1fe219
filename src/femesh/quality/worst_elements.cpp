// The worst elements by scaled Jacobian; see worst_elements.hpp.
#include "femesh/quality/worst_elements.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>
#include <tuple>

#include "femesh/core/error.hpp"

namespace femesh {

std::vector<WorstElement> worst_elements(const HexMesh& mesh, const HexQuality& q, size_t count) {
  const size_t num_hexes = mesh.hexes.size();
  if (q.num_hexes() != num_hexes) {
    throw InputError("quality", "has " + std::to_string(q.num_hexes()) + " hexes, the mesh " +
                                    std::to_string(num_hexes));
  }
  const std::vector<double>& scaled = q[HexMetric::scaled_jacobian];
  auto key = [&](size_t h) {
    const double s = scaled[h] >= verdict::kUndefined ? -1.0 : scaled[h];
    // NaN (a non-finite coordinate) sorts as the worst.
    return std::make_tuple(q.valid(h) ? 1 : 0, std::isnan(s) ? -2.0 : s, h);
  };
  std::vector<size_t> order(num_hexes);
  std::iota(order.begin(), order.end(), size_t{0});
  const size_t n = std::min(count, num_hexes);
  std::partial_sort(order.begin(), order.begin() + static_cast<std::ptrdiff_t>(n), order.end(),
                    [&](size_t a, size_t b) { return key(a) < key(b); });

  std::vector<WorstElement> out;
  out.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    const size_t h = order[i];
    WorstElement w;
    w.hex = static_cast<Index>(h);
    w.element_id = static_cast<Index>(h + 1);
    if (mesh.hex_block.size() == num_hexes) w.block = mesh.hex_block[h];
    for (Index node : mesh.hexes[h]) w.centroid += mesh.nodes[static_cast<size_t>(node)];
    w.centroid /= 8.0;
    w.scaled_jacobian = scaled[h];
    w.min_corner_det = q.min_corner_det[h];
    w.min_jacobian_bound = q.min_jacobian_bound[h];
    w.valid = q.valid(h);
    out.push_back(w);
  }
  return out;
}

}  // namespace femesh
