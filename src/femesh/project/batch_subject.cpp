// See batch_subject.hpp.
#include "femesh/project/batch_subject.hpp"

#include <fcntl.h>
#include <fmt/format.h>
#include <sys/file.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <ctime>
#include <fstream>
#include <sstream>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/core/input_file.hpp"
#include "femesh/mesh/result_json.hpp"
#include "femesh/mesh/surface_fit.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/project/export_project.hpp"
#include "femesh/project/mesh_thumbnail.hpp"
#include "femesh/project/meshing_option_table.hpp"
#include "femesh/project/refit_project.hpp"
#include "femesh/quality/quality_histogram.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

constexpr const char* kHashVersion = "femesh 0.1.0 batch 1";

// FNV-1a, 64 bits: a change detector for the inputs, not a security hash.
struct Fnv64 {
  std::uint64_t h = 0xcbf29ce484222325ULL;
  void add(std::string_view s) {
    for (unsigned char c : s) {
      h ^= c;
      h *= 0x100000001b3ULL;
    }
    add_separator();
  }
  void add_separator() {
    h ^= 0xff;
    h *= 0x100000001b3ULL;
  }
  void add_file(const fs::path& p) {
    std::error_code ec;
    if (fs::is_directory(p, ec)) {
      std::vector<std::string> entries;
      for (const auto& e : fs::directory_iterator(p, ec)) {
        if (!e.is_regular_file(ec)) continue;
        entries.push_back(fmt::format("{} {} {}", e.path().filename().string(), e.file_size(ec),
                                      e.last_write_time(ec).time_since_epoch().count()));
      }
      std::sort(entries.begin(), entries.end());
      for (const auto& e : entries) add(e);
      return;
    }
    std::ifstream in(p, std::ios::binary);
    if (!in) {
      add("<missing>");
      return;
    }
    std::vector<char> buf(1 << 16);
    while (in) {
      in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
      for (std::streamsize i = 0; i < in.gcount(); ++i) {
        h ^= static_cast<unsigned char>(buf[static_cast<std::size_t>(i)]);
        h *= 0x100000001b3ULL;
      }
    }
    add_separator();
  }
};

// The file's text, or "" where it is missing or unreadable (a subject not yet
// meshed).
std::string read_text(const fs::path& p) {
  try {
    return read_input_file(p);
  } catch (const InputError&) {
    return "";
  }
}

