// See editor_session.hpp.
#include "femesh/server/editor_session.hpp"

#include <fmt/format.h>
#include <fmt/ranges.h>

#include <chrono>

#include "femesh/blocks/blocks_json.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/model/check_model_definition.hpp"
#include "femesh/model/model_json.hpp"
#include "femesh/project/meshing_option_table.hpp"
#include "femesh/server/safe_path.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

// Builds and surfaces kept: a few structures back (undo finds its mesh again)
// and a draft and a full build of each; a 10^5-hex build holds about 25 MB.
constexpr std::size_t kMaxCachedBuilds = 6;
constexpr std::size_t kMaxCachedSurfaces = 4;
constexpr std::size_t kMaxCachedCt = 4;

// What a build of a part depends on.
struct BuildKey {
  std::optional<fs::path> surface;  // resolved
  double scale = 1.0;
  nlohmann::json meshing;
  BlockStructure blocks;
  bool draft = false;
  bool operator==(const BuildKey&) const = default;
};

// The structure as far as the mesh depends on it: a vertex lock only refuses
// moves, so locking or unlocking finds the mesh already built.
BlockStructure without_locks(BlockStructure s) {
  for (const VertexId v : s.vertex_ids()) s.vertex(v).locked = false;
  return s;
}

// What a loaded surface depends on: the file (as it is now) and the scale.
struct SurfaceKey {
  fs::path path;
  double scale = 1.0;
  fs::file_time_type modified;
  std::uintmax_t size = 0;
  bool operator==(const SurfaceKey&) const = default;
};

// Most recent first, at most `capacity` entries.
template <class Key, class Value>
class RecentCache {
 public:
  explicit RecentCache(std::size_t capacity) : capacity_(capacity) {}

  std::shared_ptr<const Value> find(const Key& key) {
    for (auto it = entries_.begin(); it != entries_.end(); ++it) {
      if (it->first == key) {
        std::rotate(entries_.begin(), it, it + 1);
        return entries_.front().second;
      }
    }
    return nullptr;
  }
  template <class Pred>
  std::shared_ptr<const Value> find_if(Pred pred) const {
    for (const auto& e : entries_)
      if (pred(*e.second)) return e.second;
    return nullptr;
  }
  void insert(Key key, std::shared_ptr<const Value> value) {
    entries_.insert(entries_.begin(), {std::move(key), std::move(value)});
    if (entries_.size() > capacity_) entries_.resize(capacity_);
  }

 private:
  std::size_t capacity_;
  std::vector<std::pair<Key, std::shared_ptr<const Value>>> entries_;
};

// What a part's CT materials depend on: the build (by identity) and the settings.
struct CtKey {
  std::shared_ptr<const SessionBuild> build;
  nlohmann::json settings;  // to_json of the settings as applied
  bool operator==(const CtKey&) const = default;
};

// The part's "materials" object as settings, its image resolved against the
// project's folder. Errors name "<project>#/parts/<i>/materials/...".
CtMaterialSettings part_ct_settings(const nlohmann::json& materials, Index part,
                                    const fs::path& project_path) {
  CtMaterialSettings s = ct_material_settings_from_json(
      materials, project_path.string(), "/parts/" + std::to_string(part) + "/materials");
  const fs::path image = s.image;
  if (image.is_relative())
    s.image = (project_path.parent_path() / image).lexically_normal().string();
  return s;
}

bool ends_with(const std::string& s, const std::string& tail) {
  return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

// A one-part project of part `part` with only its current structure: what a
// build of it reads (build_project meshes the first part).
ProjectFile single_part(const ProjectPart& part) {
  ProjectFile one;
  one.name = part.name;
  one.surface = part.surface;
  one.scale = part.scale;
  one.meshing = part.meshing;
  one.element_type = part.element_type;
  one.history = History(part.blocks());
  return one;
}

}  // namespace

