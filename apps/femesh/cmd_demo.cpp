// femesh demo [-o DIR] : the main job on the built-in sample phalanx.
#include <fmt/format.h>

#include <filesystem>
#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/write_surface_stl.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/surface/sample_phalanx.hpp"
#include "mesh_outputs.hpp"

namespace femesh::cli {
namespace {

struct DemoArgs {
  std::string dir = "femesh-demo";
  CommonFlags flags;
};

void run_demo(const DemoArgs& a) {
  namespace fs = std::filesystem;
  std::error_code ec;
  fs::create_directories(a.dir, ec);
  if (ec) throw InputError(a.dir, "cannot create the output directory: " + ec.message());
  const std::string stl = (fs::path(a.dir) / "sample_phalanx.stl").string();
  const std::vector<std::string> outputs = {(fs::path(a.dir) / "sample_phalanx.inp").string(),
                                            (fs::path(a.dir) / "sample_phalanx.vtu").string()};
  check_mesh_outputs(outputs);

  PhaseLog log = make_phase_log(a.flags);
  const TriangleSurface surface = log.run("make sample", [] { return make_sample_phalanx(); });
  write_surface_stl(stl, surface);
  MeshSurfaceOptions options;
  options.seeds.element_size = 1.0;  // mm
  const MeshSurfaceResult r = mesh_surface(surface, options, log);
  print_warnings(r.warnings);
  log.run("write", [&] {
    write_mesh_outputs(outputs, r.mesh, r.quality, {.heading = "femesh demo: sample phalanx"});
  });

  if (a.flags.json) {
    nlohmann::json j = result_json(r);
    j["command"] = "demo";
    j["outputs"] = {stl, outputs[0], outputs[1]};
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("femesh demo: a phalanx-like sample surface ({} triangles), meshed with one block\n",
             surface.num_triangles());
  fmt::print("{} nodes, {} hexes ({}x{}x{}) in {:.2f} s\n", r.mesh.num_nodes(), r.mesh.num_hexes(),
             r.divisions[0], r.divisions[1], r.divisions[2], log.total_seconds());
  fmt::print("{}", quality_table(r.summary));
  fmt::print(
      "results in {}:\n  {}  the input surface\n  {}  Abaqus / CalculiX mesh\n"
      "  {}  VTK mesh with quality per element (open in ParaView)\n",
      a.dir, stl, outputs[0], outputs[1]);
}

}  // namespace

void register_demo(CLI::App& app) {
  auto args = std::make_shared<DemoArgs>();
  CLI::App* cmd =
      app.add_subcommand("demo", "Mesh the built-in sample phalanx and write the results");
  cmd->add_option("-o,--output-dir", args->dir, "Directory for the results")->capture_default_str();
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_demo(*args); });
}

}  // namespace femesh::cli
