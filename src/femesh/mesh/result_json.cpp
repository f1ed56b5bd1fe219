#include "femesh/mesh/result_json.hpp"

#include <algorithm>

namespace femesh {
namespace {

nlohmann::json vec_json(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

nlohmann::json result_json(const MeshSurfaceResult& r) {
  nlohmann::json j;
  j["surface"] = to_json(r.diagnosis);
  nlohmann::json corners = nlohmann::json::array();
  for (const Vec3& c : r.block.corners) corners.push_back(vec_json(c));
  nlohmann::json axes = nlohmann::json::array();
  for (int a = 0; a < 3; ++a) axes.push_back(vec_json(r.block.axes.col(a)));
  j["block"] = {{"corners", corners},
                {"axes", axes},
                {"extent", vec_json(r.block.extent)},
                {"divisions", {r.divisions[0], r.divisions[1], r.divisions[2]}}};
  j["mesh"] = {{"nodes", r.mesh.num_nodes()},
               {"hexes", r.mesh.num_hexes()},
               {"surface_nodes", std::count(r.mesh.node_on_surface.begin(),
                                            r.mesh.node_on_surface.end(), std::uint8_t{1})}};
  j["untangle"] = {{"inverted_before", r.untangle.num_inverted_before},
                   {"inverted_after", r.untangle.num_inverted_after},
                   {"sweeps", r.untangle.num_sweeps},
                   {"node_moves", r.untangle.num_node_moves},
                   {"skipped", r.untangle.skipped}};
  j["quality"] = to_json(r.summary);
  j["warnings"] = r.warnings;
  return j;
}

}  // namespace femesh
