// femesh quality MESH : Verdict quality and validity of a hex mesh file.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/quality/check_hex_topology.hpp"

namespace femesh::cli {
namespace {

struct QualityArgs {
  std::string mesh;
  CommonFlags flags;
};

void run_quality(const QualityArgs& a) {
  PhaseLog log = make_phase_log(a.flags);
  const HexMesh mesh = log.run("read mesh", [&] { return read_hex_mesh(a.mesh); });
  const HexQuality q =
      log.run("quality", [&] { return compute_hex_quality(mesh.nodes, mesh.hexes); });
  const QualitySummary s = summarize_quality(q);
  const HexTopologyReport t = log.run("topology", [&] { return check_hex_topology(mesh); });
  if (a.flags.json) {
    nlohmann::json j;
    j["command"] = "quality";
    j["file"] = a.mesh;
    j["mesh"] = {{"nodes", mesh.num_nodes()}, {"hexes", mesh.num_hexes()}};
    j["quality"] = to_json(s);
    j["topology"] = to_json(t);
    j["valid"] = s.num_nonpositive_jacobian == 0 && t.num_faces_shared_by_more_than_two == 0;
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  fmt::print("{}: {} nodes, {} hexes\n", a.mesh, mesh.num_nodes(), mesh.num_hexes());
  fmt::print("{}", quality_table(s));
  fmt::print("faces {}, boundary faces {}, shared by more than two hexes {}, boundary {}\n",
             t.num_faces, t.num_boundary_faces, t.num_faces_shared_by_more_than_two,
             t.boundary_closed() ? "closed" : "open");
}

}  // namespace

void register_quality(CLI::App& app) {
  auto args = std::make_shared<QualityArgs>();
  CLI::App* cmd =
      app.add_subcommand("quality", "Report Verdict quality and validity of a hex mesh");
  cmd->add_option("MESH", args->mesh, "Mesh file: .inp, .vtu, legacy .vtk (IA-FEMesh)")->required();
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_quality(*args); });
}

}  // namespace femesh::cli
