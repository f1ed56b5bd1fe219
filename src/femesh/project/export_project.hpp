// A project written as a mesh or solver file, as `femesh project build -o`
// writes it: for GET / POST /api/export.
//
// Formats: "inp" (Abaqus / CalculiX), "vtu" (VTK, with quality per hex),
// "feb" (FEBio), "msh" (Gmsh). A one-part project without a model definition
// exported as .inp or .vtu is its mesh (io/write_inp.hpp, io/write_vtu.hpp),
// written from a build the caller already has; otherwise (several parts, a
// model definition, .feb or .msh) every part is meshed and the whole model
// written (model/build_project_model.hpp, the io/write_*_model writers).
// Every file is written atomically (a failure leaves no partial file).
#pragma once

#include <filesystem>
#include <functional>
#include <string>

#include "femesh/io/write_by_extension.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/project_json.hpp"

namespace femesh {

// The formats of io/write_by_extension.hpp, the one place that knows them.
using ExportFormat = OutputFormat;

// "inp", "vtu", "feb", "msh"; throws InputError(where, "unknown format ...; valid: ...").
ExportFormat export_format_from_name(const std::string& name, const std::string& where = "format");
// From a file name's extension (".inp" ...), case-insensitive.
ExportFormat export_format_of_path(const std::filesystem::path& path);
std::string export_format_name(ExportFormat f);
// The MIME type of a download of that format.
std::string export_content_type(ExportFormat f);

// True if the file is the whole model (build_project_model), false if it is
// the first part's mesh.
bool export_needs_model(const ProjectFile& p, ExportFormat f);

// Writes `out`. mesh_build is called (once) for the first part's mesh when
// !export_needs_model; it should return the full (not draft) build.
void write_project_export(const std::filesystem::path& out, ExportFormat f, const ProjectFile& p,
                          const std::filesystem::path& project_path,
                          const std::function<const MeshingResult&()>& mesh_build);

// The same file's bytes (written to a private temporary folder, read, removed).
std::string project_export_bytes(ExportFormat f, const ProjectFile& p,
                                 const std::filesystem::path& project_path,
                                 const std::function<const MeshingResult&()>& mesh_build);

}  // namespace femesh
