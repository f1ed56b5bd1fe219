// libFuzzer target: the raw-appended .vtu reader (io/read_vtu_appended.hpp)
// on a file of the fuzzer's bytes, by itself (not VTK's reader, to which it
// leaves every other layout). It may return nullopt (not its layout: VTK's
// job) or refuse the file (InputError); a mesh it returns must be sound, or
// the target aborts: every hex's nodes inside the nodes, every coordinate
// finite, and the per-hex and per-node arrays empty or of the mesh's size.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <optional>

#include "femesh/core/error.hpp"
#include "femesh/io/read_vtu_appended.hpp"
#include "fuzz_input_file.hpp"

namespace {

[[noreturn]] void unsound(const char* what) {
  std::fprintf(stderr, "fuzz_vtu_appended: unsound mesh: %s\n", what);
  std::abort();
}

void check_sound(const femesh::HexMesh& m) {
  const auto n = static_cast<femesh::Index>(m.nodes.size());
  for (const femesh::Hex& h : m.hexes)
    for (femesh::Index v : h)
      if (v < 0 || v >= n) unsound("a node index outside the nodes");
  for (const femesh::Vec3& x : m.nodes)
    if (!x.allFinite()) unsound("a coordinate that is not finite");
  if (!m.hex_block.empty() && m.hex_block.size() != m.hexes.size()) unsound("hex_block's size");
  if (!m.hex_ijk.empty() && m.hex_ijk.size() != m.hexes.size()) unsound("hex_ijk's size");
  if (!m.node_on_surface.empty() && m.node_on_surface.size() != m.nodes.size())
    unsound("node_on_surface's size");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    const std::optional<femesh::HexMeshReadResult> r =
        femesh::read_vtu_appended(femesh::fuzz::input_file("input.vtu", data, size));
    if (r) check_sound(r->mesh);
  } catch (const femesh::InputError&) {
    // refused, as it should be
  }
  return 0;
}
