#include "femesh/mesh/result_json.hpp"

#include <algorithm>

namespace femesh {
namespace {

nlohmann::json vec_json(const Vec3& v) { return {v[0], v[1], v[2]}; }

}  // namespace

nlohmann::json mesh_counts_json(const HexMesh& mesh) {
  return {{"nodes", mesh.num_nodes()},
          {"hexes", mesh.num_hexes()},
          {"surface_nodes",
           std::count(mesh.node_on_surface.begin(), mesh.node_on_surface.end(), std::uint8_t{1})}};
}

nlohmann::json to_json(const UntangleReport& r) {
  return {{"inverted_before", r.num_inverted_before},
          {"inverted_after", r.num_inverted_after},
          {"sweeps", r.num_sweeps},
          {"node_moves", r.num_node_moves},
          {"skipped", r.skipped}};
}

nlohmann::json smoothing_json(const MultiblockMesh& m) {
  return {{"surface_iterations", m.surface_smoothing.iterations},
          {"surface_rms_move", m.surface_smoothing.rms_move},
          {"interior_iterations", m.interior_smoothing.iterations},
          {"interior_residual", m.interior_smoothing.relative_residual},
          {"elliptic_iterations", m.elliptic.iterations},
          {"elliptic_residual", m.elliptic.relative_residual},
          {"elliptic_levels", m.elliptic.levels},
          {"elliptic_coarse_sweeps", m.elliptic.coarse_sweeps},
          {"elliptic_irregular_nodes", m.elliptic.irregular_nodes},
          {"projection_fallbacks", m.projection_fallbacks},
          {"surface_quads",
           {{"sweeps", m.surface_quads.sweeps},
            {"moves", m.surface_quads.moves},
            {"min_sine_before", m.surface_quads.min_before},
            {"min_sine_after", m.surface_quads.min_after}}}};
}

nlohmann::json to_json(const GuardedSmoothReport& g) {
  return {{"sweeps", g.sweeps},
          {"moves", g.moves},
          {"search_moves", g.search_moves},
          {"min_scaled_jacobian_before", g.min_scaled_jacobian_before},
          {"min_scaled_jacobian_after", g.min_scaled_jacobian_after}};
}

nlohmann::json to_json(const OptimizeReport& o) {
  return {{"invalid_before", o.invalid_before},
          {"invalid_after", o.invalid_after},
          {"min_scaled_jacobian_before", o.min_scaled_jacobian_before},
          {"min_scaled_jacobian_after", o.min_scaled_jacobian_after},
          {"mean_scaled_jacobian_before", o.mean_scaled_jacobian_before},
          {"mean_scaled_jacobian_after", o.mean_scaled_jacobian_after},
          {"untangle_passes", o.untangle_passes},
          {"improve_passes", o.improve_passes},
          {"iterations", o.iterations},
          {"evaluations", o.evaluations},
          {"hex_evaluations", o.hex_evaluations},
          {"max_region_hexes", o.max_region_hexes},
          {"nodes_put_back", o.nodes_put_back},
          {"seconds", o.seconds}};
}

nlohmann::json to_json(const OptimizeSummary& o) {
  if (!o.ran) return {{"ran", false}};
  nlohmann::json j = {{"ran", true},
                      {"invalid_before", o.invalid_before()},
                      {"invalid_after", o.invalid_after()},
                      {"features_fixed", to_json(o.features_fixed)}};
  j["features_released"] =
      o.features_released ? to_json(*o.features_released) : nlohmann::json(nullptr);
  j["vertices_released"] =
      o.vertices_released ? to_json(*o.vertices_released) : nlohmann::json(nullptr);
  j["seconds"] = o.seconds();
  return j;
}

nlohmann::json to_json(const BoundaryLayerReport& r) {
  if (!r.inserted) return {{"inserted", false}};
  return {{"inserted", true},
          {"nodes", r.nodes},
          {"hexes", r.hexes},
          {"untangle", to_json(r.untangle)},
          {"optimize", to_json(r.optimize)},
          {"guarded_smoothing", to_json(r.guarded)},
          {"retry", r.retry ? to_json(*r.retry) : nlohmann::json(nullptr)},
          {"retry_kept", r.retry_kept},
          {"interior", r.interior ? to_json(*r.interior) : nlohmann::json(nullptr)},
          {"surface_search", to_json(r.surface_search)},
          {"search", to_json(r.search)}};
}

nlohmann::json to_json(const RestoreValidityReport& r) {
  if (!r.ran) return {{"ran", false}};
  return {{"ran", true},
          {"invalid_before", r.invalid_before},
          {"invalid_after", r.invalid_after},
          {"nodes_released", r.nodes_released},
          {"nodes_off_surface", r.nodes_off_surface},
          {"max_off_surface", r.max_off_surface},
          {"untangle", to_json(r.untangle)}};
}

nlohmann::json result_json(const MeshSurfaceResult& r) {
  nlohmann::json j;
  j["surface"] = to_json(r.diagnosis);
  nlohmann::json corners = nlohmann::json::array();
  for (const Vec3& c : r.block.corners) corners.push_back(vec_json(c));
  nlohmann::json axes = nlohmann::json::array();
  for (int a = 0; a < 3; ++a) axes.push_back(vec_json(r.block.axes.col(a)));
  j["block"] = {{"alignment", alignment_name(r.block.alignment)},
                {"corners", corners},
                {"axes", axes},
                {"extent", vec_json(r.block.extent)},
                {"divisions", {r.divisions[0], r.divisions[1], r.divisions[2]}}};
  j["mesh"] = mesh_counts_json(r.mesh);
  j["fit"] = {{"max_surface_distance", r.fit.max_distance},
              {"relative_surface_distance", r.fit.relative_distance},
              {"volume", r.fit.volume},
              {"volume_ratio", r.fit.volume_ratio}};
  j.update(meshing_json(r));
  j["method"] = {{"name", mesh_method_name(r.method)}, {"reason", r.method_reason}};
  j["topology"] = to_json(r.topology);
  j["fidelity"] = to_json(r.fidelity);
  if (r.grid) {
    const GridMeshReport& g = *r.grid;
    j["grid"] = {{"element_size", g.element_size},
                 {"size_reason", g.size_reason},
                 {"thinnest",
                  {{"thickness", g.thinness.thickness},
                   {"gap", g.thinness.gap},
                   {"thinnest", g.thinness.thinnest()},
                   {"at", vec_json(g.thinness.thinnest_at())},
                   {"elements_across", g.elements_across_thinnest()},
                   {"resolved", g.thin_part_resolved()}}},
                 {"cells", {g.grid.cells[0], g.grid.cells[1], g.grid.cells[2]}},
                 {"alignment", alignment_name(g.grid.alignment)},
                 {"cells_inside", g.cells_inside},
                 {"repair",
                  {{"added", g.repair.added},
                   {"edge_defects", g.repair.edge_defects},
                   {"vertex_defects", g.repair.vertex_defects},
                   {"thin_defects", g.repair.thin_defects},
                   {"passes", g.repair.passes},
                   {"left", g.repair.left}}},
                 {"curve_nodes", g.curve_nodes},
                 {"pinned_nodes", g.pinned_nodes},
                 {"holes_capped", g.holes_capped}};
  }
  return j;
}

nlohmann::json to_json(const VariantTrial& f) {
  return {{"ran", f.ran},
          {"invalid_first", f.first.invalid},
          {"min_scaled_jacobian_first", f.first.min_scaled_jacobian},
          {"volume_error_first", f.first.volume_error},
          {"invalid_after", f.after.invalid},
          {"min_scaled_jacobian_after", f.after.min_scaled_jacobian},
          {"volume_error_after", f.after.volume_error},
          {"kept", f.kept}};
}

nlohmann::json to_json(const InteriorFallbackReport& f) {
  nlohmann::json j = to_json(static_cast<const VariantTrial&>(f));
  j["interior"] = interior_method_name(f.interior);
  return j;
}

nlohmann::json meshing_json(const MeshingResult& r) {
  return {{"smoothing", smoothing_json(r)},
          {"untangle", to_json(r.untangle)},
          {"guarded_smoothing", to_json(r.guarded)},
          {"optimize", to_json(r.optimize)},
          {"boundary_layer", to_json(r.layer)},
          {"fallback", to_json(r.fallback)},
          {"interior_fallback", to_json(r.interior_fallback)},
          {"restore_validity", to_json(r.restore)},
          {"quality", to_json(r.summary)},
          {"warnings", r.warnings}};
}

}  // namespace femesh
