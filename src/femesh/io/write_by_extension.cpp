// See write_by_extension.hpp.
#include "femesh/io/write_by_extension.hpp"

#include <algorithm>
#include <array>

#include "femesh/core/error.hpp"
#include "femesh/io/write_feb.hpp"
#include "femesh/io/write_inp.hpp"
#include "femesh/io/write_inp_model.hpp"
#include "femesh/io/write_model_vtu.hpp"
#include "femesh/io/write_msh.hpp"
#include "femesh/model/add_part.hpp"

namespace femesh {
namespace {

constexpr std::array kAll = {OutputFormat::inp, OutputFormat::vtu, OutputFormat::feb,
                             OutputFormat::msh};

std::span<const OutputFormat> or_all(std::span<const OutputFormat> valid) {
  return valid.empty() ? std::span<const OutputFormat>(kAll) : valid;
}

}  // namespace

const char* output_format_name(OutputFormat f) {
  switch (f) {
    case OutputFormat::inp:
      return "inp";
    case OutputFormat::vtu:
      return "vtu";
    case OutputFormat::feb:
      return "feb";
    case OutputFormat::msh:
      return "msh";
  }
  return "inp";
}

std::optional<OutputFormat> output_format_from_name(std::string_view name) {
  for (OutputFormat f : kAll) {
    if (name == output_format_name(f)) return f;
  }
  return std::nullopt;
}

std::string output_extensions(std::span<const OutputFormat> valid) {
  std::string s;
  for (OutputFormat f : or_all(valid))
    s += (s.empty() ? "." : ", .") + std::string(output_format_name(f));
  return s;
}

OutputFormat output_format_of_path(const std::filesystem::path& path,
                                   std::span<const OutputFormat> valid) {
  std::string ext = path.extension().string();
  std::ranges::transform(ext, ext.begin(),
                         [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  const std::optional<OutputFormat> f =
      ext.size() > 1 ? output_format_from_name(std::string_view(ext).substr(1)) : std::nullopt;
  if (!f || std::ranges::find(or_all(valid), *f) == or_all(valid).end()) {
    throw InputError(path.string(), (ext.empty() ? std::string("has no extension")
                                                 : "unknown output extension '" + ext + "'") +
                                        " (choose from " + output_extensions(valid) + ")");
  }
  return *f;
}

FeModel one_part_model(const HexMesh& mesh, const MeshWriteOptions& options) {
  FeModel model;
  model.heading = options.heading;
  add_part(model, mesh,
           {.name = "part", .element_type = options.element_type, .surface = options.surface});
  return model;
}

void write_mesh_by_extension(const std::filesystem::path& path, const HexMesh& mesh,
                             const HexQuality& quality, const MeshWriteOptions& options,
                             std::optional<FeModel>& model) {
  const OutputFormat f = output_format_of_path(path);
  const bool linear = options.element_type == ElementType::C3D8;
  if (f == OutputFormat::inp && linear) {
    write_inp(path, mesh, InpWriteOptions{.heading = options.heading});
  } else if (f == OutputFormat::vtu && linear) {
    write_vtu(path, mesh, &quality);
  } else {
    if (!model) model = one_part_model(mesh, options);
    write_model_by_extension(path, *model);
  }
}

void write_model_by_extension(const std::filesystem::path& path, const FeModel& model,
                              const VtuWriteOptions& vtu) {
  write_model_as(path, output_format_of_path(path), model, vtu);
}

void write_model_as(const std::filesystem::path& path, OutputFormat f, const FeModel& model,
                    const VtuWriteOptions& vtu) {
  switch (f) {
    case OutputFormat::inp:
      write_inp_model(path, model);
      break;
    case OutputFormat::vtu:
      write_model_vtu(path, model, vtu);
      break;
    case OutputFormat::feb:
      write_feb(path, model);
      break;
    case OutputFormat::msh:
      write_msh(path, model);
      break;
  }
}

}  // namespace femesh
