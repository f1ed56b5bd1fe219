// One subject of a batch (batch_manifest.hpp) meshed into OUT/<id>/, and what
// a batch knows of a subject from its files there (docs/batch.md).
//
// run_batch_subject writes, each atomically (core/atomic_write.hpp):
//   <id>.femesh.json  the subject's project: one block fitted around the
//                     surface, or the manifest's template re-fitted to it
//                     (refit_project.hpp); its CT materials if an image is given
//   <id>.inp, <id>.vtu the mesh (or the whole model, export_project.hpp)
//   <id>.svg          a thumbnail (mesh_thumbnail.hpp)
//   <id>.json         the report: status, counts, quality, fit, phases, the
//                     scaled Jacobian's histogram, warnings; also for a failure
//   <id>.hash         last, and only for a mesh (status ok or invalid): the
//                     hash of the subject's inputs and options
// A subject is up to date when its .hash equals subject_input_hash and every
// output exists: a rerun skips it. A failed subject has no .hash, so a rerun
// tries it again. While it runs, the subject holds an exclusive lock on
// OUT/<id>/.lock (flock: released when the process ends, even by a kill), so
// two runs (a rerun after its parent was killed while a child went on, or a
// Slurm task and a local run) never mesh one subject at the same time: the
// second waits, then finds it up to date. Every start and end is appended to
// OUT/batch.log ("start ID", "done ID STATUS SECONDS").
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "femesh/project/batch_manifest.hpp"

namespace femesh {

enum class SubjectStatus { ok, invalid, failed };
std::string subject_status_name(SubjectStatus s);

// Options that apply to every subject (a manifest row's own value wins).
struct BatchMeshOptions {
  std::optional<double> element_size;  // default for rows without one
  // CT-material settings (image/ct_materials_json.hpp, without "image") for
  // rows with an image; null: those of the row's template, else the row fails
  // (a density calibration is never guessed).
  nlohmann::json materials = nullptr;
};

struct SubjectResult {
  std::string id;
  SubjectStatus status = SubjectStatus::failed;
  long long hexes = 0;
  long long invalid = 0;
  double min_scaled_jacobian = 0;
  double volume_ratio = 0;
  double seconds = 0;
  std::string message;   // the error of a failure, "N invalid hexes", or ""
  bool skipped = false;  // up to date: not meshed by this run
};

// The result's fields as in <id>.json and summary.csv (not `skipped`, which
// belongs to one run).
nlohmann::json to_json(const SubjectResult& r);

std::filesystem::path subject_dir(const std::filesystem::path& out, const std::string& id);
// OUT/<id>/<id><suffix>, suffix ".inp", ".json", ...
std::filesystem::path subject_file(const std::filesystem::path& out, const std::string& id,
                                   const std::string& suffix);

// A hex digest of everything the subject's mesh depends on: femesh's version,
// the row's fields and options, and the bytes of its surface, template and
// image files (a DICOM folder: its files' names, sizes and times). A missing
// file hashes as missing. Cost: reads the files once.
std::string subject_input_hash(const BatchSubject& s, const BatchMeshOptions& options);

bool subject_up_to_date(const BatchSubject& s, const BatchMeshOptions& options,
                        const std::filesystem::path& out);

// Meshes the subject unless it is up to date (then skipped = true and the
// stored result). Never throws for the subject's own errors: they become a
// failed result (and its report); throws InputError only if OUT/<id> cannot
// be written.
SubjectResult run_batch_subject(const BatchSubject& s, const BatchMeshOptions& options,
                                const std::filesystem::path& out);

// The stored result of the subject (its <id>.json); failed "no result" if it
// has none or it cannot be read.
SubjectResult read_subject_result(const std::filesystem::path& out, const std::string& id);

}  // namespace femesh
