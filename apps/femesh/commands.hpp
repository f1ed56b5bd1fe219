// The CLI's commands; each registers a subcommand whose callback does the work.
#pragma once

#include <CLI/CLI.hpp>
#include <stdexcept>
#include <string>

namespace femesh::cli {

// Exit statuses (docs/cli.md): 0 success, 1 bad input (one line on stderr),
// 3 internal error, kExitUnacceptableMesh when the mesh was written but has
// invalid elements or lost the surface's topology (without --allow-invalid);
// CLI11's own (105-113) for usage errors.
inline constexpr int kExitUnacceptableMesh = 4;

// Thrown once the outputs are written and reported, for main() to exit with
// kExitUnacceptableMesh; what(): the one-line reason.
struct UnacceptableMesh : std::runtime_error {
  using std::runtime_error::runtime_error;
};

void register_mesh(CLI::App& app);       // femesh mesh SURFACE -o OUT...
void register_info(CLI::App& app);       // femesh info SURFACE
void register_quality(CLI::App& app);    // femesh quality MESH
void register_demo(CLI::App& app);       // femesh demo [-o DIR]
void register_project(CLI::App& app);    // femesh project new|edit|show|build
void register_materials(CLI::App& app);  // femesh materials MESH --image CT -o OUT...
void register_serve(CLI::App& app);      // femesh serve [PROJECT | SURFACE]
void register_options(CLI::App& app);    // femesh options [--json | --markdown]
void register_stages(CLI::App& app);     // femesh stages [--json | --markdown]
void register_batch(CLI::App& app);      // femesh batch MANIFEST.csv -o OUT

// Thrown by a command whose work is done but whose exit status is not 0 (a
// batch with failed subjects): main returns `code` without another message.
struct ExitStatus {
  int code = 1;
};

}  // namespace femesh::cli
