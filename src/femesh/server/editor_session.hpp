// The one project the editor's server edits: its file, its history, its builds.
//
// An EditorSession holds a project file (io/project_json.hpp) read from a
// path under a root folder, and applies to it what the page asks, through the
// same library functions the CLI uses:
//   apply(edit)  edit_from_json + History::apply on the part's history (an
//                edit sent with the same gesture id as the current step merges
//                into it: a drag undoes as one step);
//   undo, redo   History::undo / redo;
//   set_model    the model definition (sets, surfaces, materials, steps...)
//                replaced, after model_definition_from_json and
//                check_model_definition (not part of the undo history, which
//                holds block structures);
//   set_materials  a part's CT-material settings, proven on its mesh first;
//   load         another project under the root becomes the session's.
// Every change is saved at once (autosave: write_project, atomic), so a crash
// or a closed tab loses nothing; a change that fails (a bad edit, or the save
// itself) leaves memory and file as they were. Changes are applied one at a
// time (a mutex), and each increments revision().
//
// build() meshes a part (build_project on that part alone, as `femesh project
// build` does) and caches the result by what it depends on (the block
// structure without its vertex locks, which only refuse moves; the surface
// file, scale, meshing options, draft or not), so the
// mesh, quality and export requests after one build cost nothing, and undoing
// to an earlier structure finds its mesh again. The surface is read and
// indexed once per file (and re-read if the file changes). A draft build skips
// optimization and the boundary layer (MeshingOptions::optimize and
// boundary_layer false): quick feedback while the user drags; a draft request
// is answered by a full build when one of the same structure is cached.
// Builds run one at a time, outside the edit lock: edits keep being applied
// while a build runs, and each build meshes the
// structure current when it started.
//
// Paths a client gives (load, save, export) are relative to the root and
// resolved by resolve_under_root (server/safe_path.hpp): nothing outside the
// root is read or written on a client's behalf. The project's own surface path
// is the one in its file (chosen by whoever created it), not a client's.
//
// No HTTP here: server/api.hpp maps requests onto these functions.
// Errors: InputError, naming the edit field, item, part, path or file.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <memory>
#include <mutex>
#include <nlohmann/json.hpp>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

#include "femesh/blocks/check_block_structure.hpp"
#include "femesh/blocks/edits.hpp"
#include "femesh/image/ct_materials.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/export_project.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/server/mesh_buffers.hpp"

namespace femesh {

// What an edit, undo or redo did.
struct SessionChange {
  std::string action;  // the edit's type ("move_vertex"), "undo", "redo", "model", "load"
  std::string part;    // the part's name
  std::uint64_t revision = 0;
  bool merged = false;  // the edit joined the current gesture's step
  std::size_t cursor = 0, num_states = 1;
  bool can_undo = false, can_redo = false;
  BlockStructure blocks;                // the part's structure now
  std::vector<Diagnostic> diagnostics;  // check_block_structure of it
};

struct BuildRequest {
  std::string part;    // "" = the first part
  bool draft = false;  // skip optimization
};

// No cached build of the revision asked for (it was evicted, or never made).
class StaleBuild : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// A finished build of one part, shared (immutable) between requests.
struct SessionBuild {
  std::string part;
  bool draft = false;
  ProjectBuildResult result;  // mesh, quality, summary, warnings, reports
  BoundaryQuads boundary;     // the mesh's boundary faces
  std::vector<PhaseTime> phases;
  double seconds = 0.0;        // wall time of the build
  std::string mesh_buffer;     // encode_mesh_buffer of the mesh (mesh_buffers.hpp)
  std::uint64_t revision = 0;  // the session's revision when the build started
};

struct BuildOutcome {
  std::shared_ptr<const SessionBuild> build;
  bool cached = false;  // found in the cache, not meshed now
};

// What build() is doing now, for a progress indicator.
struct BuildStatus {
  bool running = false;
  std::string part;
  bool draft = false;
  std::vector<std::string> phases;  // the phases running, outermost first
  double elapsed = 0.0;             // seconds since the build started
  std::uint64_t revision = 0;       // the revision it meshes
};

// How an export got its mesh: the full build it needed was found (the mesh is
// current: nothing rebuilt) or made now, and how long that build took.
struct ExportBuild {
  bool needed = false;   // the format needs a mesh (the model decks, .vtu)
  bool cached = false;   // the full build was already there
  double seconds = 0.0;  // its build time (when made now: the wait it caused)
};

// A part's CT materials on a build's mesh (image/ct_materials.hpp).
struct SessionCt {
  CtMaterialSettings settings;  // as applied, the image path resolved
  CtMaterialsResult result;     // values per hex, the materials table
};

class EditorSession {
 public:
  // Reads the project at `project_path`, which must lie under `root`
  // (default: the project's folder).
  explicit EditorSession(const std::filesystem::path& project_path,
                         const std::filesystem::path& root = {});
  ~EditorSession();
  EditorSession(const EditorSession&) = delete;
  EditorSession& operator=(const EditorSession&) = delete;

