// femesh info SURFACE : what a surface is and whether it can be meshed.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/read_surface.hpp"

namespace femesh::cli {
namespace {

struct InfoArgs {
  std::string surface;
  double scale = 1.0;
  CommonFlags flags;
};

std::string yes_no(bool b) { return b ? "yes" : "no"; }

void run_info(const InfoArgs& a) {
  PhaseLog log = make_phase_log(a.flags);
  const LoadedSurface loaded =
      log.run("read surface", [&] { return read_surface(a.surface, {.scale = a.scale}); });
  const SurfaceDiagnosis d = log.run("diagnose", [&] { return diagnose_surface(loaded.surface); });
  if (a.flags.json) {
    nlohmann::json j = to_json(d);
    j["command"] = "info";
    j["file"] = a.surface;
    j["scale"] = a.scale;
    j["clean"] = clean_json(loaded.clean);
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  const auto& c = loaded.clean;
  fmt::print("surface      {}\n", a.surface);
  fmt::print("triangles    {}\npoints       {}\n", d.num_triangles, d.num_points);
  fmt::print("cleaned      {} points welded, {} degenerate triangles dropped, {} polygons split\n",
             c.num_welded_points, c.num_dropped_triangles, c.num_split_polygons);
  fmt::print("closed       {} ({} boundary edges in {} loops)\n", yes_no(d.closed()),
             d.num_boundary_edges, d.num_boundary_loops);
  fmt::print("manifold     {} ({} non-manifold edges)\n", yes_no(d.manifold()),
             d.num_nonmanifold_edges);
  fmt::print("oriented     {} ({} inconsistent edges)\n", yes_no(d.orientation_consistent),
             d.num_inconsistent_edges);
  fmt::print("components   {}\n", d.num_components);
  fmt::print("area         {:.6g}\n", d.area);
  fmt::print("volume       {:.6g}{}\n", d.enclosed_volume,
             d.closed() ? "" : " (surface is open: approximate)");
  fmt::print("bounds       [{:.6g}, {:.6g}, {:.6g}] .. [{:.6g}, {:.6g}, {:.6g}]\n", d.bounds.min[0],
             d.bounds.min[1], d.bounds.min[2], d.bounds.max[0], d.bounds.max[1], d.bounds.max[2]);
  fmt::print("size         {:.6g} x {:.6g} x {:.6g}\n", d.bounds.size()[0], d.bounds.size()[1],
             d.bounds.size()[2]);
  fmt::print("units        {} ({})\n", d.units_guess, d.units_reason);
  const auto defects = d.defects();
  if (defects.empty()) {
    fmt::print("defects      none: ready to mesh\n");
  } else {
    for (const std::string& s : defects) fmt::print("defect       {}\n", s);
  }
}

}  // namespace

void register_info(CLI::App& app) {
  auto args = std::make_shared<InfoArgs>();
  CLI::App* cmd =
      app.add_subcommand("info", "Describe a triangle surface: size, closedness, defects");
  cmd->add_option("SURFACE", args->surface, "Surface file: .stl .obj .ply .vtk .vtp")->required();
  cmd->add_option("--scale", args->scale, "Multiply coordinates by S (1000: metres to mm)");
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_info(*args); });
}

}  // namespace femesh::cli
