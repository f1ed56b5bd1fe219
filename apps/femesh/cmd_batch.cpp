// femesh batch MANIFEST.csv -o OUT : a cohort, one subject a manifest row,
// meshed N at once on this machine or as a Slurm job array; resumable
// (docs/batch.md). The work is in src/femesh/project/ (run_batch, batch_subject,
// batch_report, slurm_batch); this file parses, calls and prints.
#include <fmt/format.h>
#include <tbb/global_control.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <filesystem>
#include <iostream>
#include <limits>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/batch_manifest.hpp"
#include "femesh/project/batch_report.hpp"
#include "femesh/project/batch_subject.hpp"
#include "femesh/project/run_batch.hpp"
#include "femesh/project/slurm_batch.hpp"

namespace femesh::cli {
namespace {

namespace fs = std::filesystem;

struct BatchArgs {
  std::string manifest;
  std::string out;
  int jobs = 1;
  std::string only;
  int threads = 0;
  double element_size = 0;
  double alpha = std::numeric_limits<double>::quiet_NaN();
  double beta = std::numeric_limits<double>::quiet_NaN();
  bool force = false;
  bool collect = false;
  bool slurm = false;
  SlurmOptions slurm_options;
  bool wait = false;
  int wait_timeout = 0;
  CommonFlags flags;
};

// The options every subject process must get to mesh as this one would.
std::vector<std::string> child_args(const BatchArgs& a) {
  std::vector<std::string> v;
  if (a.element_size > 0)
    v.insert(v.end(), {"--element-size", fmt::format("{:.17g}", a.element_size)});
  if (!std::isnan(a.alpha)) v.insert(v.end(), {"--alpha", fmt::format("{:.17g}", a.alpha)});
  if (!std::isnan(a.beta)) v.insert(v.end(), {"--beta", fmt::format("{:.17g}", a.beta)});
  return v;
}

BatchMeshOptions mesh_options(const BatchArgs& a) {
  BatchMeshOptions o;
  if (a.element_size < 0) throw InputError("--element-size", "must be > 0");
  if (a.element_size > 0) o.element_size = a.element_size;
  if (std::isnan(a.alpha) != std::isnan(a.beta)) {
    throw InputError("--alpha", "give both --alpha and --beta (rho = alpha + beta HU)");
  }
  if (!std::isnan(a.alpha)) {
    o.materials = {{"calibration", {{"alpha", a.alpha}, {"beta", a.beta}}}};
  }
  return o;
}

struct Counts {
  int ok = 0, invalid = 0, failed = 0, skipped = 0;
};
Counts count(const std::vector<SubjectResult>& rs) {
  Counts c;
  for (const SubjectResult& r : rs) {
    c.ok += r.status == SubjectStatus::ok;
    c.invalid += r.status == SubjectStatus::invalid;
    c.failed += r.status == SubjectStatus::failed;
    c.skipped += r.skipped;
  }
  return c;
}

// The stored fields, and whether this run skipped the subject.
nlohmann::json result_row(const SubjectResult& r) {
  nlohmann::json j = to_json(r);
  j["skipped"] = r.skipped;
  return j;
}

// Writes the summary and report, prints, and gives the exit status: 1 if a
// subject failed, else 4 (kExitUnacceptableMesh) if a mesh is invalid, else 0.
int finish(const BatchArgs& a, const BatchManifest& m, const std::vector<SubjectResult>& rs,
           double seconds, nlohmann::json extra = nlohmann::json::object()) {
  write_batch_summary(m, rs, a.out);
  const Counts c = count(rs);
  const fs::path summary = fs::path(a.out) / "summary.csv";
  const fs::path report = fs::path(a.out) / "report.html";
  if (a.flags.json) {
    nlohmann::json j = {{"command", "batch"},
                        {"manifest", a.manifest},
                        {"output", a.out},
                        {"subjects", nlohmann::json::array()},
                        {"ok", c.ok},
                        {"invalid", c.invalid},
                        {"failed", c.failed},
                        {"skipped", c.skipped},
                        {"seconds", seconds},
                        {"summary", summary.string()},
                        {"report", report.string()}};
    for (const SubjectResult& r : rs) j["subjects"].push_back(result_row(r));
    j.update(extra);
    std::cout << j.dump(2) << "\n";
  } else {
    fmt::print("{}: {} subjects: {} ok, {} invalid, {} failed ({} up to date, skipped), {:.2f} s\n",
               a.manifest, rs.size(), c.ok, c.invalid, c.failed, c.skipped, seconds);
    for (const SubjectResult& r : rs) {
      if (r.status != SubjectStatus::ok) {
        fmt::print("  {} {}: {}\n", r.id, subject_status_name(r.status), r.message);
      }
    }
    fmt::print("wrote {}\nwrote {}\n", summary.string(), report.string());
  }
  for (const SubjectResult& r : rs) {
    if (r.status == SubjectStatus::failed) {
      fmt::print(stderr, "femesh: warning: subject {} failed: {}\n", r.id, r.message);
    }
  }
  return c.failed > 0 ? 1 : c.invalid > 0 ? kExitUnacceptableMesh : 0;
}

int run_only(const BatchArgs& a, const BatchManifest& m, const BatchMeshOptions& o) {
  const int i = m.find(a.only);
  if (i < 0) throw InputError("--only", "no subject \"" + a.only + "\" in " + a.manifest);
  std::optional<tbb::global_control> limit;
  if (a.threads > 0) limit.emplace(tbb::global_control::max_allowed_parallelism, a.threads);
  if (a.force) {
    std::error_code ec;
    fs::remove(subject_file(a.out, a.only, ".hash"), ec);
  }
  const SubjectResult r = run_batch_subject(m.subjects[static_cast<std::size_t>(i)], o, a.out);
  if (a.flags.json) {
    std::cout << result_row(r).dump(2) << "\n";
  } else {
    fmt::print("{}: {}{}{}{}\n", r.id, subject_status_name(r.status),
               r.skipped ? " (up to date, skipped)" : "",
               r.status == SubjectStatus::failed ? "" : fmt::format(", {} hexes", r.hexes),
               r.message.empty() ? "" : ": " + r.message);
  }
  return r.status == SubjectStatus::failed    ? 1
         : r.status == SubjectStatus::invalid ? kExitUnacceptableMesh
                                              : 0;
}

// The progress line: rewritten in place on a terminal, one line a subject otherwise.
std::function<void(const BatchProgress&)> progress_printer(const CommonFlags& flags) {
  if (flags.quiet) return {};
  const bool tty = ::isatty(STDERR_FILENO) != 0;
  return [tty](const BatchProgress& p) {
    std::string running;
    for (const std::string& id : p.running) running += (running.empty() ? "" : ", ") + id;
    if (tty) {
      fmt::print(stderr, "\r\033[K[{}/{}] {} ok, {} invalid, {} failed{}{}", p.finished, p.total,
                 p.ok, p.invalid, p.failed, running.empty() ? "" : "; meshing ", running);
      if (p.finished == p.total) fmt::print(stderr, "\n");
    } else if (p.last) {
      const SubjectResult& r = *p.last;
      fmt::print(stderr, "batch: [{}/{}] {} {}{}\n", p.finished, p.total, r.id,
                 subject_status_name(r.status),
                 r.skipped ? " (up to date)"
                 : r.status == SubjectStatus::failed
                     ? ": " + r.message
                     : fmt::format(", {} hexes, {:.1f} s", r.hexes, r.seconds));
    }
  };
}

int run_batch_command(const BatchArgs& a) {
  const auto start = std::chrono::steady_clock::now();
  auto elapsed = [&] {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  };
  const BatchManifest m = read_batch_manifest(a.manifest);
  const BatchMeshOptions o = mesh_options(a);
  std::error_code ec;
  if (fs::exists(a.out, ec) && !fs::is_directory(a.out, ec)) {
    throw InputError(a.out, "exists and is not a folder");
  }
  fs::create_directories(a.out, ec);
  if (ec) throw InputError(a.out, "cannot be created: " + ec.message());
  if (!a.only.empty()) return run_only(a, m, o);
  if (a.collect) return finish(a, m, collect_batch_results(m, a.out), elapsed());
  if (a.slurm) {
    if (a.force) {
      for (const BatchSubject& s : m.subjects) fs::remove(subject_file(a.out, s.id, ".hash"), ec);
    }
    std::vector<std::string> ids;
    for (const BatchSubject* s : pending_subjects(m, o, a.out)) ids.push_back(s->id);
    nlohmann::json extra = {{"slurm", {{"tasks", ids.size()}}}};
    if (ids.empty()) {
      if (!a.flags.quiet)
        fmt::print(stderr, "batch: every subject is up to date; nothing to submit\n");
    } else {
      SlurmOptions so = a.slurm_options;
      so.child_args = child_args(a);
      const fs::path script = write_sbatch_script(m, a.out, ids, so);
      const std::string job = submit_sbatch(script);
      write_file_atomically(fs::path(a.out) / "slurm" / "job_id", job + "\n");
      extra["slurm"]["job_id"] = job;
      extra["slurm"]["script"] = script.string();
      if (!a.flags.json) {
        fmt::print("submitted job {}: {} array tasks ({})\n", job, ids.size(), script.string());
      }
      if (!a.wait) {
        if (a.flags.json) {
          std::cout << nlohmann::json{{"command", "batch"}, {"slurm", extra["slurm"]}}.dump(2)
                    << "\n";
        } else {
          fmt::print("when it has ended: femesh batch {} -o {} --collect\n", a.manifest, a.out);
        }
        return 0;
      }
      wait_for_job(job, std::chrono::milliseconds(1000), std::chrono::seconds(a.wait_timeout),
                   [&](int remaining) {
                     if (!a.flags.quiet && ::isatty(STDERR_FILENO)) {
                       fmt::print(stderr, "\r\033[Kjob {}: {} tasks pending or running", job,
                                  remaining);
                       if (remaining == 0) fmt::print(stderr, "\n");
                     }
                   });
    }
    return finish(a, m, collect_batch_results(m, a.out), elapsed(), extra);
  }
  LocalBatchOptions lo;
  lo.jobs = a.jobs;
  lo.threads_per_job = a.threads;
  lo.force = a.force;
  lo.child_args = child_args(a);
  lo.progress = progress_printer(a.flags);
  const std::vector<SubjectResult> rs = run_batch_local(m, o, a.out, lo);
  return finish(a, m, rs, elapsed(),
                {{"jobs", a.jobs},
                 {"threads_per_subject", a.threads > 0 ? a.threads : threads_per_subject(a.jobs)}});
}

}  // namespace

void register_batch(CLI::App& app) {
  auto args = std::make_shared<BatchArgs>();
  CLI::App* cmd = app.add_subcommand(
      "batch", "Mesh a cohort: every subject of a CSV manifest, N at once or on Slurm; resumable");
  cmd->add_option("MANIFEST", args->manifest,
                  "CSV with a header: id,surface required; scale, template, image, element_size "
                  "optional (docs/batch.md)")
      ->required();
  cmd->add_option("-o,--output", args->out, "Output folder: OUT/<id>/, summary.csv, report.html")
      ->required();
  cmd->add_option("-j,--jobs", args->jobs, "Subjects meshed at once (each gets cores / N threads)")
      ->capture_default_str()
      ->check(CLI::Range(1, 1024));
  cmd->add_option("--only", args->only,
                  "Mesh only this subject, in this process (what each "
                  "subject process and Slurm task runs)");
  cmd->add_option("--threads", args->threads, "Threads of each subject (default: cores / jobs)")
      ->check(CLI::Range(1, 4096));
  cmd->add_option("--element-size", args->element_size,
                  "Element size of rows without element_size (default: about 8000 hexes)");
  cmd->add_option("--alpha", args->alpha,
                  "CT calibration rho = alpha + beta HU, for rows with an image");
  cmd->add_option("--beta", args->beta, "CT calibration: beta (g/cm^3 per HU)");
  cmd->add_flag("--force", args->force, "Mesh every subject again, up to date or not");
  CLI::Option* collect = cmd->add_flag(
      "--collect", args->collect,
      "Only write summary.csv and report.html from the subjects' results (after a Slurm job)");
  CLI::Option* slurm = cmd->add_flag(
      "--slurm", args->slurm,
      "Submit one Slurm job array (one task a subject not up to date) instead of meshing here");
  slurm->excludes(collect);
  cmd->add_option("--partition", args->slurm_options.partition, "Slurm partition")->needs(slurm);
  cmd->add_option("--time", args->slurm_options.time, "Slurm time limit per task, e.g. 00:30:00")
      ->needs(slurm);
  cmd->add_option("--mem", args->slurm_options.mem, "Slurm memory per task, e.g. 4G")->needs(slurm);
  cmd->add_option("--cpus-per-task", args->slurm_options.cpus_per_task,
                  "Slurm CPUs per task (the subject's threads)")
      ->needs(slurm)
      ->capture_default_str()
      ->check(CLI::Range(1, 4096));
  CLI::Option* wait =
      cmd->add_flag("--wait", args->wait, "Wait for the job array to end, then write the summary")
          ->needs(slurm);
  cmd->add_option("--wait-timeout", args->wait_timeout,
                  "Give up waiting after S seconds (default 0: never)")
      ->needs(wait);
  add_common_flags(*cmd, args->flags);
  cmd->footer(
      "Exit status: 0 if every subject is ok, 1 if one failed, 4 if a mesh is invalid.\n"
      "Example: femesh batch cohort.csv -o out/ --jobs 2");
  cmd->callback([args] {
    const int code = run_batch_command(*args);
    if (code != 0) throw ExitStatus{code};
  });
}

}  // namespace femesh::cli
