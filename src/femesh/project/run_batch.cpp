// See run_batch.hpp.
#include "femesh/project/run_batch.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <fstream>
#include <map>
#include <thread>

#include "femesh/core/error.hpp"
#include "femesh/project/run_command.hpp"

namespace femesh {

namespace fs = std::filesystem;

namespace {

// The last non-empty line of a text file, or "".
std::string last_line(const fs::path& p) {
  std::ifstream in(p);
  std::string line, last;
  while (std::getline(in, line)) {
    if (!line.empty()) last = line;
  }
  return last;
}

}  // namespace

int threads_per_subject(int jobs) {
  const int cores = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  return std::max(1, cores / std::max(1, jobs));
}

std::vector<const BatchSubject*> pending_subjects(const BatchManifest& manifest,
                                                  const BatchMeshOptions& mesh_options,
                                                  const fs::path& out) {
  std::vector<const BatchSubject*> p;
  for (const BatchSubject& s : manifest.subjects) {
    if (!subject_up_to_date(s, mesh_options, out)) p.push_back(&s);
  }
  return p;
}

std::vector<SubjectResult> run_batch_local(const BatchManifest& manifest,
                                           const BatchMeshOptions& mesh_options,
                                           const fs::path& out, const LocalBatchOptions& options) {
  const int jobs = std::max(1, options.jobs);
  const int threads =
      options.threads_per_job > 0 ? options.threads_per_job : threads_per_subject(jobs);
  const fs::path exe = options.executable.empty() ? current_executable() : options.executable;
  std::vector<SubjectResult> results(manifest.subjects.size());
  BatchProgress progress;
  progress.total = static_cast<int>(manifest.subjects.size());
  auto count = [&](const SubjectResult& r) {
    ++progress.finished;
    if (r.skipped) ++progress.skipped;
    switch (r.status) {
      case SubjectStatus::ok:
        ++progress.ok;
        break;
      case SubjectStatus::invalid:
        ++progress.invalid;
        break;
      case SubjectStatus::failed:
        ++progress.failed;
        break;
    }
    progress.last = &r;
    if (options.progress) options.progress(progress);
    progress.last = nullptr;
  };

  std::vector<std::size_t> queue;
  for (std::size_t i = 0; i < manifest.subjects.size(); ++i) {
    const BatchSubject& s = manifest.subjects[i];
    if (options.force) {
      std::error_code ec;
      fs::remove(subject_file(out, s.id, ".hash"), ec);
    }
    if (subject_up_to_date(s, mesh_options, out)) {
      results[i] = read_subject_result(out, s.id);
      results[i].skipped = true;
      count(results[i]);
    } else {
      queue.push_back(i);
    }
  }

  std::map<int, std::size_t> running;  // pid -> subject
  std::size_t next = 0;
  auto running_ids = [&] {
    std::vector<std::string> ids;
    for (const auto& [pid, i] : running) ids.push_back(manifest.subjects[i].id);
    return ids;
  };
  while (next < queue.size() || !running.empty()) {
    while (next < queue.size() && static_cast<int>(running.size()) < jobs) {
      const std::size_t i = queue[next++];
      const BatchSubject& s = manifest.subjects[i];
      std::error_code ec;
      fs::create_directories(subject_dir(out, s.id), ec);
      std::vector<std::string> argv = {
          exe.string(), "batch",     manifest.path.string(),  "-o",     out.string(), "--only",
          s.id,         "--threads", std::to_string(threads), "--quiet"};
      argv.insert(argv.end(), options.child_args.begin(), options.child_args.end());
      const fs::path log = subject_file(out, s.id, ".log");
      fs::remove(log, ec);
      try {
        running[spawn_process(argv, log)] = i;
      } catch (const InputError& e) {
        results[i].id = s.id;
        results[i].status = SubjectStatus::failed;
        results[i].message = e.what();
        count(results[i]);
        continue;
      }
      progress.running = running_ids();
      if (options.progress) options.progress(progress);
    }
    if (running.empty()) continue;
    const auto child = wait_any_child();
    if (!child) break;
    const auto it = running.find(child->first);
    if (it == running.end()) continue;
    const std::size_t i = it->second;
    running.erase(it);
    progress.running = running_ids();
    const BatchSubject& s = manifest.subjects[i];
    // The subject process exits 0 (ok), 1 (failed) or 2 (invalid) once its
    // report is written; anything else, or no report, is a crash.
    const int code = child->second;
    const fs::path log = subject_file(out, s.id, ".log");
    const bool reported = fs::exists(subject_file(out, s.id, ".json"));
    if ((code == 0 || code == 1 || code == 2) && reported) {
      results[i] = read_subject_result(out, s.id);
    } else {
      results[i] = SubjectResult{};
      results[i].id = s.id;
      results[i].status = SubjectStatus::failed;
      const std::string last = last_line(log);
      results[i].message =
          code > 128     ? fmt::format("the subject's process was killed by signal {}; see {}",
                                       code - 128, log.string())
          : last.empty() ? fmt::format("the subject's process exited with status {}; see {}", code,
                                       log.string())
                         : last;
    }
    count(results[i]);
  }
  return results;
}

}  // namespace femesh
