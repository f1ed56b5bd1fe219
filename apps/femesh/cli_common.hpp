// What the CLI's commands share: progress, warnings, JSON output, formatting.
// The CLI only parses, calls the library and prints.
#pragma once

#include <CLI/CLI.hpp>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "femesh/blocks/fit_block.hpp"
#include "femesh/core/phase_log.hpp"
#include "femesh/mesh/mesh_block_structure.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/clean_surface.hpp"

namespace femesh::cli {

// Flags every command has.
struct CommonFlags {
  bool json = false;   // machine-readable summary on stdout
  bool quiet = false;  // no progress on stderr
};
void add_common_flags(CLI::App& app, CommonFlags& flags);

// A PhaseLog that prints progress on stderr when it is a terminal and not quiet.
PhaseLog make_phase_log(const CommonFlags& flags);

// Warnings always go to stderr (also with --quiet and --json): they name defects.
void print_warnings(const std::vector<std::string>& warnings);

nlohmann::json phases_json(const PhaseLog& log);
// The time of each stage of the pipeline table (mesh/pipeline_stages.hpp), in
// its order, then the phases no stage claims: as --json `stages`, and as the
// summary's "time by stage" line.
nlohmann::json stages_json(const PhaseLog& log);
std::string stages_line(const PhaseLog& log);

nlohmann::json clean_json(const SurfaceCleanReport& c);

// Quality summary as a human table: per metric min / mean / max, Verdict's
// acceptable range and the count outside it; then the validity counts.
std::string quality_table(const QualitySummary& s);

// "optimized: invalid 3 -> 0, min scaled Jacobian -0.02 -> 0.31 (0.8 s)\n", or
// "" if optimization did not run.
std::string optimize_line(const OptimizeSummary& o);
// "boundary layer: N hexes, M nodes added" and the optimization after it; "" if none.
std::string boundary_layer_line(const BoundaryLayerReport& r);
// "N invalid: meshed again ..." if MeshingOptions::fallback_surface_quads ran, else "".
std::string fallback_line(const FallbackReport& f);
// "meshed again with the harmonic interior: ..." if MeshingOptions::fallback_interior ran, else "".
std::string interior_fallback_line(const InteriorFallbackReport& f);

}  // namespace femesh::cli
