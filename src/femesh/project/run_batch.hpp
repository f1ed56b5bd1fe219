// A cohort meshed on this machine, N subjects at once (`femesh batch`,
// docs/batch.md).
//
// Each subject that is not up to date (batch_subject.hpp) runs as a process
// of the same executable, `femesh batch MANIFEST -o OUT --only ID --threads T`,
// with T = max(1, cores / jobs) threads of its own (a oneTBB global_control):
// jobs x T never exceeds the cores, and a subject that crashes or runs out of
// memory takes only itself down. A process per subject is also exactly what a
// Slurm array task runs (slurm_batch.hpp), so both paths mesh a subject the
// same way. Its output goes to OUT/<id>/<id>.log. Subjects already up to date
// are skipped without starting a process, so a rerun of a finished cohort
// costs only the hashing of its inputs.
#pragma once

#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "femesh/project/batch_manifest.hpp"
#include "femesh/project/batch_subject.hpp"

namespace femesh {

struct BatchProgress {
  int total = 0;
  int finished = 0;  // skipped included
  int ok = 0, invalid = 0, failed = 0, skipped = 0;
  std::vector<std::string> running;
  const SubjectResult* last = nullptr;  // the subject just finished, if any
};

struct LocalBatchOptions {
  int jobs = 1;
  int threads_per_job = 0;              // 0: max(1, hardware threads / jobs)
  bool force = false;                   // mesh every subject again
  std::filesystem::path executable;     // empty: this process's
  std::vector<std::string> child_args;  // options every subject process gets
  std::function<void(const BatchProgress&)> progress;
};

// The threads each subject gets with `jobs` at once.
int threads_per_subject(int jobs);

// Results in manifest order.
std::vector<SubjectResult> run_batch_local(const BatchManifest& manifest,
                                           const BatchMeshOptions& mesh_options,
                                           const std::filesystem::path& out,
                                           const LocalBatchOptions& options);

// The subjects of the manifest that are not up to date.
std::vector<const BatchSubject*> pending_subjects(const BatchManifest& manifest,
                                                  const BatchMeshOptions& mesh_options,
                                                  const std::filesystem::path& out);

}  // namespace femesh
