// Write speed of the complete FE model writers (.inp, .msh, .vtu, .feb) on a
// structured 10^6-element model: whole-part sets and surface, a fixed node set,
// a pressure, a material and a step, the model a bone deck holds.
//
//   write_model_bench [--cells N] [--repeat R] [--keep DIR]
// N^3 C3D8 elements (default 100: 10^6), R timed writes of each file (default
// 5), median wall time, file size and MB/s (10^6 bytes). --keep leaves the
// files in DIR for bench/meshio_inp_compare.py, which times meshio on the same
// model in the same run. Release builds only: timings of a debug build mean
// nothing.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "femesh/io/write_feb.hpp"
#include "femesh/io/write_inp_model.hpp"
#include "femesh/io/write_model_vtu.hpp"
#include "femesh/io/write_msh.hpp"
#include "femesh/model/add_part.hpp"
#include "support/structured_hex_grid.hpp"

namespace {

using femesh::FeModel;

FeModel bench_model(int n) {
  FeModel m;
  m.heading = "write_model_bench";
  femesh::add_part(m, femesh::test::structured_hex_grid(n, n, n, {.jitter = 0.2, .seed = 3}),
                   {.name = "bone"});
  femesh::NodeSet fixed{"fixed", {}};
  for (femesh::Index i = 0; i < m.num_nodes(); ++i) {
    if (i % (n + 1) == 0) fixed.nodes.push_back(i);  // the x = 0 face
  }
  m.node_sets.push_back(fixed);
  m.materials.push_back({"bone", 17000, 0.3, 1.9e-9});
  m.sections.push_back({"bone_elements", "bone"});
  m.boundaries.push_back({"fixed", 1, 3, 0});
  femesh::Step s;
  s.name = "load";
  s.pressures.push_back({"bone_boundary", 1.0});
  s.output.print_node_sets = {"fixed"};
  m.steps.push_back(s);
  return m;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
}

}  // namespace

int main(int argc, char** argv) {
  int n = 100, repeat = 5;
  std::filesystem::path keep;
  for (int i = 1; i + 1 < argc; i += 2) {
    if (std::strcmp(argv[i], "--cells") == 0) n = std::stoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--repeat") == 0) repeat = std::stoi(argv[i + 1]);
    if (std::strcmp(argv[i], "--keep") == 0) keep = argv[i + 1];
  }
  const FeModel m = bench_model(n);
  const std::filesystem::path dir =
      keep.empty() ? std::filesystem::temp_directory_path() / "femesh_write_model_bench" : keep;
  std::filesystem::create_directories(dir);
  std::printf("model: %d nodes, %d elements, %zu surface faces\n", m.num_nodes(), m.num_elements(),
              m.surfaces[0].faces.size());
  struct Writer {
    const char* name;
    std::function<void(const std::filesystem::path&)> write;
  };
  const std::vector<Writer> writers = {
      {"model.inp", [&](const auto& p) { femesh::write_inp_model(p, m); }},
      {"model.msh", [&](const auto& p) { femesh::write_msh(p, m); }},
      {"model.vtu", [&](const auto& p) { femesh::write_model_vtu(p, m); }},
      {"model.feb", [&](const auto& p) { femesh::write_feb(p, m); }},
  };
  for (const Writer& w : writers) {
    const std::filesystem::path path = dir / w.name;
    std::vector<double> seconds;
    for (int r = 0; r < repeat; ++r) {
      const auto t0 = std::chrono::steady_clock::now();
      w.write(path);
      seconds.push_back(
          std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    }
    const double mb = static_cast<double>(std::filesystem::file_size(path)) / 1e6;
    const double t = median(seconds);
    std::printf("%-10s %8.1f MB  median %.3f s of %d  %7.0f MB/s\n", w.name, mb, t, repeat, mb / t);
    if (keep.empty()) std::filesystem::remove(path);
  }
  return 0;
}
