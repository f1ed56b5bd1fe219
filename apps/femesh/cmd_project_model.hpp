// femesh project part|nset|elset|surface|material|section|bc|load|pressure|step,
// and the model side of project build: the FE model definition of a project
// (docs/model.md), edited verb by verb over the library's model/ functions.
#pragma once

#include <CLI/CLI.hpp>
#include <string>
#include <vector>

#include "cli_common.hpp"

namespace femesh::cli {

// Registers the model verbs under `project`.
void register_project_model(CLI::App& project);

// True when `project build` must write a model (several parts, a model
// definition, CT materials, or an output only a model has: .feb, .msh).
bool build_as_model(const std::string& project, const std::vector<std::string>& outputs);

// project build of a model: every part meshed, the definition evaluated, CT
// materials applied, each output written by extension (.inp CalculiX/Abaqus
// deck, .feb FEBio, .msh Gmsh; .vtu the model's mesh with its sets,
// io/write_model_vtu.hpp, and the CT values hu, density, modulus, num_voxels
// of parts with CT materials).
void run_model_build(const std::string& project, const std::vector<std::string>& outputs,
                     const CommonFlags& flags);

}  // namespace femesh::cli
