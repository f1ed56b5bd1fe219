// What the server tests share: a temporary folder holding a project (of blocks
// only, or around the built-in sample phalanx written as an STL), files read
// as bytes, the edits of every type, and readers of the binary buffers
// written independently of server/mesh_buffers.cpp (from docs/server.md).
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "blocks/block_test_support.hpp"
#include "femesh/project/project_json.hpp"
#include "femesh/io/write_surface_stl.hpp"
#include "femesh/project/build_project.hpp"
#include "femesh/server/api.hpp"
#include "femesh/surface/sample_phalanx.hpp"

namespace femesh::test {

// A fresh folder under the system's temporary folder, removed at the end.
class ServerTempDir {
 public:
  ServerTempDir() {
    std::random_device rd;
    path_ = std::filesystem::temp_directory_path() /
            ("femesh-server-test-" + std::to_string(rd()) + std::to_string(rd()));
    std::filesystem::create_directories(path_ / "root");
    path_ = std::filesystem::canonical(path_);
  }
  ~ServerTempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ServerTempDir(const ServerTempDir&) = delete;
  ServerTempDir& operator=(const ServerTempDir&) = delete;

  // The root the server may use; the folder above it is "outside".
  std::filesystem::path root() const { return path_ / "root"; }
  std::filesystem::path outside() const { return path_; }

 private:
  std::filesystem::path path_;
};

inline std::string read_bytes(const std::filesystem::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two unit blocks side by side (ids 0, 1; vertices 0..11, see block_grid),
// 2 divisions per chain, no surface.
inline std::filesystem::path write_block_project(const std::filesystem::path& dir,
                                                 const std::string& name = "blocks.femesh.json") {
  ProjectFile p;
  p.name = "blocks";
  p.history = History(block_grid(2, 1, 1, 2));
  write_project(dir / name, p);
  return dir / name;
}

// The sample phalanx (40 x 12 x 10 mm, coarse) as bones/phalanx.stl and a
// one-block project around it with elements of about `element_size` mm.
inline std::filesystem::path write_phalanx_project(
    const std::filesystem::path& dir, double element_size = 2.5,
    const std::string& name = "phalanx.femesh.json") {
  std::filesystem::create_directories(dir / "bones");
  const auto stl = dir / "bones" / "phalanx.stl";
  write_surface_stl(stl, make_sample_phalanx({.length = 40.0, .resolution = 32}));
  SeedOptions seeds;
  seeds.element_size = element_size;
  ProjectFile p = new_project_from_surface(stl, 1.0, {.alignment = BlockAlignment::principal}, seeds);
  p.name = "phalanx";
  p.surface = path_for_project(stl, dir / name);
  p.meshing = {{"smooth", 20}, {"interior_smooth", 50}};
  write_project(dir / name, p);
  return dir / name;
}

// One edit of every type, in an order that applies to write_block_project's
// structure (vertices 0..11: block 0 has 0..7, block 1 has 1 8 9 2 5 10 11 6).
inline std::vector<nlohmann::json> edits_of_every_type() {
  using nlohmann::json;
  return {
      json{{"type", "move_vertex"}, {"vertex", 0}, {"by", {-0.1, 0, 0}}},
      json{{"type", "move_vertex"}, {"vertex", 8}, {"to", {2.1, 0, 0}}},
      json{{"type", "move_edge"}, {"edge", {4, 7}}, {"by", {0, 0, 0.1}}},
      json{{"type", "move_face"}, {"block", 1}, {"side", 1}, {"by", {0.1, 0, 0}}},
      json{{"type", "lock_vertex"}, {"vertex", 3}},
      json{{"type", "unlock_vertex"}, {"vertex", 3}},
      json{{"type", "set_divisions"}, {"all", true}, {"count", 3}},
      json{{"type", "set_divisions"}, {"block", 1}, {"axis", 1}, {"element_size", 0.4}},
      json{{"type", "set_grading"}, {"block", 1}, {"axis", 0}, {"ratio", 1.5}},
      json{{"type", "split_block"}, {"block", 0}, {"edge", {0, 1}}, {"t", 0.5}},
      json{{"type", "split_block"}, {"block", 1}, {"axis", 2}},
      json{{"type", "extrude_face"}, {"block", 1}, {"side", 1}, {"distance", 0.5}},
      json{{"type", "mirror"}, {"plane", "y"}, {"offset", -1.0}},
      json{{"type", "delete_block"}, {"block", 0}},
      json{{"type", "ogrid"}, {"blocks", {1}}, {"core", 0.5}},
  };
}

// ---- the binary buffers, read back --------------------------------------

inline std::uint32_t word(const std::string& b, std::size_t i) {
  std::uint32_t w = 0;
  std::memcpy(&w, b.data() + 4 * i, 4);  // the test host is little-endian too
  return w;
}
inline float float_at(const std::string& b, std::size_t byte_offset) {
  float f = 0;
  std::memcpy(&f, b.data() + byte_offset, 4);
  return f;
}

struct ParsedMesh {
  std::uint32_t flags = 0;
  std::vector<float> nodes;             // 3 #N
  std::vector<std::uint32_t> hexes;     // 8 #H
  std::vector<std::int32_t> blocks;     // #H
  std::vector<std::uint32_t> quads;     // 4 #Q
  std::vector<std::uint32_t> quad_hex;  // #Q
};

// Parses an "FMSH" buffer by the documented layout; fails the test if its
// size or header is wrong.
inline ParsedMesh parse_mesh_buffer(const std::string& b) {
  ParsedMesh m;
  EXPECT_GE(b.size(), 32u);
  if (b.size() < 32) return m;
  EXPECT_EQ(b.substr(0, 4), "FMSH");
  EXPECT_EQ(word(b, 1), 1u);
  EXPECT_EQ(word(b, 5), 32u);
  const std::size_t n = word(b, 2), h = word(b, 3), q = word(b, 4);
  m.flags = word(b, 6);
  EXPECT_EQ(b.size(), 32 + 4 * (3 * n + 9 * h + 5 * q));
  if (b.size() != 32 + 4 * (3 * n + 9 * h + 5 * q)) return m;
  std::size_t at = 32;
  auto take = [&](auto& out, std::size_t count) {
    out.resize(count);
    std::memcpy(out.data(), b.data() + at, 4 * count);
    at += 4 * count;
  };
  take(m.nodes, 3 * n);
  take(m.hexes, 8 * h);
  take(m.blocks, h);
  take(m.quads, 4 * q);
  take(m.quad_hex, q);
  return m;
}

// ---- requests through handle_api ------------------------------------------

inline ApiResponse get(EditorSession& s, const std::string& target) {
  return handle_api(s, make_api_request("GET", target));
}
inline ApiResponse post(EditorSession& s, const std::string& target,
                        const nlohmann::json& body = nlohmann::json::object()) {
  return handle_api(s, make_api_request("POST", target, body.dump()));
}
inline ApiResponse put(EditorSession& s, const std::string& target, const nlohmann::json& body) {
  return handle_api(s, make_api_request("PUT", target, body.dump()));
}
// The JSON of a reply (which must be JSON).
inline nlohmann::json body_of(const ApiResponse& r) {
  EXPECT_EQ(r.content_type, "application/json");
  return nlohmann::json::parse(r.body);
}

}  // namespace femesh::test
