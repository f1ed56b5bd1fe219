// Abaqus / CalculiX .inp output of a hex mesh; see write_inp.hpp.
#include "femesh/io/write_inp.hpp"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <vector>

#include "femesh/core/atomic_write.hpp"
#include "femesh/core/error.hpp"
#include "femesh/io/format_inp_number.hpp"

namespace femesh {
namespace {

constexpr size_t kChunk = 32768;        // nodes or hexes formatted by one task
constexpr size_t kEntriesPerLine = 16;  // of a *NSET data line

void append_int(std::string& out, std::int64_t v) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof(buf), v);
  out.append(buf, r.ptr);
}

void append_number(std::string& out, double x) {
  char buf[kInpMaxNumberChars];
  out.append(buf, format_inp_number(x, buf));
}

// Formats items [0, count) in parallel chunks; format(out, first, last) appends
// the lines of items [first, last) to out.
template <class Format>
std::vector<std::string> format_in_chunks(size_t count, size_t bytes_per_item, Format&& format) {
  std::vector<std::string> chunks((count + kChunk - 1) / kChunk);
  tbb::parallel_for(size_t{0}, chunks.size(), [&](size_t c) {
    const size_t first = c * kChunk, last = std::min(count, first + kChunk);
    chunks[c].reserve((last - first) * bytes_per_item);
    format(chunks[c], first, last);
  });
  return chunks;
}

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

  std::vector<std::string> parts;
  std::string head = "*HEADING\n" + heading_line(options.heading) + "\n** " +
                     std::to_string(mesh.nodes.size()) + " nodes, " +
                     std::to_string(mesh.hexes.size()) + " hexahedra\n*NODE, NSET=NALL\n";
  parts.push_back(std::move(head));

  std::vector<std::string> node_chunks =
      format_in_chunks(mesh.nodes.size(), 72, [&](std::string& out, size_t first, size_t last) {
        for (size_t i = first; i < last; ++i) {
          append_int(out, static_cast<std::int64_t>(i) + 1);
          for (int d = 0; d < 3; ++d) {
            out += ',';
            append_number(out, mesh.nodes[i][d]);
          }
          out += '\n';
        }
      });
  for (auto& c : node_chunks) parts.push_back(std::move(c));

  parts.emplace_back("*ELEMENT, TYPE=C3D8, ELSET=EALL\n");
  std::vector<std::string> hex_chunks =
      format_in_chunks(mesh.hexes.size(), 72, [&](std::string& out, size_t first, size_t last) {
        for (size_t h = first; h < last; ++h) {
          append_int(out, static_cast<std::int64_t>(h) + 1);
          for (Index n : mesh.hexes[h]) {
            out += ',';
            append_int(out, static_cast<std::int64_t>(n) + 1);
          }
          out += '\n';
        }
      });
  for (auto& c : hex_chunks) parts.push_back(std::move(c));

  if (std::any_of(mesh.node_on_surface.begin(), mesh.node_on_surface.end(),
                  [](std::uint8_t s) { return s != 0; })) {
    std::string nset = "*NSET, NSET=NSURF\n";
    size_t on_line = 0;
    for (size_t i = 0; i < mesh.node_on_surface.size(); ++i) {
      if (mesh.node_on_surface[i] == 0) continue;
      if (on_line == kEntriesPerLine) {
        nset += '\n';
        on_line = 0;
      }
      if (on_line > 0) nset += ',';
      append_int(nset, static_cast<std::int64_t>(i) + 1);
      ++on_line;
    }
    nset += '\n';
    parts.push_back(std::move(nset));
  }

  // The parts go to the file one after another: no second copy of the text.
  write_atomically(path, [&](const std::filesystem::path& temp) {
    std::FILE* f = std::fopen(temp.c_str(), "wb");
    if (f == nullptr) {
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(errno));
    }
    bool ok = true;
    for (const std::string& p : parts) {
      if (ok && std::fwrite(p.data(), 1, p.size(), f) != p.size()) ok = false;
    }
    ok = std::fflush(f) == 0 && ok;
    const int saved_errno = errno;
    ok = std::fclose(f) == 0 && ok;
    if (!ok)
      throw InputError(path.string(), std::string("cannot write: ") + std::strerror(saved_errno));
  });
}

}  // namespace femesh
