// See pipeline_stages.hpp. The rows follow the order a `femesh mesh` run takes.
#include "femesh/mesh/pipeline_stages.hpp"

#include <fmt/format.h>

#include <algorithm>

namespace femesh {
namespace {

using M = StageMethod;

const std::vector<PipelineStage>& table() {
  static const std::vector<PipelineStage> rows = {
      {"read surface",
       M::all,
       {"read surface"},
       "surface/read_surface",
       "VTK readers by extension; coincident points welded (1e-9 of the bounding-box diagonal), "
       "polygons split, degenerate and duplicate triangles dropped",
       "every mesher needs one clean triangle surface, whatever the file",
       {},
       {"surface"},
       "O(T log T)"},
      {"diagnose surface",
       M::all,
       {"diagnose surface"},
       "surface/diagnose_surface",
       "boundary edges and loops, non-manifold edges and vertices, orientation, components, "
       "volume, units guess",
       "each defect becomes a warning before any time is spent meshing",
       {},
       {"surface", "warnings"},
       "O(T log T)"},
      {"closest-point index",
       M::all,
       {"build closest-point index"},
       "surface/closest_point_index",
       "bounding-volume hierarchy over the triangles, exact closest point on a triangle",
       "projection, smoothing and every stage that keeps nodes on the surface query it",
       {},
       {},
       "O(T log T)"},
      {"block and seeds",
       M::block,
       {},
       "blocks/fit_block, blocks/block_divisions",
       "the tighter of the bounding box and the principal-axes box (or as asked), padded; "
       "divisions per axis from N, I,J,K or the element size; an O-grid if asked",
       "the block method needs a structure; `femesh project` brings its own",
       {"alignment", "padding", "divisions", "element_size", "max_elements", "ogrid", "ogrid_core",
        "ogrid_axis"},
       {"block"},
       "O(T)"},
      {"trilinear nodes",
       M::block,
       {"trilinear nodes"},
       "mesh/generate_multiblock_mesh",
       "one node range per structure vertex, edge, face and block interior (shared by topology, "
       "never by merging coordinates); each block's isoparametric map of its corners",
       "blocks that share a face must share its nodes exactly",
       {},
       {"mesh"},
       "O(N)"},
      {"project",
       M::all,
       {"project"},
       "mesh/project_nodes",
       "every exterior node to its closest surface point, or along its grid line towards the "
       "core (--projection lines)",
       "the boundary must lie on the bone",
       {"projection"},
       {"smoothing.projection_fallbacks"},
       "O(n log T)"},
      {"smooth surface",
       M::all,
       {"smooth"},
       "mesh/equalize_edge_chain, mesh/smooth_surface_nodes",
       "feature edges evened out along their curves; every other exterior node by tangential "
       "SOR Laplacian on the surface",
       "projection bunches nodes where the surface curves away from the block",
       {"smooth"},
       {"smoothing.surface_iterations", "smoothing.surface_rms_move"},
       "O(k n (d + log T))"},
      {"surface quads",
       M::block,
       {"surface quads"},
       "mesh/improve_surface_quads",
       "a max-min angle search on the surface opens the quads' worst angles (in the fallback's "
       "build only)",
       "a hex on a nearly flat-angled quad can be no better than that angle's sine",
       {"fallback"},
       {"smoothing.surface_quads"},
       "O(k n log T)"},
      {"interpolate interior",
       M::block,
       {"interpolate interior"},
       "mesh/generate_multiblock_mesh, mesh/fill_transfinite",
       "interior edges straight, interior faces Coons patches, block interiors transfinite",
       "the interior follows the moved boundary",
       {},
       {},
       "O(N)"},
      {"interior smoothing",
       M::all,
       {"smooth interior"},
       "mesh/harmonic_nodes",
       "interior nodes to their discrete harmonic positions by conjugate gradients",
       "transfinite interiors fold where the boundary is concave",
       {"interior", "interior_smooth"},
       {"smoothing.interior_iterations", "smoothing.interior_residual"},
       "O(k N)"},
      {"elliptic interior",
       M::block,
       {"elliptic interior"},
       "mesh/winslow_nodes",
       "Winslow's equations from the harmonic positions (--interior elliptic, the default)",
       "keeps valid what the harmonic interior folds over a concave stretch",
       {"interior"},
       {"smoothing.elliptic_iterations", "smoothing.elliptic_residual"},
       "O(k N)"},
      {"grid cells",
       M::grid,
       {"element size", "cells inside", "manifold cells", "grid hexes"},
       "mesh/mesh_surface_grid, mesh/overlay_grid, mesh/manifold_voxels, mesh/voxel_hex_mesh",
       "the cell size, the cells inside the surface, repaired to a manifold set, as hexes",
       "any genus, no blocks (docs/grid_method.md)",
       {"method", "grid_element_size"},
       {"grid"},
       "O(cells)"},
      {"projected block's fidelity",
       M::block,
       {"fidelity, projected"},
       "mesh/mesh_block_structure, mesh/mesh_surface",
       "--method auto only: the projected, smoothed block's boundary against the surface, both "
       "ways, before any repair; beyond auto's tolerance the block is abandoned and "
       "the grid meshed (the whole block pipeline runs after all if the grid misses one of "
       "auto's requirements)",
       "repair slides boundary nodes along the surface and cannot bring the boundary back to "
       "it: its time would go to a mesh auto would not take",
       {"method"},
       {"method"},
       "O(n log T)"},
      {"untangle",
       M::all,
       {"untangle"},
       "mesh/untangle_hexes",
       "node-wise repair of hexes not proven valid, held nodes held",
       "the stages after it assume a mesh near validity",
       {"untangle"},
       {"untangle"},
       "O(bad nodes)"},
      {"guarded smoothing",
       M::all,
       {"guarded smoothing"},
       "mesh/guarded_smoothing",
       "Laplacian moves kept only where the local minimum scaled Jacobian does not fall "
       "(--guarded-smooth N, off by default)",
       "cheap moves that reach every node and never lower the mesh's minimum",
       {"guarded_smooth"},
       {"guarded_smoothing"},
       "O(k N)"},
      {"optimize",
       M::all,
       {"optimize", "optimize, feature edges sliding", "optimize, vertices sliding"},
       "mesh/optimize_hexes",
       "barrier energy over regions by L-BFGS: untangles what is left, then improves the worst "
       "hexes; held nodes released (feature edges, then vertices) only if hexes stay invalid",
       "node-wise moves cannot untangle what needs several nodes at once",
       {"optimize"},
       {"optimize"},
       "O(k H_region)"},
      {"boundary layer",
       M::all,
       {"boundary layer", "boundary layer thickness, at insertion"},
       "mesh/insert_boundary_layer, mesh/layer_thickness",
       "pillowing: one layer of hexes along the whole surface (with "
       "LayerThicknessOptions::at_insertion, off by default: each copy short of its thickness "
       "target then moved out to it at once)",
       "no hex may have two faces on the surface (a corner hex of a block cannot be good)",
       {"boundary_layer"},
       {"boundary_layer.inserted", "boundary_layer.hexes"},
       "O(H log H)"},
      {"after the layer",
       M::all,
       {"untangle, boundary layer", "guarded smoothing, boundary layer", "optimize, surface fixed",
        "search, surface nodes", "search, surface fixed"},
       "mesh/post_mesh_stages",
       "with every surface node sliding: untangle, optimize, guarded smoothing, one more "
       "optimization kept only if the acceptance rule finds it better; then the surface fixed: "
       "the worst hexes improved, their nodes searched",
       "the layer's hexes are new: they need the repair and improvement the others had",
       {"optimize", "boundary_layer"},
       {"boundary_layer.untangle", "boundary_layer.optimize", "boundary_layer.guarded_smoothing",
        "boundary_layer.retry", "boundary_layer.retry_kept", "boundary_layer.interior",
        "boundary_layer.surface_search", "boundary_layer.search"},
       "O(k N)"},
      {"boundary layer thickness",
       M::all,
       {"boundary layer thickness"},
       "mesh/layer_thickness",
       "each layer copy thinner than 0.8 of its target (0.3 of its node's mean boundary edge) "
       "moved back out, along its layer edge or the surface's inward normal, to the target or "
       "part of the way, the interior nodes behind it following where needed, where every hex "
       "at them stays valid and above the mesh's minimum scaled Jacobian",
       "the stages after the layer pull copies toward the surface: a sliver layer has "
       "tiny edges, which cost solvers accuracy and explicit ones their time step",
       {"boundary_layer"},
       {},
       "O(thin copies)"},
      {"quality",
       M::all,
       {"quality"},
       "quality/hex_quality",
       "every Verdict hex metric, the corner determinants and the Bernstein bound of det J; "
       "the figures the acceptance rule judges each variant by (quality/variant_score)",
       "one definition of validity and scaled Jacobian for decisions and reports",
       {},
       {"quality"},
       "O(H), parallel"},
      {"fallback",
       M::block,
       {},
       "mesh/mesh_block_structure",
       "if hexes are left invalid: the whole pipeline once more with the surface quads' worst "
       "angles opened; kept if the acceptance rule finds it better",
       "where projection leaves flat-angled quads, opening them first can mend the mesh",
       {"fallback", "optimize"},
       {"fallback"},
       "one more build, only where it runs"},
      {"interior fallback",
       M::block,
       {},
       "mesh/mesh_block_structure",
       "if hexes are invalid or the worst is below 0.1: the whole pipeline once more with the "
       "other interior; kept if the acceptance rule finds it better",
       "neither interior is best everywhere",
       {"fallback", "optimize", "interior"},
       {"interior_fallback"},
       "one more build, only where it runs"},
      {"restore validity",
       M::all,
       {"restore validity"},
       "mesh/restore_validity",
       "hexes still invalid: their surface nodes let off the surface as little as makes them "
       "valid (off by default)",
       "a valid mesh slightly off the surface can be solved; an invalid one cannot",
       {"restore_validity"},
       {"restore_validity"},
       "O(bad region)"},
      {"topology and fidelity",
       M::all,
       {"topology", "fidelity"},
       "mesh/mesh_fidelity, mesh/mesh_surface",
       "the boundary's Euler characteristic against the surface's, both distances; --method "
       "auto's requirements",
       "a mesh that lost a hole or a part must not pass as a success",
       {"method"},
       {"topology", "fidelity", "fit"},
       "O(n log T)"},
  };
  return rows;
}

void cell(std::string& out, std::string_view s) {
  for (char c : s) out += c == '|' ? '/' : c;
}

std::string joined(const std::vector<std::string_view>& v, std::string_view quote) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i)
    s += fmt::format("{}{}{}{}", i ? ", " : "", quote, v[i], quote);
  return s.empty() ? "-" : s;
}

}  // namespace

