// Is the editor's server interactive? One drag step as the page sends it,
// through handle_api (no sockets): POST /api/edit (move a block vertex, with a
// gesture; the project is autosaved) -> POST /api/build -> GET /api/mesh (the
// binary buffer), on the built-in sample phalanx (no data files) meshed with
// ~10^4 and ~10^5 hexes, as a draft (optimization skipped, what the page asks
// for while dragging) and in full. Target (issue 7): a 10^5-hex rebuild shown
// within about 1 s of the edit. Run with --benchmark_repetitions for medians.
// Figures: docs/server.md.
#include <benchmark/benchmark.h>

#include <chrono>
#include <filesystem>
#include <memory>
#include <random>
#include <stdexcept>

#include "femesh/project/project_json.hpp"
#include "femesh/io/write_surface_stl.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/server/api.hpp"
#include "femesh/surface/sample_phalanx.hpp"

namespace {

using namespace femesh;
namespace fs = std::filesystem;
using nlohmann::json;

// A temporary folder with the sample phalanx and a one-block project around it.
class BenchProject {
 public:
  explicit BenchProject(double element_size) {
    std::random_device rd;
    dir_ = fs::temp_directory_path() / ("femesh-serve-bench-" + std::to_string(rd()));
    fs::create_directories(dir_);
    const fs::path stl = dir_ / "phalanx.stl";
    write_surface_stl(stl, make_sample_phalanx({.length = 40.0, .resolution = 128}));
    SeedOptions seeds;
    seeds.element_size = element_size;
    ProjectFile p = new_project_from_surface(stl, 1.0, {.alignment = BlockAlignment::principal}, seeds);
    p.surface = "phalanx.stl";
    write_project(dir_ / "phalanx.femesh.json", p);
    session_ = std::make_unique<EditorSession>(dir_ / "phalanx.femesh.json");
  }
  ~BenchProject() {
    session_.reset();
    std::error_code ec;
    fs::remove_all(dir_, ec);
  }
  EditorSession& session() { return *session_; }

 private:
  fs::path dir_;
  std::unique_ptr<EditorSession> session_;
};

constexpr double kElementSizes[] = {0.8, 0.37};  // ~10^4 and ~10^5 hexes

BenchProject& project(int size_index) {
  static std::unique_ptr<BenchProject> projects[2];
  if (!projects[size_index])
    projects[size_index] = std::make_unique<BenchProject>(kElementSizes[size_index]);
  return *projects[size_index];
}

ApiResponse call(EditorSession& s, const std::string& method, const std::string& target,
                 const json& body = {}) {
  ApiResponse r =
      handle_api(s, make_api_request(method, target, body.is_null() ? "" : body.dump()));
  if (r.status != 200) throw std::runtime_error(target + ": " + r.body);
  return r;
}

// Arguments: the size (0: ~10^4, 1: ~10^5 hexes) and draft (1) or full (0).
void edit_build_mesh(benchmark::State& state) {
  EditorSession& s = project(static_cast<int>(state.range(0))).session();
  const bool draft = state.range(1) != 0;
  std::size_t bytes = 0;
  double hexes = 0, edit_s = 0, build_s = 0;
  for (auto _ : state) {
    // A small step the same way each time: every structure is new, so the
    // build cache never answers (back and forth would find both in it).
    const json edit = {
        {"type", "move_vertex"}, {"vertex", 0}, {"by", {0.002, 0, 0}}, {"gesture", "drag"}};
    const auto t0 = std::chrono::steady_clock::now();
    call(s, "POST", "/api/edit", edit);
    const auto t1 = std::chrono::steady_clock::now();
    const json built = json::parse(call(s, "POST", "/api/build", {{"draft", draft}}).body);
    if (built["cached"].get<bool>()) throw std::runtime_error("a cached build was measured");
    const auto t2 = std::chrono::steady_clock::now();
    const ApiResponse mesh = call(s, "GET", draft ? "/api/mesh?draft=1" : "/api/mesh");
    bytes = mesh.body.size();
    hexes = built["mesh"]["hexes"].get<double>();
    edit_s += std::chrono::duration<double>(t1 - t0).count();
    build_s += std::chrono::duration<double>(t2 - t1).count();
    benchmark::DoNotOptimize(mesh.body.data());
  }
  state.counters["hexes"] = hexes;
  state.counters["MB"] = static_cast<double>(bytes) / 1e6;
  state.counters["edit_ms"] = 1e3 * edit_s / static_cast<double>(state.iterations());
  state.counters["build_ms"] = 1e3 * build_s / static_cast<double>(state.iterations());
}
BENCHMARK(edit_build_mesh)
    ->ArgsProduct({{0, 1}, {1, 0}})
    ->ArgNames({"size", "draft"})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()  // wall time: the build runs on TBB threads
    ->Iterations(3);

// The edit alone: check, history, autosave (atomic write) and the reply.
void edit_only(benchmark::State& state) {
  EditorSession& s = project(0).session();
  double step = 0.05;
  for (auto _ : state) {
    call(s, "POST", "/api/edit",
         {{"type", "move_vertex"}, {"vertex", 0}, {"by", {step, 0, 0}}, {"gesture", "drag"}});
    step = -step;
  }
}
BENCHMARK(edit_only)->Unit(benchmark::kMillisecond)->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