  const std::filesystem::path& root() const { return root_; }
  std::filesystem::path project_path() const;
  ProjectFile project() const;  // a copy: a snapshot
  std::uint64_t revision() const;
  // Calls f(project, project_path, revision) under the lock (no copy); f must
  // not call back into the session.
  void inspect(const std::function<void(const ProjectFile&, const std::filesystem::path&,
                                        std::uint64_t)>& f) const;

  // Part names ("" = the first part) are resolved by every call; an unknown
  // name throws InputError("part", ...) listing the parts.
  SessionChange apply(const Edit& edit, const std::string& gesture = {},
                      const std::string& part = {});
  // The edit as JSON (docs/project_file.md); errors name "edit#/field".
  SessionChange apply(const nlohmann::json& edit, const std::string& gesture = {},
                      const std::string& part = {});
  SessionChange undo(const std::string& part = {});
  SessionChange redo(const std::string& part = {});
  SessionChange set_model(const nlohmann::json& model);
  // The part's CT materials (ProjectPart::materials, docs/materials.md)
  // replaced; null clears them. The image path is relative to the root, as
  // every path a client gives, and stored relative to the project file. The
  // settings are applied to the part's current mesh (its full build if cached,
  // else a draft) before anything changes: a bad setting, an unreadable image
  // or a mesh outside it throws, naming it, and leaves memory and file as they
  // were. Returns the change and the materials (null when cleared).
  std::pair<SessionChange, std::shared_ptr<const SessionCt>> set_materials(
      const nlohmann::json& materials, const std::string& part = {});
  // The part's "materials" object with its image path relative to the root
  // (null when it has none), and the part's name.
  std::pair<std::string, nlohmann::json> materials(const std::string& part = {}) const;
  // The CT materials of the build's part as its project now says, computed
  // once per (build, settings); null when the part has none.
  std::shared_ptr<const SessionCt> ct_materials(const std::shared_ptr<const SessionBuild>& build);
  // Opens the project at `relative` (under the root): it becomes the session's.
  SessionChange load(const std::string& relative);

  // Writes a copy of the project to `relative` (under the root; a name ending
  // in .femesh.json), its surface paths rewritten relative to the new file.
  // The session keeps editing (and autosaving) its own file. Returns the path.
  std::filesystem::path save_copy(const std::string& relative) const;

  BuildOutcome build(const BuildRequest& request = {});
  // The part's draft or full build made at `revision` (SessionBuild::revision:
  // the mesh buffer's X-Femesh-Revision), from the cache only: what the page asks for
  // the mesh it draws (its quality values), so that an edit made meanwhile
  // neither gives another mesh's values nor starts a build. Throws
  // StaleBuild when none is cached.
  BuildOutcome cached_build(const BuildRequest& request, std::uint64_t revision);
  BuildStatus build_status() const;

  // The part's surface as meshed (scaled); null if the part has none.
  std::shared_ptr<const ProjectSurface> surface(const std::string& part = {});

  // The project exported (export_project.hpp), from the full build of the
  // first part when the format is its mesh. `how`, when given, says whether
  // that took a build now or found the current one (the page says which).
  std::string export_bytes(ExportFormat format, ExportBuild* how = nullptr);
  std::filesystem::path export_to(const std::string& relative, ExportBuild* how = nullptr);

 private:
  struct Caches;

  Index part_index(const ProjectFile& p, const std::string& name) const;
  // The project and its path, copied under the lock.
  std::pair<ProjectFile, std::filesystem::path> snapshot() const;
  SessionChange change_of(const std::string& action, Index part, bool merged) const;
  // Runs `change` on the project under the lock, saves, and rolls back on failure.
  template <class F>
  SessionChange change_part(const std::string& part, F&& change);
  // The CT materials of `build` under `settings`, cached (build_mutex_ held).
  std::shared_ptr<const SessionCt> ct_of(const std::shared_ptr<const SessionBuild>& build,
                                         CtMaterialSettings settings);
  // The surface of a one-part project, from the cache or loaded (build_mutex_ held).
  std::shared_ptr<const ProjectSurface> surface_of(const ProjectFile& one,
                                                   const std::filesystem::path& project_path,
                                                   PhaseLog& log);

  std::filesystem::path root_;
  mutable std::mutex mutex_;  // guards the three below
  std::filesystem::path project_path_;
  ProjectFile project_;
  std::uint64_t revision_ = 0;

  std::mutex build_mutex_;  // one build at a time; guards caches_
  std::unique_ptr<Caches> caches_;

  mutable std::mutex status_mutex_;  // guards the two below
  BuildStatus status_;
  std::chrono::steady_clock::time_point status_start_;
};

}  // namespace femesh