struct EditorSession::Caches {
  RecentCache<BuildKey, SessionBuild> builds{kMaxCachedBuilds};
  RecentCache<SurfaceKey, ProjectSurface> surfaces{kMaxCachedSurfaces};
  RecentCache<CtKey, SessionCt> ct{kMaxCachedCt};
  CtImageCache images;  // each CT read once
};

EditorSession::EditorSession(const fs::path& project_path, const fs::path& root)
    : caches_(std::make_unique<Caches>()) {
  std::error_code ec;
  const fs::path path = fs::weakly_canonical(fs::absolute(project_path), ec);
  if (ec || !fs::is_regular_file(path, ec)) {
    throw InputError(project_path.string(), "no such project file");
  }
  root_ = canonical_directory(root.empty() ? path.parent_path() : root, "--root");
  if (!is_within(root_, path)) {
    throw InputError("--root", "the project " + path.string() + " is not under the root folder " +
                                   root_.string());
  }
  project_ = read_project(path);
  check_writable(path);  // autosave must work: fail now, not at the first edit
  project_path_ = path;
}

EditorSession::~EditorSession() = default;

fs::path EditorSession::project_path() const {
  std::lock_guard lock(mutex_);
  return project_path_;
}

ProjectFile EditorSession::project() const {
  std::lock_guard lock(mutex_);
  return project_;
}

std::uint64_t EditorSession::revision() const {
  std::lock_guard lock(mutex_);
  return revision_;
}

void EditorSession::inspect(
    const std::function<void(const ProjectFile&, const fs::path&, std::uint64_t)>& f) const {
  std::lock_guard lock(mutex_);
  f(project_, project_path_, revision_);
}

Index EditorSession::part_index(const ProjectFile& p, const std::string& name) const {
  if (name.empty()) return 0;
  const Index i = p.find_part(name);
  if (i < 0) {
    throw InputError(
        "part", fmt::format("no part \"{}\"; parts: {}", name, fmt::join(p.part_names(), ", ")));
  }
  return i;
}

SessionChange EditorSession::change_of(const std::string& action, Index part, bool merged) const {
  const ProjectPart& p = project_.part(part);
  SessionChange c;
  c.action = action;
  c.part = p.name;
  c.revision = revision_;
  c.merged = merged;
  c.cursor = p.history.cursor();
  c.num_states = p.history.states().size();
  c.can_undo = p.history.can_undo();
  c.can_redo = p.history.can_redo();
  c.blocks = p.blocks();
  c.diagnostics = check_block_structure(c.blocks);
  return c;
}

template <class F>
SessionChange EditorSession::change_part(const std::string& part, F&& change) {
  std::lock_guard lock(mutex_);
  const Index i = part_index(project_, part);
  History& history = project_.part(i).history;
  History before = history;  // to roll back if the save fails
  const std::size_t cursor_before = history.cursor();
  const std::string action = change(history);  // History's own guarantee: unchanged on error
  try {
    write_project(project_path_, project_);
  } catch (...) {
    history = std::move(before);
    throw;
  }
  ++revision_;
  return change_of(action, i, history.cursor() == cursor_before);
}

SessionChange EditorSession::apply(const Edit& edit, const std::string& gesture,
                                   const std::string& part) {
  return change_part(part, [&](History& h) {
    h.apply(edit, gesture);
    return edit_type_name(edit);
  });
}

SessionChange EditorSession::apply(const nlohmann::json& edit, const std::string& gesture,
                                   const std::string& part) {
  Edit e;
  try {
    e = edit_from_json(edit);
  } catch (const InputError& error) {
    throw InputError("edit" + error.where(), error.reason());
  }
  return apply(e, gesture, part);
}

SessionChange EditorSession::undo(const std::string& part) {
  return change_part(part, [](History& h) {
    h.undo();
    return std::string("undo");
  });
}

SessionChange EditorSession::redo(const std::string& part) {
  return change_part(part, [](History& h) {
    h.redo();
    return std::string("redo");
  });
}

