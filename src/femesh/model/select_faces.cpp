// See select_faces.hpp.
#include "femesh/model/select_faces.hpp"

#include <fmt/format.h>

#include <algorithm>

#include "femesh/core/error.hpp"
#include "femesh/core/element_faces.hpp"

namespace femesh {

std::vector<ElementFace> block_face_element_faces(const FeModel& model, const PartTopology& part,
                                                  const BlockFaceRef& ref,
                                                  const std::string& where) {
  const FePart& p = model.parts[part.part];
  const ExteriorBlockFace* ef = find_exterior_face(part, ref.block, ref.side);
  if (ef == nullptr) {
    throw InputError(where, fmt::format("block {} side {} is not an exterior face of the blocks of "
                                        "part '{}' (see `femesh project show`: faces with "
                                        "\"exterior\": true)",
                                        ref.block, ref.side, p.name));
  }
  const int npe = nodes_per_element(p.element_type);
  std::vector<ElementFace> out;
  out.reserve(ef->hexes.size());
  for (Index h : ef->hexes) {
    const Index* e = p.connectivity.data() + static_cast<size_t>(h) * npe;
    for (std::uint8_t f = 0; f < 6; ++f) {
      const bool on = std::all_of(kFaceCorners[f].begin(), kFaceCorners[f].end(), [&](int c) {
        return std::binary_search(ef->nodes.begin(), ef->nodes.end(), e[c] - p.first_node);
      });
      if (on) {
        out.push_back({h + p.first_element, f});
        break;
      }
    }
  }
  std::sort(out.begin(), out.end(), [](const ElementFace& a, const ElementFace& b) {
    return a.element != b.element ? a.element < b.element : a.face < b.face;
  });
  out.erase(std::unique(out.begin(), out.end()), out.end());
  if (out.empty()) throw InputError(where, "the block face has no element faces");
  return out;
}

std::vector<ElementFace> select_faces(const SurfaceRule& rule, const FeModel& model,
                                      const PartTopology& part, const std::string& where) {
  if (const auto* f = std::get_if<surface_rule::BlockFace>(&rule)) {
    return block_face_element_faces(model, part, f->face, where);
  }
  const auto& box = std::get<surface_rule::Box>(rule);
  const FePart& p = model.parts[part.part];
  std::vector<ElementFace> out;
  std::array<Index, 8> nodes{};
  for (const ElementFace& f : part.boundary_faces) {
    const int n = element_face_nodes(p, f.element - p.first_element, f.face, nodes);
    bool inside = true;
    for (int i = 0; i < n && inside; ++i) inside = in_box(model.nodes[nodes[i]], box.min, box.max);
    if (inside) out.push_back(f);
  }
  if (out.empty()) {
    throw InputError(
        where, fmt::format("no boundary face of part '{}' has all its nodes in the box", p.name));
  }
  return out;
}

}  // namespace femesh
