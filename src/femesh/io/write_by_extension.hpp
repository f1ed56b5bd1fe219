// The one place where an output file's extension chooses its writer.
//
// Formats: .inp (Abaqus / CalculiX), .vtu (VTK, quality per hex), .feb
// (FEBio), .msh (Gmsh), case-insensitive. A mesh of C3D8 hexes goes to .inp
// and .vtu as itself (io/write_inp.hpp, io/write_vtu.hpp); every other case
// (.feb, .msh, other element types) as a one-part model "part" with the
// whole-part sets of model/add_part.hpp. A model goes to each format's model
// writer. Every file is written atomically.
#pragma once

#include <filesystem>
#include <optional>
#include <span>
#include <string>

#include "femesh/core/hex_mesh.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/mesh/surface_constraint.hpp"
#include "femesh/model/fe_model.hpp"
#include "femesh/quality/hex_quality.hpp"

namespace femesh {

enum class OutputFormat { inp, vtu, feb, msh };

// "inp", "vtu", "feb", "msh".
const char* output_format_name(OutputFormat f);
// From a name ("inp"); none if unknown.
std::optional<OutputFormat> output_format_from_name(std::string_view name);
// From a path's extension; throws InputError naming the file and the valid
// extensions (of `valid`, all formats if empty) otherwise.
OutputFormat output_format_of_path(const std::filesystem::path& path,
                                   std::span<const OutputFormat> valid = {});
// ".inp, .vtu, .feb, .msh" (of `valid`, all if empty), for messages and --help.
std::string output_extensions(std::span<const OutputFormat> valid = {});

struct MeshWriteOptions {
  std::string heading;  // names the source in .inp headings
  ElementType element_type = ElementType::C3D8;
  // C3D20 / C3D20R: the surface the boundary mid-edge nodes go onto.
  const SurfaceConstraint* surface = nullptr;
};

// The one-part model of a mesh that every non-C3D8 or model-only output uses.
FeModel one_part_model(const HexMesh& mesh, const MeshWriteOptions& options);

// Writes a mesh (with its quality, for .vtu) to `path` by its extension.
// `model` caches the one-part model between calls for several outputs.
void write_mesh_by_extension(const std::filesystem::path& path, const HexMesh& mesh,
                             const HexQuality& quality, const MeshWriteOptions& options,
                             std::optional<FeModel>& model);

// Writes a whole model to `path` in format `f` (vtu: with the extra arrays of `vtu`).
void write_model_as(const std::filesystem::path& path, OutputFormat f, const FeModel& model,
                    const VtuWriteOptions& vtu = {});
// ... in the format of the path's extension.
void write_model_by_extension(const std::filesystem::path& path, const FeModel& model,
                              const VtuWriteOptions& vtu = {});

}  // namespace femesh
