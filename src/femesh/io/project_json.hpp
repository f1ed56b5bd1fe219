// The project file NAME.femesh.json: surface, scale, block structure, meshing
// options and edit history, in a versioned schema (docs/project_file.md).
//
// read_project throws InputError whose where() is "FILE#/json/pointer" for a
// malformed or missing field, and names the version for an unknown
// "femesh_project_version". write_project writes atomically (a failed write
// leaves the old file untouched). The surface path is stored as given
// (resolving it, e.g. relative to the project file, is the caller's job);
// `meshing` is passed through unread.
#pragma once

#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "femesh/blocks/history.hpp"

namespace femesh {

inline constexpr int kProjectVersion = 1;

struct ProjectFile {
  std::optional<std::string> surface;  // path of the bone surface; none: mesh blocks as they stand
  double scale = 1.0;                  // surface coordinates are multiplied by this (> 0)
  History history;                     // history.current() is the block structure
  nlohmann::json meshing = nlohmann::json::object();  // meshing options, passed through

  const BlockStructure& blocks() const { return history.current(); }
  bool operator==(const ProjectFile&) const = default;
};

nlohmann::json to_json(const ProjectFile& p);
// `where` names the source in errors (a file path); "" for none.
ProjectFile project_from_json(const nlohmann::json& j, const std::string& where = "");

ProjectFile read_project(const std::filesystem::path& path);
void write_project(const std::filesystem::path& path, const ProjectFile& p);

}  // namespace femesh
