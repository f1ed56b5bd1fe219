// femesh: from a bone surface to a hexahedral finite element mesh.
// Each command is a thin layer over the library; errors from the library are
// InputErrors, caught here once and printed as one line with exit status 1.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdio>
#include <exception>

#include "commands.hpp"
#include "femesh/core/error.hpp"

int main(int argc, char** argv) {
  CLI::App app{"femesh: hexahedral finite element meshes of bones by the multiblock method"};
  app.require_subcommand(1);
  app.set_version_flag("--version", "femesh 0.1.0");
  femesh::cli::register_mesh(app);
  femesh::cli::register_info(app);
  femesh::cli::register_quality(app);
  femesh::cli::register_demo(app);
  femesh::cli::register_project(app);
  femesh::cli::register_materials(app);
  femesh::cli::register_serve(app);
  femesh::cli::register_batch(app);
  femesh::cli::register_options(app);
  femesh::cli::register_stages(app);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const femesh::cli::UnacceptableMesh& e) {
    fmt::print(stderr, "femesh: {} (exit status {}; --allow-invalid accepts it)\n", e.what(),
               femesh::cli::kExitUnacceptableMesh);
    return femesh::cli::kExitUnacceptableMesh;
  } catch (const femesh::cli::ExitStatus& e) {
    return e.code;
  } catch (const femesh::InputError& e) {
    fmt::print(stderr, "femesh: error: {}\n", e.what());
    return 1;
  } catch (const std::bad_alloc&) {
    fmt::print(stderr, "femesh: error: out of memory\n");
    return 1;
  } catch (const std::exception& e) {
    fmt::print(stderr, "femesh: internal error: {}\n", e.what());
    return 3;
  }
  return 0;
}
