#include "meshing_flags.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>

namespace femesh::cli {
namespace {

// The text as a number if all of it reads as one (so "2e7" is 20000000).
nlohmann::json number_or_text(const std::string& text) {
  if (text.empty()) return text;
  errno = 0;
  char* end = nullptr;
  const double d = std::strtod(text.c_str(), &end);
  if (end != text.c_str() + text.size() || errno == ERANGE) return text;
  // The range first: converting NaN, inf or 1e300 to an integer is undefined
  // (UBSan, make sanitize: "--smooth nan").
  if (std::abs(d) < 9e15 && d == std::trunc(d)) {
    return static_cast<std::int64_t>(d);
  }
  return d;
}

std::string with_default(const MeshingOption& row) {
  const nlohmann::json d = row.get(MeshSurfaceOptions{});
  if (d.is_null()) return std::string(row.help);
  return fmt::format("{} (default: {})", row.help, d.is_string() ? d.get<std::string>() : d.dump());
}

}  // namespace

nlohmann::json MeshingFlags::given(OptionScope scope) const {
  nlohmann::json j = nlohmann::json::object();
  const nlohmann::json all = given();  // items() must not outlive it
  for (const auto& [key, v] : all.items()) {
    if (find_meshing_option(key)->scope == scope) j[key] = v;
  }
  return j;
}

MeshSurfaceOptions MeshingFlags::options() const {
  MeshSurfaceOptions o;
  apply_meshing_options(given(), o, kAllScopes, "");
  return o;
}

nlohmann::json MeshingFlags::given() const {
  nlohmann::json j = nlohmann::json::object();
  for (const Entry& e : entries_) {
    if (e.option->count() == 0) continue;
    const std::string key(e.row->key);
    if (!e.preset.empty()) {
      j[key] = std::string(e.preset);
    } else if (e.row->type == OptionType::boolean) {
      j[key] = e.on;
    } else if (e.row->type == OptionType::integer || e.row->type == OptionType::number) {
      j[key] = number_or_text(e.text);
    } else {
      j[key] = e.text;
    }
  }
  return j;
}

void add_meshing_flags(CLI::App& app, MeshingFlags& flags, std::span<const OptionScope> scopes,
                       std::span<const std::string_view> except) {
  for (const MeshingOption& row : meshing_option_table()) {
    if (std::ranges::find(scopes, row.scope) == scopes.end()) continue;
    if (std::ranges::find(except, row.key) != except.end()) continue;
    MeshingFlags::Entry& e = flags.entries_.emplace_back();
    e.row = &row;
    std::string names = meshing_option_flag(row);
    for (std::string_view a : row.aliases) names += "," + std::string(a);
    if (row.type == OptionType::boolean) {
      names += ",!--no-" + meshing_option_flag(row).substr(2);
      for (std::string_view a : row.aliases) names += ",!--no-" + std::string(a.substr(2));
      e.option = app.add_flag(names, e.on, with_default(row));
      continue;
    }
    e.option = app.add_option(names, e.text, with_default(row));
    if (!row.value_name.empty()) e.option->type_name(std::string(row.value_name));
    if (row.type == OptionType::choice) {
      std::string choices;
      for (std::string_view c : row.choices)
        choices += (choices.empty() ? "" : "|") + std::string(c);
      e.option->type_name(choices);
    }
    if (row.key == "alignment") {
      // The two boxes by name, as before the table: --oriented, --axis-aligned.
      CLI::Option* choice = e.option;
      for (auto [flag, value, help] :
           {std::tuple{"--oriented", "principal",
                       "Align the block with the surface's principal axes"},
            std::tuple{"--axis-aligned", "axes",
                       "Align the block with x, y, z (the bounding box)"}}) {
        MeshingFlags::Entry& p = flags.entries_.emplace_back();
        p.row = &row;
        p.preset = value;
        p.option = app.add_flag(flag, p.on, help);
        p.option->excludes(choice);
        for (MeshingFlags::Entry& other : flags.entries_) {
          if (&other != &p && !other.preset.empty()) p.option->excludes(other.option);
        }
      }
    }
  }
}

void add_new_block_flags(CLI::App& app, MeshingFlags& flags) {
  static constexpr std::string_view kEdits[] = {"ogrid", "ogrid_core", "ogrid_axis"};
  add_meshing_flags(app, flags, kAllScopes, kEdits);
}

}  // namespace femesh::cli