SessionChange EditorSession::set_model(const nlohmann::json& model) {
  ModelDefinition m = model_definition_from_json(model, "model");
  std::lock_guard lock(mutex_);
  check_model_definition(m, project_.part_names());
  ModelDefinition before = std::move(project_.model);
  project_.model = std::move(m);
  try {
    write_project(project_path_, project_);
  } catch (...) {
    project_.model = std::move(before);
    throw;
  }
  ++revision_;
  return change_of("model", 0, false);
}

SessionChange EditorSession::load(const std::string& relative) {
  const fs::path path = resolve_under_root(root_, relative, "path");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) {
    throw InputError("path", "\"" + relative + "\": no such project file under the root");
  }
  ProjectFile p = read_project(path);
  check_writable(path);
  std::lock_guard lock(mutex_);
  project_ = std::move(p);
  project_path_ = path;
  ++revision_;
  return change_of("load", 0, false);
}

fs::path EditorSession::save_copy(const std::string& relative) const {
  if (!ends_with(relative, ".femesh.json")) {
    throw InputError("path", "\"" + relative + "\": a project file's name ends in .femesh.json");
  }
  const fs::path path = resolve_under_root(root_, relative, "path");
  ProjectFile p;
  fs::path from;
  {
    std::lock_guard lock(mutex_);
    p = project_;
    from = project_path_;
  }
  for (Index i = 0; i < p.num_parts(); ++i) {
    ProjectPart& part = p.part(i);
    if (part.surface && !fs::path(*part.surface).is_absolute()) {
      part.surface = path_for_project(from.parent_path() / *part.surface, path);
    }
  }
  write_project(path, p);
  return path;
}

std::shared_ptr<const ProjectSurface> EditorSession::surface_of(const ProjectFile& one,
                                                                const fs::path& project_path,
                                                                PhaseLog& log) {
  const std::optional<fs::path> path = project_surface_path(one, project_path);
  if (!path) return nullptr;
  std::error_code ec1, ec2;
  SurfaceKey key{*path, one.scale, fs::last_write_time(*path, ec1), fs::file_size(*path, ec2)};
  if (!ec1 && !ec2) {
    if (auto hit = caches_->surfaces.find(key)) return hit;
  }
  std::optional<ProjectSurface> loaded = load_project_surface(one, project_path, log);
  auto s = std::make_shared<const ProjectSurface>(std::move(*loaded));
  caches_->surfaces.insert(std::move(key), s);
  return s;
}

std::shared_ptr<const ProjectSurface> EditorSession::surface(const std::string& part) {
  std::lock_guard build_lock(build_mutex_);
  ProjectFile one;
  fs::path project_path;
  {
    std::lock_guard lock(mutex_);
    one = single_part(project_.part(part_index(project_, part)));
    project_path = project_path_;
  }
  PhaseLog log;
  return surface_of(one, project_path, log);
}

BuildOutcome EditorSession::cached_build(const BuildRequest& request, std::uint64_t revision) {
  std::string name;
  {
    std::lock_guard lock(mutex_);
    name = project_.part(part_index(project_, request.part)).name;
  }
  std::lock_guard build_lock(build_mutex_);
  auto same = [&](const SessionBuild& b) {
    return b.revision == revision && b.part == name && b.draft == request.draft;
  };
  if (auto b = caches_->builds.find_if(same)) return {b, true};
  throw StaleBuild(fmt::format("revision {}: its {} build of part '{}' is no longer cached",
                               revision, request.draft ? "draft" : "full", name));
}

