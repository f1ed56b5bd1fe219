// See select_nodes.hpp.
#include "femesh/model/select_nodes.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>
#include <tbb/parallel_reduce.h>

#include <algorithm>
#include <iterator>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/model/select_faces.hpp"

namespace femesh {
namespace {

Vec3 vec(const Point3& p) { return {p[0], p[1], p[2]}; }

// The part's nodes for which keep(local index) holds, as sorted model ids.
template <class Keep>
std::vector<Index> nodes_where(const FePart& p, const Keep& keep) {
  std::vector<std::uint8_t> flag(p.num_nodes, 0);
  tbb::parallel_for(tbb::blocked_range<Index>(0, p.num_nodes, 4096),
                    [&](const tbb::blocked_range<Index>& r) {
                      for (Index i = r.begin(); i != r.end(); ++i) flag[i] = keep(i) ? 1 : 0;
                    });
  std::vector<Index> out;
  for (Index i = 0; i < p.num_nodes; ++i)
    if (flag[i] != 0) out.push_back(p.first_node + i);
  return out;
}

const std::vector<Index>& earlier_set(const NamedIds& earlier, const std::string& name,
                                      const std::string& where) {
  const auto it = earlier.find(name);
  if (it == earlier.end()) throw InputError(where, fmt::format("unknown node set '{}'", name));
  return it->second;
}

}  // namespace

std::vector<Index> select_nodes(const NodeSetRule& rule, const FeModel& model,
                                const PartTopology& part, const NamedIds& earlier,
                                const std::string& where) {
  const FePart& p = model.parts[part.part];
  const Vec3* x = model.nodes.data() + p.first_node;
  const auto& on_boundary = part.node_on_boundary;
  std::string what;  // the rule, for the empty-selection error
  std::vector<Index> out = std::visit(
      [&](const auto& r) -> std::vector<Index> {
        using R = std::decay_t<decltype(r)>;
        if constexpr (std::is_same_v<R, node_rule::BlockFace>) {
          what = fmt::format("block {} side {}", r.face.block, r.face.side);
          std::vector<Index> ids;
          std::array<Index, 8> nodes{};
          for (const ElementFace& f : block_face_element_faces(model, part, r.face, where)) {
            const int n = element_face_nodes(p, f.element - p.first_element, f.face, nodes);
            ids.insert(ids.end(), nodes.begin(), nodes.begin() + n);
          }
          std::sort(ids.begin(), ids.end());
          ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
          return ids;
        } else if constexpr (std::is_same_v<R, node_rule::Box>) {
          what = r.surface_only ? "the box (surface nodes only)" : "the box";
          return nodes_where(p, [&](Index i) {
            return (!r.surface_only || on_boundary[i] != 0) && in_box(x[i], r.min, r.max);
          });
        } else if constexpr (std::is_same_v<R, node_rule::Sphere>) {
          what = r.surface_only ? "the sphere (surface nodes only)" : "the sphere";
          const Vec3 c = vec(r.centre);
          const double r2 = r.radius * r.radius;
          return nodes_where(p, [&](Index i) {
            return (!r.surface_only || on_boundary[i] != 0) && (x[i] - c).squaredNorm() <= r2;
          });
        } else if constexpr (std::is_same_v<R, node_rule::Frustum>) {
          what = r.surface_only ? "the frustum (surface nodes only)" : "the frustum";
          return nodes_where(p, [&](Index i) {
            if (r.surface_only && on_boundary[i] == 0) return false;
            for (const auto& pl : r.planes)
              if (pl[0] * x[i][0] + pl[1] * x[i][1] + pl[2] * x[i][2] > pl[3]) return false;
            return true;
          });
        } else if constexpr (std::is_same_v<R, node_rule::Nearest>) {
          what = "the nearest node";
          const Vec3 q = vec(r.point);
          using Best = std::pair<double, Index>;
          const Best best = tbb::parallel_reduce(
              tbb::blocked_range<Index>(0, p.num_nodes, 4096),
              Best{std::numeric_limits<double>::infinity(), -1},
              [&](const tbb::blocked_range<Index>& range, Best b) {
                for (Index i = range.begin(); i != range.end(); ++i) {
                  const double d = (x[i] - q).squaredNorm();
                  if (d < b.first) b = {d, i};
                }
                return b;
              },
              [](const Best& a, const Best& b) { return b < a ? b : a; });
          if (best.second < 0) return {};
          return {p.first_node + best.second};
        } else if constexpr (std::is_same_v<R, node_rule::Ids>) {
          what = "the list of ids";
          std::vector<Index> ids;
          ids.reserve(r.ids.size());
          for (Index id : r.ids) {
            if (id < 1 || id > p.num_nodes) {
              throw InputError(where, fmt::format("node id {} is outside part '{}' (ids 1..{})", id,
                                                  p.name, p.num_nodes));
            }
            ids.push_back(p.first_node + id - 1);
          }
          std::sort(ids.begin(), ids.end());
          ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
          return ids;
        } else if constexpr (std::is_same_v<R, node_rule::Union>) {
          what = "the union";
          std::vector<Index> ids;
          for (const std::string& s : r.sets) {
            const std::vector<Index>& add = earlier_set(earlier, s, where);
            std::vector<Index> merged;
            std::set_union(ids.begin(), ids.end(), add.begin(), add.end(),
                           std::back_inserter(merged));
            ids = std::move(merged);
          }
          return ids;
        } else {
          what = fmt::format("the difference {} - {}", r.a, r.b);
          const std::vector<Index>& a = earlier_set(earlier, r.a, where);
          const std::vector<Index>& b = earlier_set(earlier, r.b, where);
          std::vector<Index> ids;
          std::set_difference(a.begin(), a.end(), b.begin(), b.end(), std::back_inserter(ids));
          return ids;
        }
      },
      rule);
  if (out.empty()) {
    throw InputError(where,
                     fmt::format("empty selection: {} selects no node of part '{}'", what, p.name));
  }
  return out;
}

}  // namespace femesh
