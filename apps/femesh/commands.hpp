// The CLI's commands; each registers a subcommand whose callback does the work.
#pragma once

#include <CLI/CLI.hpp>

namespace femesh::cli {

void register_mesh(CLI::App& app);       // femesh mesh SURFACE -o OUT...
void register_info(CLI::App& app);       // femesh info SURFACE
void register_quality(CLI::App& app);    // femesh quality MESH
void register_demo(CLI::App& app);       // femesh demo [-o DIR]
void register_project(CLI::App& app);    // femesh project new|edit|show|build
void register_materials(CLI::App& app);  // femesh materials MESH --image CT -o OUT...
void register_serve(CLI::App& app);    // femesh serve [PROJECT | SURFACE]
void register_options(CLI::App& app);  // femesh options [--json | --markdown]

}  // namespace femesh::cli