BuildOutcome EditorSession::build(const BuildRequest& request) {
  std::lock_guard build_lock(build_mutex_);
  ProjectFile one;
  fs::path project_path;
  std::uint64_t revision = 0;
  {
    std::lock_guard lock(mutex_);
    one = single_part(project_.part(part_index(project_, request.part)));
    project_path = project_path_;
    revision = revision_;
  }
  BuildKey key{project_surface_path(one, project_path), one.scale, one.meshing,
               without_locks(one.blocks()), false};
  if (auto full = caches_->builds.find(key)) return {full, true};  // a full build serves drafts too
  key.draft = request.draft;
  if (request.draft) {
    if (auto draft = caches_->builds.find(key)) return {draft, true};
  }

  const auto start = std::chrono::steady_clock::now();
  {
    std::lock_guard status_lock(status_mutex_);
    status_ = BuildStatus{};
    status_.running = true;
    status_.part = one.name;
    status_.draft = request.draft;
    status_.revision = revision;
    status_start_ = start;
  }
  struct StatusReset {
    EditorSession& s;
    ~StatusReset() {
      std::lock_guard status_lock(s.status_mutex_);
      s.status_.running = false;
      s.status_.phases.clear();
    }
  } reset{*this};
  MeshingOptions options = project_meshing_options(one.meshing, project_path.string());
  if (request.draft) {
    // A preview while the user drags: no optimization, and no boundary layer
    // (inserted after optimization, it adds a second untangling and about 15 %
    // of the hexes: 1.2 s instead of 0.7 s for a draft of 10^5 hexes).
    options.optimize = false;
    options.boundary_layer = false;
    // Nor Winslow's interior after the harmonic one: it more than doubles a
    // draft of 10^5 hexes (335 -> 806 ms) and moves only interior nodes,
    // which the full build after the gesture places.
    if (options.mesh.interior_method == InteriorMethod::elliptic) {
      options.mesh.interior_method = InteriorMethod::harmonic;
    }
  }
  // PhaseLog notes "<phase> ..." when a phase starts and "<phase> done (...)"
  // when it ends: the running phases are a stack.
  PhaseLog log([this](const std::string& message) {
    static const std::string kStart = " ...", kDone = " done (";
    std::lock_guard status_lock(status_mutex_);
    std::vector<std::string>& phases = status_.phases;
    if (ends_with(message, kStart)) {
      phases.push_back(message.substr(0, message.size() - kStart.size()));
    } else if (const auto at = message.rfind(kDone); at != std::string::npos && !phases.empty() &&
                                                     phases.back() == message.substr(0, at)) {
      phases.pop_back();
    }
  });
  const std::shared_ptr<const ProjectSurface> surface = surface_of(one, project_path, log);
  auto b = std::make_shared<SessionBuild>();
  b->part = one.name;
  b->draft = request.draft;
  b->revision = revision;
  b->result = build_project(one, project_path, surface.get(), options, log);
  b->boundary = log.run("boundary quads", [&] { return mesh_boundary_quads(b->result.mesh); });
  b->mesh_buffer = log.run("encode mesh", [&] {
    return encode_mesh_buffer(b->result.mesh, b->boundary.quads, b->boundary.hex, b->draft);
  });
  b->phases = log.phases();
  b->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  caches_->builds.insert(std::move(key), b);
  return {b, false};
}

BuildStatus EditorSession::build_status() const {
  std::lock_guard status_lock(status_mutex_);
  BuildStatus s = status_;
  if (s.running) {
    s.elapsed =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - status_start_).count();
  }
  return s;
}

std::pair<std::string, nlohmann::json> EditorSession::materials(const std::string& part) const {
  std::lock_guard lock(mutex_);
  const ProjectPart& p = project_.part(part_index(project_, part));
  nlohmann::json m = p.materials;
  if (m.is_object() && m.contains("image") && m["image"].is_string()) {
    const fs::path image = m["image"].get<std::string>();
    const fs::path absolute =
        image.is_absolute() ? image : (project_path_.parent_path() / image).lexically_normal();
    m["image"] = relative_to_root(root_, absolute);
  }
  return {p.name, m};
}

std::shared_ptr<const SessionCt> EditorSession::ct_materials(
    const std::shared_ptr<const SessionBuild>& build) {
  std::optional<CtMaterialSettings> settings;
  {
    std::lock_guard lock(mutex_);
    const Index i = project_.find_part(build->part);
    if (i < 0 || project_.part(i).materials.is_null()) return nullptr;
    settings = part_ct_settings(project_.part(i).materials, i, project_path_);
  }
  std::lock_guard build_lock(build_mutex_);
  return ct_of(build, std::move(*settings));
}

