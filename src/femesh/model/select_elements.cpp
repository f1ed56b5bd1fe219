// See select_elements.hpp.
#include "femesh/model/select_elements.hpp"

#include <fmt/format.h>
#include <tbb/parallel_for.h>

#include <algorithm>

#include "femesh/core/error.hpp"
#include "femesh/model/select_faces.hpp"

namespace femesh {

std::vector<Index> select_elements(const ElementSetRule& rule, const FeModel& model,
                                   const PartTopology& part, const NamedIds& by_material,
                                   const std::string& where) {
  const FePart& p = model.parts[part.part];
  const int npe = nodes_per_element(p.element_type);
  std::vector<Index> out;
  std::string what;
  if (const auto* b = std::get_if<element_rule::Blocks>(&rule)) {
    if (p.element_block.size() != static_cast<size_t>(p.num_elements)) {
      throw InputError(where, fmt::format("part '{}' does not know its elements' blocks", p.name));
    }
    std::vector<std::int32_t> blocks = b->blocks;
    std::sort(blocks.begin(), blocks.end());
    for (std::int32_t id : blocks) {
      if (std::find(p.element_block.begin(), p.element_block.end(), id) == p.element_block.end()) {
        throw InputError(where, fmt::format("part '{}' has no block {}", p.name, id));
      }
    }
    for (Index e = 0; e < p.num_elements; ++e) {
      if (std::binary_search(blocks.begin(), blocks.end(), p.element_block[e]))
        out.push_back(p.first_element + e);
    }
    what = "the blocks";
  } else if (const auto* box = std::get_if<element_rule::Box>(&rule)) {
    std::vector<std::uint8_t> flag(p.num_elements, 0);
    tbb::parallel_for(tbb::blocked_range<Index>(0, p.num_elements, 1024),
                      [&](const tbb::blocked_range<Index>& r) {
                        for (Index e = r.begin(); e != r.end(); ++e) {
                          const Index* c = p.connectivity.data() + static_cast<size_t>(e) * npe;
                          bool inside = true;
                          if (box->all_nodes) {
                            for (int i = 0; i < npe && inside; ++i)
                              inside = in_box(model.nodes[c[i]], box->min, box->max);
                          } else {
                            Vec3 centroid = Vec3::Zero();
                            for (int i = 0; i < 8; ++i) centroid += model.nodes[c[i]];
                            inside = in_box(centroid / 8.0, box->min, box->max);
                          }
                          flag[e] = inside ? 1 : 0;
                        }
                      });
    for (Index e = 0; e < p.num_elements; ++e)
      if (flag[e] != 0) out.push_back(p.first_element + e);
    what = box->all_nodes ? "the box (all nodes inside)" : "the box (centroids inside)";
  } else {
    const auto& m = std::get<element_rule::Material>(rule);
    if (const auto it = by_material.find(m.material); it != by_material.end()) out = it->second;
    what = fmt::format("material '{}'", m.material);
  }
  if (out.empty()) {
    throw InputError(
        where, fmt::format("empty selection: {} selects no element of part '{}'", what, p.name));
  }
  return out;
}

}  // namespace femesh
