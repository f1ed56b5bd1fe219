// See mirror_blocks.hpp.
#include "femesh/blocks/mirror_blocks.hpp"

#include <cmath>
#include <set>
#include <unordered_map>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

// Vertices hashed on a grid of cell size h, for lookups within h.
class VertexGrid {
 public:
  VertexGrid(const BlockStructure& s, double h) : s_(s), h_(h) {
    for (const VertexId v : s.vertex_ids()) cells_[key(cell(s.vertex(v).position))].push_back(v);
  }
  std::optional<VertexId> nearest_within(const Vec3& p) const {
    std::optional<VertexId> best;
    double best_d = h_;
    const Eigen::Vector3i c = cell(p);
    for (int dx = -1; dx <= 1; ++dx) {
      for (int dy = -1; dy <= 1; ++dy) {
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells_.find(key(c + Eigen::Vector3i(dx, dy, dz)));
          if (it == cells_.end()) continue;
          for (const VertexId v : it->second) {
            const double d = (s_.vertex(v).position - p).norm();
            if (d <= best_d) {
              best_d = d;
              best = v;
            }
          }
        }
      }
    }
    return best;
  }

 private:
  Eigen::Vector3i cell(const Vec3& p) const {
    return (p / h_).array().floor().cast<int>().matrix();
  }
  static std::int64_t key(const Eigen::Vector3i& c) {
    return (std::int64_t{c.x()} * 73856093) ^ (std::int64_t{c.y()} * 19349663) ^
           (std::int64_t{c.z()} * 83492791);
  }
  const BlockStructure& s_;
  double h_;
  std::unordered_map<std::int64_t, std::vector<VertexId>> cells_;
};

constexpr std::array<int, 8> kMirrorOrder = {1, 0, 3, 2, 5, 4, 7, 6};

}  // namespace

Mirror mirror_about_coordinate_plane(std::vector<BlockId> blocks, int axis, double offset) {
  if (axis < 0 || axis > 2) {
    throw InputError("mirror",
                     "no coordinate plane " + std::to_string(axis) + "; use 0 (x), 1 (y) or 2 (z)");
  }
  Mirror m;
  m.blocks = std::move(blocks);
  m.point = Vec3::Zero();
  m.point[axis] = offset;
  m.normal = Vec3::Unit(axis);
  return m;
}

BlockStructure edit_structure(const BlockStructure& s, const Mirror& e) {
  std::vector<BlockId> selected = e.blocks.empty() ? s.block_ids() : e.blocks;
  std::set<BlockId> seen;
  for (const BlockId b : selected) {
    (void)s.block(b);
    if (!seen.insert(b).second) throw InputError(item_name(b), "is selected twice for mirroring");
  }
  if (selected.empty()) throw InputError("mirror", "there are no blocks to mirror");
  if (!(e.point.allFinite() && e.normal.allFinite() && e.normal.norm() > 0)) {
    throw InputError("mirror plane", "needs a finite point and a non-zero finite normal");
  }
  const Vec3 n = e.normal.normalized();
  double tolerance = 0;
  if (e.tolerance) {
    if (!(std::isfinite(*e.tolerance) && *e.tolerance >= 0)) {
      throw InputError("mirror tolerance", "must be a number >= 0");
    }
    tolerance = *e.tolerance;
  } else {
    double sum = 0;
    for (const BlockId b : selected) {
      const BlockCorners c = s.corners(b);
      for (int a = 0; a < 3; ++a) sum += mean_edge_length(c, a);
    }
    tolerance = 1e-3 * sum / (3.0 * static_cast<double>(selected.size()));
  }

  std::set<VertexId> vertices;
  for (const BlockId b : selected) {
    const Block& block = s.block(b);
    vertices.insert(block.vertices.begin(), block.vertices.end());
  }
  BlockStructure out = s;
  std::map<VertexId, VertexId> image;
  {
    const VertexGrid grid(s, tolerance > 0 ? tolerance : 1e-300);
    for (const VertexId v : vertices) {
      const Vertex& vx = s.vertex(v);
      const Vec3 p = vx.position - 2 * (vx.position - e.point).dot(n) * n;
      std::optional<VertexId> same;
      if (tolerance > 0) same = grid.nearest_within(p);
      image[v] = same ? *same : out.add_vertex(Vertex{p, vx.locked});
    }
  }
  for (const BlockId b : selected) {
    const Block& block = s.block(b);
    Block m;
    for (size_t k = 0; k < 8; ++k) {
      m.vertices[k] = image.at(block.vertices[static_cast<size_t>(kMirrorOrder[k])]);
    }
    for (int k = 0; k < 12; ++k) {
      const EdgeKey key = block_edge(m, k);
      if (out.seeds.count(key)) continue;
      const auto& ends = hex::kEdges[static_cast<size_t>(k)];
      const VertexId p =
          block.vertices[static_cast<size_t>(kMirrorOrder[static_cast<size_t>(ends[0])])];
      const VertexId q =
          block.vertices[static_cast<size_t>(kMirrorOrder[static_cast<size_t>(ends[1])])];
      const auto it = s.seeds.find(make_edge_key(p, q));
      if (it == s.seeds.end()) continue;
      EdgeSeed seed = it->second;
      // Original runs p -> q; its image runs image(p) -> image(q).
      if ((p < q) != (image.at(p) < image.at(q))) seed.grading = 1.0 / seed.grading;
      out.seeds[key] = seed;
    }
    out.add_block(m);
  }
  return out;
}

}  // namespace femesh
