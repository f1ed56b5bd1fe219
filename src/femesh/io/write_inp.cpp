// Abaqus / CalculiX .inp output of a hex mesh; see write_inp.hpp.
#include "femesh/io/write_inp.hpp"

#include <algorithm>
#include <span>
#include <vector>

#include "femesh/core/error.hpp"
#include "femesh/io/inp_lines.hpp"
#include "femesh/io/text_chunks.hpp"

namespace femesh {
namespace {

static_assert(sizeof(Hex) == 8 * sizeof(Index), "Hex must be 8 packed indices");

void check_mesh(const std::filesystem::path& path, const HexMesh& mesh) {
  const std::string where = path.string();
  if (!mesh.node_on_surface.empty() && mesh.node_on_surface.size() != mesh.nodes.size()) {
    throw InputError(where, "node_on_surface has " + std::to_string(mesh.node_on_surface.size()) +
                                " entries for " + std::to_string(mesh.nodes.size()) + " nodes");
  }
  for (size_t i = 0; i < mesh.nodes.size(); ++i) {
    if (!mesh.nodes[i].allFinite()) {
      throw InputError(where, "node " + std::to_string(i + 1) + " has a non-finite coordinate");
    }
  }
  const Index num_nodes = mesh.num_nodes();
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    for (Index n : mesh.hexes[h]) {
      if (n < 0 || n >= num_nodes) {
        throw InputError(where, "hex " + std::to_string(h + 1) + " refers to node index " +
                                    std::to_string(n) + " outside the " +
                                    std::to_string(num_nodes) + " nodes");
      }
    }
  }
}

std::string heading_line(const std::string& heading) {
  std::string line = "femesh hex mesh";
  if (!heading.empty()) {
    std::string h = heading;
    std::replace_if(
        h.begin(), h.end(), [](char c) { return c == '\n' || c == '\r'; }, ' ');
    line += ": " + h;
  }
  return line;
}

}  // namespace

void write_inp(const std::filesystem::path& path, const HexMesh& mesh,
               const InpWriteOptions& options) {
  check_mesh(path, mesh);

  TextChunks parts;
  parts.push_back("*HEADING\n" + heading_line(options.heading) + "\n** " +
                  std::to_string(mesh.nodes.size()) + " nodes, " +
                  std::to_string(mesh.hexes.size()) + " hexahedra\n*NODE, NSET=NALL\n");
  append_inp_node_lines(parts, mesh.nodes, 1);
  parts.emplace_back("*ELEMENT, TYPE=C3D8, ELSET=EALL\n");
  append_inp_element_lines(
      parts,
      std::span<const Index>(mesh.hexes.empty() ? nullptr : mesh.hexes.data()->data(),
                             8 * mesh.hexes.size()),
      8, 1, 1);

  std::vector<Index> surface_nodes;
  for (size_t i = 0; i < mesh.node_on_surface.size(); ++i) {
    if (mesh.node_on_surface[i] != 0) surface_nodes.push_back(static_cast<Index>(i));
  }
  if (!surface_nodes.empty()) {
    parts.emplace_back("*NSET, NSET=NSURF\n");
    append_inp_id_lines(parts, surface_nodes, 1);
  }
  write_text_chunks(path, parts);
}

}  // namespace femesh