std::shared_ptr<const SessionCt> EditorSession::ct_of(
    const std::shared_ptr<const SessionBuild>& build, CtMaterialSettings settings) {
  CtKey key{build, to_json(settings)};
  if (auto hit = caches_->ct.find(key)) return hit;
  const ImageReadResult& image = caches_->images.get(settings.image, settings.image_frame);
  auto ct = std::make_shared<SessionCt>();
  ct->result = compute_ct_materials(build->result.mesh, settings, image);
  ct->settings = std::move(settings);
  caches_->ct.insert(std::move(key), ct);
  return ct;
}

std::pair<SessionChange, std::shared_ptr<const SessionCt>> EditorSession::set_materials(
    const nlohmann::json& materials, const std::string& part) {
  if (!materials.is_null() && !materials.is_object()) {
    throw InputError("materials", "expected an object (docs/materials.md) or null");
  }
  std::string name;
  nlohmann::json stored = materials, current;
  fs::path project_path;
  Index index = 0;
  {
    std::lock_guard lock(mutex_);
    index = part_index(project_, part);
    name = project_.part(index).name;
    project_path = project_path_;
    current = project_.part(index).materials;
  }
  if (stored.is_object() && stored.contains("image") && stored["image"].is_string()) {
    // A client path is under the root; the image the part has already (which
    // may lie elsewhere: set from the command line) is kept when sent back as
    // materials() shows it.
    const std::string image = stored["image"].get<std::string>();
    const nlohmann::json shown = this->materials(name).second;
    if (shown.is_object() && shown.value("image", "") == image) {
      stored["image"] = current["image"];
    } else {
      stored["image"] =
          path_for_project(resolve_under_root(root_, image, "materials#/image"), project_path);
    }
  }
  std::shared_ptr<const SessionCt> ct;
  if (!stored.is_null()) {
    // Prove the settings on the part's mesh before anything changes.
    (void)ct_material_settings_from_json(stored, "materials", "");
    const std::shared_ptr<const SessionBuild> b = build({.part = name, .draft = true}).build;
    CtMaterialSettings settings = part_ct_settings(stored, index, project_path);
    std::lock_guard build_lock(build_mutex_);
    ct = ct_of(b, std::move(settings));
  }
  std::lock_guard lock(mutex_);
  const Index i = project_.find_part(name);
  if (i < 0) throw InputError("part", "\"" + name + "\": the part went away meanwhile");
  nlohmann::json before = std::move(project_.part(i).materials);
  project_.part(i).materials = stored;
  try {
    write_project(project_path_, project_);
  } catch (...) {
    project_.part(i).materials = std::move(before);
    throw;
  }
  ++revision_;
  return {change_of("materials", i, false), ct};
}

std::pair<ProjectFile, fs::path> EditorSession::snapshot() const {
  std::lock_guard lock(mutex_);
  return {project_, project_path_};
}

std::string EditorSession::export_bytes(ExportFormat format, ExportBuild* how) {
  const auto [p, path] = snapshot();
  std::shared_ptr<const SessionBuild> b;
  return project_export_bytes(format, p, path, [&]() -> const MeshingResult& {
    const BuildOutcome o = build({});
    b = o.build;
    if (how) *how = {true, o.cached, b->seconds};
    return b->result;
  });
}

fs::path EditorSession::export_to(const std::string& relative, ExportBuild* how) {
  const fs::path out = resolve_under_root(root_, relative, "path");
  const ExportFormat format = export_format_of_path(out);
  const auto [p, path] = snapshot();
  std::shared_ptr<const SessionBuild> b;
  write_project_export(out, format, p, path, [&]() -> const MeshingResult& {
    const BuildOutcome o = build({});
    b = o.build;
    if (how) *how = {true, o.cached, b->seconds};
    return b->result;
  });
  return out;
}

}  // namespace femesh
