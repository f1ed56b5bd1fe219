// femesh quality MESH [--report report.html] : Verdict quality and validity of a hex mesh file.
#include <fmt/format.h>

#include <iostream>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/quality/check_hex_topology.hpp"
#include "femesh/quality/quality_format.hpp"
#include "femesh/quality/quality_report.hpp"
#include "femesh/quality/quality_report_html.hpp"
#include "output_checks.hpp"

namespace femesh::cli {
namespace {

struct QualityArgs {
  std::string mesh;
  std::string report;  // HTML page to write, or empty
  CommonFlags flags;
};

void print_text(const QualityReport& r) {
  fmt::print("{}: {} nodes, {} hexes\n", r.file, r.num_nodes, r.num_hexes);
  fmt::print("{}", quality_table(r.summary));
  const HexTopologyReport& t = r.topology;
  fmt::print("faces {}, boundary faces {}, shared by more than two hexes {}, boundary {}\n",
             t.num_faces, t.num_boundary_faces, t.num_faces_shared_by_more_than_two,
             t.boundary_closed() ? "closed" : "open");
  if (!r.worst.empty()) {
    const WorstElement& w = r.worst.front();
    fmt::print("worst element {}{} at ({}, {}, {}): scaled Jacobian {}, {}\n", w.element_id,
               w.block ? fmt::format(" (block {})", *w.block) : "",
               format_quality_number(w.centroid[0]), format_quality_number(w.centroid[1]),
               format_quality_number(w.centroid[2]), format_quality_number(w.scaled_jacobian),
               w.valid ? "valid" : "not proven valid");
  }
  fmt::print("{}\n", r.valid ? "valid" : "INVALID");
}

void run_quality(const QualityArgs& a) {
  // A bad --report path fails before the work, not after it.
  check_outputs_apart({{a.mesh, "the mesh"}}, {{a.report, "--report"}});
  if (!a.report.empty()) check_writable(a.report);
  PhaseLog log = make_phase_log(a.flags);
  const HexMeshReadResult read =
      log.run("read mesh", [&] { return read_hex_mesh_with_report(a.mesh); });
  const HexMesh& mesh = read.mesh;
  const HexQuality q =
      log.run("quality", [&] { return compute_hex_quality(mesh.nodes, mesh.hexes); });
  const HexTopologyReport t = log.run("topology", [&] { return check_hex_topology(mesh); });
  QualityReport r = log.run("report", [&] {
    return make_quality_report(a.mesh, mesh, q, t,
                               {.histograms = a.flags.json || !a.report.empty()});
  });
  r.num_skipped_cells = read.num_skipped_cells;
  if (!a.report.empty()) {
    log.run("write report", [&] { write_quality_report_html(a.report, r); });
  }
  if (a.flags.json) {
    nlohmann::json j = to_json(r);
    j["command"] = "quality";
    if (!a.report.empty()) j["report"] = a.report;
    j["phases"] = phases_json(log);
    std::cout << j.dump(2) << "\n";
    return;
  }
  print_text(r);
  if (!a.report.empty()) fmt::print("report: {}\n", a.report);
}

}  // namespace

void register_quality(CLI::App& app) {
  auto args = std::make_shared<QualityArgs>();
  CLI::App* cmd =
      app.add_subcommand("quality", "Report Verdict quality and validity of a hex mesh");
  cmd->add_option("MESH", args->mesh, "Mesh file: .inp, .vtu, legacy .vtk (IA-FEMesh)")->required();
  cmd->add_option("--report", args->report,
                  "Write a self-contained HTML report (summary, histograms, worst elements)");
  add_common_flags(*cmd, args->flags);
  cmd->callback([args] { run_quality(*args); });
}

}  // namespace femesh::cli
