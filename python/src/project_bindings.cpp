// femesh.Project: a project file (NAME.femesh.json) held in memory, edited
// with undo / redo, built and saved, as `femesh project new|edit|show|build`.
#include <pybind11/stl.h>

#include <filesystem>
#include <optional>

#include "bindings.hpp"
#include "call_context.hpp"
#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/error.hpp"
#include "femesh/model/model_json.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/export_project.hpp"
#include "femesh/project/meshing_keywords.hpp"
#include "femesh/project/project_description.hpp"
#include "femesh/project/project_json.hpp"
#include "json_bridge.hpp"

namespace femesh::python {

namespace {

namespace fs = std::filesystem;

struct ProjectData {
  ProjectFile file;
  std::string path;  // where it is read from and saved to; relative surfaces are relative to it
};
using ProjectPtr = std::shared_ptr<ProjectData>;

ProjectPart& part_of(ProjectData& p, const std::optional<std::string>& part) {
  if (!part) return p.file;
  const Index i = p.file.find_part(*part);
  if (i < 0) {
    std::string names;
    for (const std::string& n : p.file.part_names()) names += (names.empty() ? "" : ", ") + n;
    throw InputError("part", "no part \"" + *part + "\" in the project; parts: " + names);
  }
  return p.file.part(i);
}

// As `femesh project new SURFACE -o PATH [options]`: block rows of the options
// table shape the new block, meshing rows are stored in the project's
// "meshing"; the O-grid rows are refused (a project makes one with the
// "ogrid" edit).
ProjectPtr new_project(const py::object& surface, const py::object& path, double scale,
                       const py::dict& options) {
  auto p = std::make_shared<ProjectData>();
  const std::string surface_path = path_string(surface);
  if (!path.is_none()) p->path = path_string(path);
  const nlohmann::json values = to_json_value(options, "options");
  nlohmann::json meshing = nlohmann::json::object();
  for (const auto& [key, v] : values.items()) {
    if (key.rfind("ogrid", 0) == 0) {
      throw InputError(key, "a project makes its O-grid by an edit: edit(\"ogrid\", ...)");
    }
    const MeshingOption* row = find_meshing_option(key);
    if (row != nullptr && row->scope == OptionScope::meshing) meshing[key] = v;
  }
  MeshSurfaceOptions o;
  apply_meshing_keywords(values, o);
  {
    py::gil_scoped_release release;
    p->file = new_project_from_surface(surface_path, scale, o.block, o.seeds);
  }
  if (!meshing.empty()) p->file.meshing = meshing;
  p->file.name = part_name_for_surface(surface_path);
  // As `project new -o PATH` stores it: relative to the project file; absolute
  // while the project has no file yet.
  p->file.surface = p->path.empty() ? fs::absolute(surface_path).lexically_normal().string()
                                    : path_for_project(surface_path, p->path);
  return p;
}

ProjectPtr load_project(const py::object& path) {
  auto p = std::make_shared<ProjectData>();
  p->path = path_string(path);
  p->file = read_project(p->path);
  return p;
}

const std::string& project_path(const ProjectData& p, const char* action) {
  if (p.path.empty()) {
    throw InputError(action, "the project has no file yet: save(path) it first");
  }
  return p.path;
}

void save_project(ProjectData& p, const py::object& path) {
  if (!path.is_none()) {
    const std::string to = path_string(path);
    // Relative surface paths follow the file to its new place.
    for (Index i = 0; i < p.file.num_parts(); ++i) {
      ProjectPart& part = p.file.part(i);
      if (!part.surface || fs::path(*part.surface).is_absolute() || p.path.empty()) continue;
      part.surface = path_for_project(fs::path(p.path).parent_path() / *part.surface, to);
    }
    p.path = to;
  }
  write_project(project_path(p, "save"), p.file);
}

std::shared_ptr<MeshData> build(const ProjectData& p, py::object progress, py::object threads) {
  const std::string& path = project_path(p, "build");
  CallContext call(std::move(progress), std::move(threads));
  ProjectBuildResult r = call.run([&] { return build_project(p.file, path, call.log()); });
  nlohmann::json report = nlohmann::json::object();
  report["command"] = "project build";
  report["project"] = path;
  if (r.diagnosis) report["surface"] = to_json(*r.diagnosis);
  report["blocks"] = p.file.blocks().num_blocks();
  return make_mesh_data(std::move(r.mesh), std::move(r.quality), r.summary, std::move(r.warnings),
                        std::move(report), "femesh project build of " + path, nullptr);
}

void export_project(const ProjectData& p, const py::object& out, py::object progress,
                    py::object threads) {
  const std::string& path = project_path(p, "write");
  const std::string file = path_string(out);
  const ExportFormat format = export_format_of_path(file);
  CallContext call(std::move(progress), std::move(threads));
  call.run([&] {
    std::optional<ProjectBuildResult> built;
    write_project_export(file, format, p.file, path, [&]() -> const MeshingResult& {
      if (!built) built = build_project(p.file, path, call.log());
      return *built;
    });
    return true;
  });
}

}  // namespace

void bind_project(py::module_& m) {
  py::class_<ProjectData, ProjectPtr>(m, "Project")
      .def_static("_new", &new_project, py::arg("surface"), py::arg("path"), py::arg("scale"),
                  py::arg("options"))
      .def_static("load", &load_project, py::arg("path"))
      .def_property_readonly("path",
                             [](const ProjectData& p) -> py::object {
                               if (p.path.empty()) return py::none();
                               return py::str(p.path);
                             })
      .def_property_readonly("parts", [](const ProjectData& p) { return p.file.part_names(); })
      .def(
          "_edit",
          [](ProjectData& p, const py::dict& edit, const std::string& gesture,
             const std::optional<std::string>& part) {
            const Edit e = edit_from_json(to_json_value(edit, "edit"), "edit");
            part_of(p, part).history.apply(e, gesture);
          },
          py::arg("edit"), py::arg("gesture"), py::arg("part"))
      .def(
          "undo",
          [](ProjectData& p, const std::optional<std::string>& part) {
            part_of(p, part).history.undo();
          },
          py::arg("part") = py::none())
      .def(
          "redo",
          [](ProjectData& p, const std::optional<std::string>& part) {
            part_of(p, part).history.redo();
          },
          py::arg("part") = py::none())
      .def(
          "history",
          [](ProjectData& p, const std::optional<std::string>& part) {
            return to_python(to_json(part_of(p, part).history));
          },
          py::arg("part") = py::none())
      .def("describe", [](const ProjectData& p) { return to_python(describe_project(p.file)); })
      .def("to_json", [](const ProjectData& p) { return to_python(to_json(p.file)); })
      .def_property(
          "meshing", [](const ProjectData& p) { return to_python(p.file.meshing); },
          [](ProjectData& p, const py::dict& meshing) {
            nlohmann::json j = to_json_value(meshing, "meshing");
            (void)project_meshing_options(j, "meshing");  // refused here, not at the build
            p.file.meshing = std::move(j);
          })
      .def_property(
          "model", [](const ProjectData& p) { return to_python(to_json(p.file.model)); },
          [](ProjectData& p, const py::dict& model) {
            p.file.model = model_definition_from_json(to_json_value(model, "model"), "model");
          })
      .def("save", &save_project, py::arg("path") = py::none())
      .def("build", &build, py::arg("progress") = py::none(), py::arg("threads") = py::none())
      .def("write", &export_project, py::arg("path"), py::arg("progress") = py::none(),
           py::arg("threads") = py::none());
}

}  // namespace femesh::python