// Appends one line to OUT/batch.log: O_APPEND makes each short write atomic,
// so concurrent subjects never interleave within a line.
void log_event(const fs::path& out, const std::string& line) {
  const std::string text = line + "\n";
  const int fd =
      ::open((out / "batch.log").c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (fd < 0) return;
  [[maybe_unused]] const ssize_t n = ::write(fd, text.data(), text.size());
  ::close(fd);
}

// The exclusive lock of OUT/<id>/.lock, held for the object's life.
class SubjectLock {
 public:
  explicit SubjectLock(const fs::path& dir) {
    const fs::path p = dir / ".lock";
    fd_ = ::open(p.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw InputError(p.string(), "cannot be created (is OUT writable?)");
    while (::flock(fd_, LOCK_EX) != 0) {
      if (errno != EINTR) throw InputError(p.string(), "cannot be locked");
    }
  }
  ~SubjectLock() {
    if (fd_ >= 0) ::close(fd_);  // releases the lock
  }
  SubjectLock(const SubjectLock&) = delete;
  SubjectLock& operator=(const SubjectLock&) = delete;

 private:
  int fd_ = -1;
};

const std::vector<std::string> kOutputSuffixes = {".femesh.json", ".inp", ".vtu", ".svg", ".json"};

SubjectResult result_from_json(const nlohmann::json& j, const std::string& id) {
  SubjectResult r;
  r.id = id;
  const std::string status = j.value("status", std::string("failed"));
  r.status = status == "ok"        ? SubjectStatus::ok
             : status == "invalid" ? SubjectStatus::invalid
                                   : SubjectStatus::failed;
  r.hexes = j.value("hexes", 0LL);
  r.invalid = j.value("invalid", 0LL);
  r.min_scaled_jacobian = j.value("min_scaled_jacobian", 0.0);
  r.volume_ratio = j.value("volume_ratio", 0.0);
  r.seconds = j.value("seconds", 0.0);
  r.message = j.value("message", std::string());
  return r;
}

nlohmann::json result_head(const SubjectResult& r) {
  nlohmann::json j = {{"command", "batch"}};
  j.update(to_json(r));
  return j;
}

// The subject's project: a template re-fitted to its surface, or one block
// fitted around it; paths stored relative to the project file.
ProjectFile subject_project(const BatchSubject& s, const BatchMeshOptions& options,
                            const fs::path& project_path, nlohmann::json& refit_report) {
  ProjectFile p;
  if (s.templ) {
    RefitOptions ro;
    ro.scale = s.scale;
    const RefitResult rr = refit_project(*s.templ, s.surface, ro, project_path);
    p = rr.project;
    refit_report = to_json(rr.report);
    if (s.element_size) {
      throw InputError("element_size", "cannot be combined with a template (whose divisions stay)");
    }
  } else {
    SeedOptions seeds;
    if (s.element_size) {
      seeds.element_size = *s.element_size;
    } else if (options.element_size) {
      seeds.element_size = *options.element_size;
    }
    p = new_project_from_surface(s.surface, s.scale, {}, seeds);
    p.name = part_name_for_surface(s.surface.string());
  }
  p.surface = path_for_project(s.surface, project_path);
  if (s.image) {
    nlohmann::json m = options.materials;
    if (m.is_null()) m = p.materials;
    if (m.is_null()) {
      throw InputError("image",
                       "a CT image needs a density calibration: give --alpha and --beta, "
                       "or a template with CT materials");
    }
    if (!fs::exists(*s.image)) throw InputError(s.image->string(), "no such image");
    m["image"] = path_for_project(*s.image, project_path);
    p.materials = m;
  }
  return p;
}

}  // namespace

std::string subject_status_name(SubjectStatus s) {
  switch (s) {
    case SubjectStatus::ok:
      return "ok";
    case SubjectStatus::invalid:
      return "invalid";
    case SubjectStatus::failed:
      return "failed";
  }
  return "failed";
}

fs::path subject_dir(const fs::path& out, const std::string& id) { return out / id; }

fs::path subject_file(const fs::path& out, const std::string& id, const std::string& suffix) {
  return subject_dir(out, id) / (id + suffix);
}

std::string subject_input_hash(const BatchSubject& s, const BatchMeshOptions& options) {
  Fnv64 h;
  h.add(kHashVersion);
  h.add(s.id);
  h.add(fmt::format("{:.17g}", s.scale));
  const std::optional<double> size = s.element_size ? s.element_size : options.element_size;
  h.add(size ? fmt::format("{:.17g}", *size) : "auto");
  h.add(options.materials.dump());
  h.add(s.surface.string());
  h.add_file(s.surface);
  h.add(s.templ ? s.templ->string() : "<none>");
  if (s.templ) h.add_file(*s.templ);
  h.add(s.image ? s.image->string() : "<none>");
  if (s.image) h.add_file(*s.image);
  return fmt::format("{:016x}", h.h);
}

bool subject_up_to_date(const BatchSubject& s, const BatchMeshOptions& options,
                        const fs::path& out) {
  const fs::path hash = subject_file(out, s.id, ".hash");
  std::error_code ec;
  if (!fs::exists(hash, ec)) return false;
  for (const std::string& suffix : kOutputSuffixes) {
    if (!fs::exists(subject_file(out, s.id, suffix), ec)) return false;
  }
  std::string stored = read_text(hash);
  while (!stored.empty() && (stored.back() == '\n' || stored.back() == ' ')) stored.pop_back();
  return stored == subject_input_hash(s, options);
}

SubjectResult read_subject_result(const fs::path& out, const std::string& id) {
  const fs::path p = subject_file(out, id, ".json");
  const std::string text = read_text(p);
  SubjectResult r;
  r.id = id;
  r.message = "no result";
  if (text.empty()) return r;
  try {
    return result_from_json(nlohmann::json::parse(text), id);
  } catch (const nlohmann::json::exception&) {
    r.message = "unreadable result " + p.string();
    return r;
  }
}

SubjectResult run_batch_subject(const BatchSubject& s, const BatchMeshOptions& options,
                                const fs::path& out) {
  const fs::path dir = subject_dir(out, s.id);
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot be created: " + ec.message());
  const SubjectLock lock(dir);
  if (subject_up_to_date(s, options, out)) {
    SubjectResult r = read_subject_result(out, s.id);
    r.skipped = true;
    return r;
  }
  fs::remove(subject_file(out, s.id, ".hash"), ec);
  fs::remove(subject_file(out, s.id, ".json"), ec);  // no stale report if this run dies
  log_event(out, fmt::format("start {} {}", s.id, ::getpid()));

  const auto start = std::chrono::steady_clock::now();
  const std::string hash = subject_input_hash(s, options);
  SubjectResult r;
  r.id = s.id;
  nlohmann::json report = nlohmann::json::object();
  PhaseLog log;
  try {
    const fs::path project_path = subject_file(out, s.id, ".femesh.json");
    nlohmann::json refit = nullptr;
    const ProjectFile p =
        log.run("project", [&] { return subject_project(s, options, project_path, refit); });
    write_project(project_path, p);
    const std::optional<ProjectSurface> surface = load_project_surface(p, project_path, log);
    const ProjectBuildResult b =
        build_project(p, project_path, surface ? &*surface : nullptr,
                      project_meshing_options(p.meshing, project_path.string()), log);
    const SurfaceFit fit =
        surface ? surface_fit(b.mesh, b.quality, surface->index, surface->diagnosis) : SurfaceFit{};
    log.run("write", [&] {
      for (const char* suffix : {".inp", ".vtu"}) {
        const fs::path file = subject_file(out, s.id, suffix);
        write_project_export(file, export_format_of_path(file), p, project_path,
                             [&]() -> const MeshingResult& { return b; });
      }
      const auto& sj = b.quality.values[index_of(HexMetric::scaled_jacobian)];
      write_file_atomically(subject_file(out, s.id, ".svg"), mesh_thumbnail_svg(b.mesh, sj));
    });
    r.hexes = b.mesh.num_hexes();
    r.invalid = b.summary.num_invalid;
    r.min_scaled_jacobian = b.summary[HexMetric::scaled_jacobian].min;
    r.volume_ratio = fit.volume_ratio;
    r.status = r.invalid == 0 && r.hexes > 0 ? SubjectStatus::ok : SubjectStatus::invalid;
    if (r.status == SubjectStatus::invalid) {
      r.message = fmt::format("{} invalid hexes", r.invalid);
    }
    if (b.diagnosis) report["surface"] = to_json(*b.diagnosis);
    report["surface_file"] = s.surface.string();
    report["scale"] = s.scale;
    if (!refit.is_null()) report["refit"] = refit;
    report["blocks"] = p.blocks().num_blocks();
    report["mesh"] = mesh_counts_json(b.mesh);
    report["fit"] = {{"max_surface_distance", fit.max_distance},
                     {"relative_surface_distance", fit.relative_distance},
                     {"volume", fit.volume},
                     {"volume_ratio", fit.volume_ratio}};
    report.update(meshing_json(b));
    const auto& sj = b.quality.values[index_of(HexMetric::scaled_jacobian)];
    report["histograms"]["scaled_jacobian"] =
        to_json(make_histogram(sj, {.max_bins = 20, .cut_below = false}));
    report["outputs"] = nlohmann::json::array();
    for (const std::string& suffix : kOutputSuffixes) {
      report["outputs"].push_back(subject_file(out, s.id, suffix).string());
    }
  } catch (const InputError& e) {
    r.status = SubjectStatus::failed;
    r.message = e.what();
  } catch (const std::bad_alloc&) {
    r.status = SubjectStatus::failed;
    r.message = "out of memory";
  } catch (const std::exception& e) {
    r.status = SubjectStatus::failed;
    r.message = std::string("internal error: ") + e.what();
  }
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  nlohmann::json j = result_head(r);
  j.update(report);
  nlohmann::json phases = nlohmann::json::array();
  for (const auto& ph : log.phases())
    phases.push_back({{"name", ph.name}, {"seconds", ph.seconds}});
  j["phases"] = phases;
  j["hash"] = hash;
  write_file_atomically(subject_file(out, s.id, ".json"), j.dump(2) + "\n");
  if (r.status != SubjectStatus::failed) {
    write_file_atomically(subject_file(out, s.id, ".hash"), hash + "\n");
  }
  log_event(out, fmt::format("done {} {} {:.3f}", s.id, subject_status_name(r.status), r.seconds));
  return r;
}

nlohmann::json to_json(const SubjectResult& r) {
  return {{"id", r.id},
          {"status", subject_status_name(r.status)},
          {"hexes", r.hexes},
          {"invalid", r.invalid},
          {"min_scaled_jacobian", r.min_scaled_jacobian},
          {"volume_ratio", r.volume_ratio},
          {"seconds", r.seconds},
          {"message", r.message}};
}

}  // namespace femesh