std::span<const PipelineStage> pipeline_stages() { return table(); }

const char* stage_method_name(StageMethod m) {
  switch (m) {
    case StageMethod::all:
      return "all";
    case StageMethod::block:
      return "block";
    case StageMethod::grid:
      return "grid";
  }
  return "?";
}

const PipelineStage* stage_of_phase(std::string_view phase) {
  for (const PipelineStage& s : table())
    if (std::find(s.phases.begin(), s.phases.end(), phase) != s.phases.end()) return &s;
  return nullptr;
}

std::string pipeline_stages_markdown() {
  std::string out =
      "| stage | method | code | what it does | why | options | report (--json) | cost |\n"
      "|---|---|---|---|---|---|---|---|\n";
  for (const PipelineStage& s : table()) {
    out += "| ";
    cell(out, s.name);
    out += " | ";
    out += stage_method_name(s.method);
    out += " | `";
    cell(out, s.code);
    out += "` | ";
    cell(out, s.what);
    out += " | ";
    cell(out, s.why);
    out += " | ";
    cell(out, joined(s.options, "`"));
    out += " | ";
    cell(out, joined(s.report, "`"));
    out += " | ";
    cell(out, s.cost);
    out += " |\n";
  }
  return out;
}

std::vector<StageTime> stage_times(const PhaseLog& log) {
  std::vector<StageTime> out;
  for (const PipelineStage& s : table()) {
    StageTime t{std::string(s.name), 0, 0};
    for (const PhaseTime& p : log.phases()) {
      if (std::find(s.phases.begin(), s.phases.end(), p.name) == s.phases.end()) continue;
      t.seconds += p.seconds;
      ++t.runs;
    }
    if (t.runs > 0) out.push_back(std::move(t));
  }
  for (const PhaseTime& p : log.phases()) {
    if (stage_of_phase(p.name) != nullptr) continue;
    auto it =
        std::find_if(out.begin(), out.end(), [&](const StageTime& t) { return t.name == p.name; });
    if (it == out.end()) {
      out.push_back({p.name, p.seconds, 1});
    } else {
      it->seconds += p.seconds;
      ++it->runs;
    }
  }
  return out;
}

}  // namespace femesh
