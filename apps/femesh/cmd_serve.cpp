// femesh serve [PROJECT | SURFACE] : the editor's server (docs/server.md).
//
// With a surface, a new project is created next to it first (as `project new`
// does: one block around the surface; SURFACE_STEM.femesh.json, never
// overwritten). Then the project is served over HTTP (server/http_server.hpp)
// until SIGINT or SIGTERM: the signals are blocked in every thread and one
// thread waits for them with sigwait, then stops the server, so the stop runs
// as ordinary code, not in a signal handler.
#include <fmt/format.h>
#include <pthread.h>
#include <signal.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <iostream>
#include <thread>

#include "cli_common.hpp"
#include "commands.hpp"
#include "femesh/core/error.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/server/http_server.hpp"
#include "femesh/server/safe_path.hpp"
#include "femesh/surface/read_surface.hpp"
#include "meshing_flags.hpp"

namespace femesh::cli {
namespace {

namespace fs = std::filesystem;

struct ServeArgs {
  std::string input;  // a project file or a surface
  std::string host = "127.0.0.1";
  int port = 8080;
  std::string root;
  std::string web;
  double max_body_mib = 16;
  // A new project from a surface:
  double scale = 1.0;
  MeshingFlags meshing;  // the options table's rows but the O-grid's
  CommonFlags flags;
};

bool is_project_file(const fs::path& p) {
  const std::string name = p.filename().string();
  return name.size() > 5 && name.compare(name.size() - 5, 5, ".json") == 0;
}

// The project for a surface: SURFACE_STEM.femesh.json next to it, created now.
fs::path create_project_for_surface(const ServeArgs& a) {
  const fs::path surface(a.input);
  const fs::path project = surface.parent_path() / (surface.stem().string() + ".femesh.json");
  if (fs::exists(project)) {
    throw InputError(project.string(),
                     "exists; serve it (femesh serve " + project.string() + ") or remove it");
  }
  const MeshSurfaceOptions options = a.meshing.options();
  ProjectFile p = new_project_from_surface(surface, a.scale, options.block, options.seeds);
  if (const nlohmann::json m = a.meshing.given(OptionScope::meshing); !m.empty()) p.meshing = m;
  p.name = part_name_for_surface(*p.surface);
  p.surface = path_for_project(*p.surface, project);
  write_project(project, p);
  return project;
}

std::optional<fs::path> default_web_dir() {
  // The built page beside the executable (build/web), if there is one.
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (ec) return std::nullopt;
  const fs::path web = exe.parent_path() / "web";
  if (fs::exists(web / "index.html", ec)) return web;
  return std::nullopt;
}

void run_serve(const ServeArgs& a) {
  if (a.input.empty()) {
    throw InputError("serve", "give a project file (NAME.femesh.json) or a surface to start one");
  }
  if (!fs::exists(a.input)) throw InputError(a.input, "no such file");
  if (!(a.max_body_mib > 0)) throw InputError("--max-body", "must be positive (MiB)");
  const bool created = !is_project_file(a.input);
  const fs::path project = created ? create_project_for_surface(a) : fs::path(a.input);
  if (created) fmt::print(stderr, "femesh serve: created {}\n", project.string());

  EditorSession session(project, a.root.empty() ? fs::path() : fs::path(a.root));
  HttpServerOptions options;
  options.host = a.host;
  options.port = a.port;
  options.max_body_bytes = static_cast<std::size_t>(a.max_body_mib * 1024 * 1024);
  options.web_dir = a.web.empty() ? default_web_dir() : std::optional<fs::path>(a.web);
  if (!a.flags.quiet && ::isatty(STDERR_FILENO) != 0) {
    options.request_log = [](const std::string& line) {
      fmt::print(stderr, "femesh serve: {}\n", line);
    };
  }

  // Block SIGINT and SIGTERM before any thread starts, so that only the
  // waiting thread below receives them.
  sigset_t signals;
  sigemptyset(&signals);
  sigaddset(&signals, SIGINT);
  sigaddset(&signals, SIGTERM);
  pthread_sigmask(SIG_BLOCK, &signals, nullptr);

  HttpServer server(session, options);
  const std::string rel_project = relative_to_root(session.root(), session.project_path());
  if (a.flags.json) {
    nlohmann::json j = {{"command", "serve"},
                        {"url", server.url()},
                        {"host", a.host},
                        {"port", server.port()},
                        {"project", session.project_path().string()},
                        {"root", session.root().string()},
                        {"created", created}};
    std::cout << j.dump() << std::endl;
  } else {
    fmt::print("femesh serve: {} (project {}, root {})\n", server.url(), rel_project,
               session.root().string());
    std::fflush(stdout);
  }
  if (!is_loopback_host(a.host)) {
    fmt::print(stderr,
               "femesh: warning: listening on {}: anyone who can reach this machine can edit "
               "the project and read files under {}\n",
               a.host, session.root().string());
  }

  std::thread waiter([&server, signals] {
    int received = 0;
    sigwait(&signals, &received);
    server.stop();
  });
  const bool ok = server.run();
  // run() ended: by a signal (the waiter has stopped it), or on its own; wake
  // the waiter in the second case so it can be joined.
  ::kill(::getpid(), SIGTERM);
  waiter.join();
  if (!ok) throw InputError("serve", "the server stopped: it could not accept connections");
  if (!a.flags.quiet) fmt::print(stderr, "femesh serve: stopped; {} is saved\n", rel_project);
}

}  // namespace

void register_serve(CLI::App& app) {
  auto args = std::make_shared<ServeArgs>();
  CLI::App* cmd = app.add_subcommand(
      "serve", "Serve the project editor: a JSON API over HTTP (and the page, once built)");
  cmd->add_option("INPUT", args->input,
                  "Project file NAME.femesh.json, or a surface (.stl .obj .ply .vtk .vtp) to "
                  "start a new project next to it (SURFACE_STEM.femesh.json)");
  cmd->add_option("--port", args->port, "TCP port; 0 picks a free one")->capture_default_str();
  cmd->add_option("--host", args->host,
                  "Address to listen on (a non-loopback one exposes the project to the network)")
      ->capture_default_str();
  cmd->add_option("--root", args->root,
                  "Folder that requests may read and write under (default: the project's)");
  cmd->add_option("--web", args->web,
                  "Folder of the built editor page (default: web/ beside the "
                  "executable, if present; else a built-in page)");
  cmd->add_option("--max-body", args->max_body_mib, "Largest request body, in MiB")
      ->capture_default_str();
  cmd->add_option("--scale", args->scale, "With a surface: multiply its coordinates by S");
  add_new_block_flags(*cmd, args->meshing);  // with a surface: the new project's
  add_common_flags(*cmd, args->flags);
  cmd->footer(
      "Prints the URL to open, then serves until Ctrl-C. Every edit is saved at once.\n"
      "Remote machine: femesh serve p.femesh.json --port 8080, then on your own machine\n"
      "  ssh -N -L 8080:127.0.0.1:8080 HOST   and open http://127.0.0.1:8080/\n"
      "API and security rules: docs/server.md");
  cmd->callback([args] { run_serve(*args); });
}

}  // namespace femesh::cli
