#include "output_checks.hpp"

#include <filesystem>

#include "femesh/core/error.hpp"
#include "femesh/project/project_json.hpp"

namespace femesh::cli {
namespace fs = std::filesystem;

std::vector<NamedFile> named_files(const std::vector<std::string>& paths, const std::string& role) {
  std::vector<NamedFile> files;
  for (const std::string& p : paths) files.push_back({p, role});
  return files;
}

std::vector<NamedFile> project_inputs(const std::string& project) {
  std::vector<NamedFile> files = {{project, "the project"}};
  ProjectFile p;
  try {
    p = read_project(project);
  } catch (const InputError&) {
    return files;
  }
  auto resolved = [&](const fs::path& f) {
    return f.is_absolute() ? f : fs::path(project).parent_path() / f;
  };
  for (Index i = 0; i < p.num_parts(); ++i) {
    const ProjectPart& part = p.part(i);
    if (part.surface)
      files.push_back({resolved(*part.surface), "the surface of part " + part.name});
    if (part.materials.is_object() && part.materials.contains("image") &&
        part.materials["image"].is_string()) {
      files.push_back({resolved(part.materials["image"].get<std::string>()),
                       "the CT image of part " + part.name});
    }
  }
  return files;
}

void check_outputs_apart(const std::vector<NamedFile>& inputs,
                         const std::vector<NamedFile>& outputs) {
  check_distinct_files(inputs, outputs);
}

}  // namespace femesh::cli
