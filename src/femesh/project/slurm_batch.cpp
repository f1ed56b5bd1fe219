// See slurm_batch.hpp.
#include "femesh/project/slurm_batch.hpp"

#include <fmt/format.h>

#include <sstream>
#include <thread>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/run_command.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

std::string first_line(const std::string& s) {
  const auto e = s.find('\n');
  return e == std::string::npos ? s : s.substr(0, e);
}

std::string absolute_path(const fs::path& p) {
  std::error_code ec;
  const fs::path a = fs::absolute(p, ec);
  return (ec ? p : a).lexically_normal().string();
}

}  // namespace

fs::path write_sbatch_script(const BatchManifest& manifest, const fs::path& out,
                             const std::vector<std::string>& ids, const SlurmOptions& options) {
  if (ids.empty()) throw InputError("--slurm", "no subject to submit");
  const fs::path dir = out / "slurm";
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw InputError(dir.string(), "cannot be created: " + ec.message());
  const std::string exe =
      absolute_path(options.executable.empty() ? current_executable() : options.executable);
  const std::string out_abs = absolute_path(out);
  std::string s = "#!/bin/bash\n";
  s += "# Written by femesh batch --slurm: one array task per subject to mesh.\n";
  s += "#SBATCH --job-name=" + options.job_name + "\n";
  s += fmt::format("#SBATCH --array=0-{}\n", ids.size() - 1);
  s += "#SBATCH --ntasks=1\n";
  s += fmt::format("#SBATCH --cpus-per-task={}\n", std::max(1, options.cpus_per_task));
  s += "#SBATCH --output=" + out_abs + "/slurm/%A_%a.out\n";
  if (!options.partition.empty()) s += "#SBATCH --partition=" + options.partition + "\n";
  if (!options.time.empty()) s += "#SBATCH --time=" + options.time + "\n";
  if (!options.mem.empty()) s += "#SBATCH --mem=" + options.mem + "\n";
  s += "set -u\nids=(";
  for (const std::string& id : ids) s += " " + shell_quote(id);
  s += " )\n";
  s += "id=${ids[$SLURM_ARRAY_TASK_ID]}\n";
  s += "exec " + shell_quote(exe) + " batch " + shell_quote(absolute_path(manifest.path)) + " -o " +
       shell_quote(out_abs) + " --only \"$id\" --threads \"${SLURM_CPUS_PER_TASK:-1}\"";
  for (const std::string& a : options.child_args) s += " " + shell_quote(a);
  s += "\n";
  const fs::path script = dir / "batch.sbatch";
  write_file_atomically(script, s);
  fs::permissions(script, fs::perms::owner_exec | fs::perms::group_exec, fs::perm_options::add, ec);
  return script;
}

std::string submit_sbatch(const fs::path& script) {
  const CommandResult r = run_command({"sbatch", "--parsable", script.string()});
  if (r.exit_code != 0) {
    throw InputError("sbatch", r.errors.empty() ? fmt::format("exited with {}", r.exit_code)
                                                : first_line(r.errors));
  }
  // --parsable prints "jobid" or "jobid;cluster".
  std::string id = first_line(r.output);
  if (const auto semi = id.find(';'); semi != std::string::npos) id.resize(semi);
  while (!id.empty() && (id.back() == ' ' || id.back() == '\r')) id.pop_back();
  if (id.empty() || id.find_first_not_of("0123456789") != std::string::npos) {
    throw InputError("sbatch", "printed no job id: \"" + first_line(r.output) + "\"");
  }
  return id;
}

void wait_for_job(const std::string& job_id, std::chrono::milliseconds poll,
                  std::chrono::seconds timeout, const std::function<void(int)>& on_poll) {
  const auto start = std::chrono::steady_clock::now();
  while (true) {
    // -h: no header; -r: one line per array task; %i: the task's id.
    const CommandResult r = run_command({"squeue", "-h", "-r", "-j", job_id, "-o", "%i"});
    int remaining = 0;
    if (r.exit_code == 0) {
      std::istringstream in(r.output);
      std::string line;
      while (std::getline(in, line)) remaining += !line.empty();
    } else if (r.errors.find("Invalid job id") == std::string::npos) {
      throw InputError("squeue", r.errors.empty() ? fmt::format("exited with {}", r.exit_code)
                                                  : first_line(r.errors));
    }
    if (on_poll) on_poll(remaining);
    if (remaining == 0) return;
    if (timeout.count() > 0 && std::chrono::steady_clock::now() - start > timeout) {
      throw InputError("--wait", fmt::format("job {} still has {} tasks after {} s", job_id,
                                             remaining, timeout.count()));
    }
    std::this_thread::sleep_for(poll);
  }
}

}  // namespace femesh
