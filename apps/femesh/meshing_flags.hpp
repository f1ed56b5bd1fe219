// The options table (femesh/project/meshing_option_table.hpp) as CLI flags:
// one flag per row, its help and default from the row, and the values given
// on the command line collected as the same JSON object a project file's
// "meshing" holds, to be checked and applied by the library.
#pragma once

#include <CLI/CLI.hpp>
#include <deque>
#include <nlohmann/json.hpp>
#include <span>
#include <string>

#include "femesh/project/meshing_option_table.hpp"

namespace femesh::cli {

class MeshingFlags {
 public:
  // The values given, by key (rows not given are absent); numbers as numbers
  // where the text reads as one, else as text for the table to refuse.
  nlohmann::json given() const;
  // ... of the rows of one scope.
  nlohmann::json given(OptionScope scope) const;
  // The defaults with every value given applied (checked by the table).
  MeshSurfaceOptions options() const;

 private:
  friend void add_meshing_flags(CLI::App&, MeshingFlags&, std::span<const OptionScope>,
                                std::span<const std::string_view>);
  struct Entry {
    const MeshingOption* row = nullptr;
    CLI::Option* option = nullptr;
    bool on = false;   // boolean rows
    std::string text;  // the others
    // --oriented / --axis-aligned: a flag that sets a choice row to a value.
    std::string_view preset;
  };
  std::deque<Entry> entries_;  // stable addresses: CLI11 keeps pointers into them
};

// Adds a flag for every row of `scopes` but those named in `except`.
void add_meshing_flags(CLI::App& app, MeshingFlags& flags, std::span<const OptionScope> scopes,
                       std::span<const std::string_view> except = {});

// The flags of a command that makes a new block around a surface (project
// new, project part add, serve): every row but the O-grid's, which is an edit
// of a project. The block rows shape the block; the meshing rows given are
// stored in the part's "meshing" (MeshingFlags::given(OptionScope::meshing)).
void add_new_block_flags(CLI::App& app, MeshingFlags& flags);

}  // namespace femesh::cli
