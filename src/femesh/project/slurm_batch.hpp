// A cohort meshed on a Slurm cluster (`femesh batch --slurm`, docs/batch.md).
//
// It assumes nothing but sbatch and squeue on PATH (sacct when there is
// accounting) and a file system that the submitting host and the nodes share:
// OUT, the manifest and its files must be reachable by the same paths.
// write_sbatch_script writes OUT/slurm/batch.sbatch: one job array, task k
// running `femesh batch MANIFEST -o OUT --only ID_k --threads $SLURM_CPUS_PER_TASK`
// for the k-th subject that is not up to date, its output in
// OUT/slurm/<jobid>_<k>.out. submit_sbatch runs `sbatch --parsable` and
// returns the job id; wait_for_job polls `squeue -j ID` until no task of the
// array is left (pending or running). Then the summary is collected from the
// subjects' files (batch_report.hpp) as the local run writes it.
#pragma once

#include <chrono>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "femesh/project/batch_manifest.hpp"

namespace femesh {

struct SlurmOptions {
  std::string partition;  // empty: the cluster's default
  std::string time;       // --time, e.g. "00:30:00"; empty: the partition's default
  std::string mem;        // --mem, e.g. "4G"
  int cpus_per_task = 1;
  std::string job_name = "femesh-batch";
  std::filesystem::path executable;     // empty: this process's
  std::vector<std::string> child_args;  // options every task gets
};

std::filesystem::path write_sbatch_script(const BatchManifest& manifest,
                                          const std::filesystem::path& out,
                                          const std::vector<std::string>& ids,
                                          const SlurmOptions& options);

// Throws InputError("sbatch", stderr's first line) if sbatch fails.
std::string submit_sbatch(const std::filesystem::path& script);

// Polls every `poll` until the job has no task left; `on_poll` gets the
// number still pending or running. Throws InputError after `timeout` (0: never)
// or if squeue fails other than for a job that has ended.
void wait_for_job(const std::string& job_id, std::chrono::milliseconds poll,
                  std::chrono::seconds timeout,
                  const std::function<void(int remaining)>& on_poll = {});

}  // namespace femesh
