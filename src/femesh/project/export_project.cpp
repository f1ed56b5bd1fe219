// See export_project.hpp.
#include "femesh/project/export_project.hpp"

#include <stdlib.h>

#include <algorithm>
#include <fstream>
#include <iterator>
#include <sstream>

#include "femesh/core/error.hpp"
#include "femesh/io/write_feb.hpp"
#include "femesh/io/write_inp.hpp"
#include "femesh/io/write_inp_model.hpp"
#include "femesh/io/write_model_vtu.hpp"
#include "femesh/io/write_msh.hpp"
#include "femesh/io/write_vtu.hpp"
#include "femesh/project/build_project_model.hpp"
#include "femesh/project/ct_cell_arrays.hpp"

namespace femesh {

namespace fs = std::filesystem;

ExportFormat export_format_from_name(const std::string& name, const std::string& where) {
  const std::optional<OutputFormat> f = output_format_from_name(name);
  if (!f) throw InputError(where, "unknown format \"" + name + "\"; valid: inp, vtu, feb, msh");
  return *f;
}

ExportFormat export_format_of_path(const fs::path& path) { return output_format_of_path(path); }

std::string export_format_name(ExportFormat f) { return output_format_name(f); }

std::string export_content_type(ExportFormat f) {
  return f == ExportFormat::vtu || f == ExportFormat::feb ? "application/xml"
                                                          : "text/plain; charset=utf-8";
}

bool export_needs_model(const ProjectFile& p, ExportFormat f) {
  if (f == ExportFormat::feb || f == ExportFormat::msh || p.num_parts() > 1 || !p.model.empty())
    return true;
  return !p.part(0).materials.is_null();  // CT materials: sections per bin, cell arrays
}

void write_project_export(const fs::path& out, ExportFormat f, const ProjectFile& p,
                          const fs::path& project_path,
                          const std::function<const MeshingResult&()>& mesh_build) {
  if (!export_needs_model(p, f)) {
    const MeshingResult& r = mesh_build();
    if (f == ExportFormat::inp) {
      write_inp(out, r.mesh, {.heading = "femesh project build of " + project_path.string()});
    } else {
      write_vtu(out, r.mesh, &r.quality);
    }
    return;
  }
  PhaseLog log;
  const bool for_solving = f == ExportFormat::inp || f == ExportFormat::feb;
  const ProjectModelBuild b =
      build_project_model(p, project_path, log, {.parts = {}, .for_solving = for_solving});
  write_model_as(out, f, b.model, ct_cell_arrays(b).options());
}

namespace {

// A private temporary folder, removed with everything in it.
class TemporaryFolder {
 public:
  TemporaryFolder() {
    std::string pattern = (fs::temp_directory_path() / "femesh-export-XXXXXX").string();
    if (::mkdtemp(pattern.data()) == nullptr) {
      throw InputError("export",
                       "cannot create a temporary folder in " + fs::temp_directory_path().string());
    }
    path_ = pattern;
  }
  ~TemporaryFolder() {
    std::error_code ec;
    fs::remove_all(path_, ec);
  }
  TemporaryFolder(const TemporaryFolder&) = delete;
  TemporaryFolder& operator=(const TemporaryFolder&) = delete;
  const fs::path& path() const { return path_; }

 private:
  fs::path path_;
};

}  // namespace

std::string project_export_bytes(ExportFormat f, const ProjectFile& p, const fs::path& project_path,
                                 const std::function<const MeshingResult&()>& mesh_build) {
  const TemporaryFolder dir;
  const fs::path out =
      dir.path() / (project_path.stem().stem().string() + "." + export_format_name(f));
  write_project_export(out, f, p, project_path, mesh_build);
  std::ifstream in(out, std::ios::binary);
  if (!in) throw InputError("export", "cannot read back the written file");
  std::ostringstream bytes;
  bytes << in.rdbuf();
  return std::move(bytes).str();
}

}  // namespace femesh
