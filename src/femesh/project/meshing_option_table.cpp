// See meshing_option_table.hpp. The rows are data; the three functions at the
// end (apply, echo, Markdown) are the only code that walks them.
#include "femesh/project/meshing_option_table.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "femesh/core/error.hpp"

namespace femesh {
namespace {

using nlohmann::json;
constexpr double kInf = std::numeric_limits<double>::infinity();

int as_int(const json& v) { return static_cast<int>(v.get<std::int64_t>()); }

// Rows of the O-grid need it on (the table is applied in its order, so
// `ogrid` comes first).
OGrid& needs_ogrid(MeshSurfaceOptions& o, std::string_view key) {
  if (!o.ogrid) throw InputError(std::string(key), "needs ogrid");
  return *o.ogrid;
}

const std::vector<MeshingOption>& rows() {
  static const std::vector<MeshingOption> table = {
      // --- the automatic block (femesh mesh, femesh project new)
      {.key = "divisions",
       .type = OptionType::text,
       .scope = OptionScope::block,
       .help = "Elements per block axis: N or I,J,K (exclusive of element_size); where "
               "--method auto takes the grid, as many cubes in the surface's volume",
       .value_name = "N|I,J,K",
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.seeds.divisions = parse_divisions(v.get<std::string>()); },
       .get = [](const MeshSurfaceOptions& o) -> json {
         if (!o.seeds.divisions) return nullptr;
         const Divisions& d = *o.seeds.divisions;
         return fmt::format("{},{},{}", d[0], d[1], d[2]);
       }},
      {.key = "element_size",
       .type = OptionType::number,
       .scope = OptionScope::block,
       .help = "Target element size H (surface units): each block axis gets ceil(length / H) "
               "elements. Neither this nor divisions: the size that gives about 8000 hexes",
       .value_name = "H",
       .min = 0,
       .max = kInf,
       .set = [](MeshSurfaceOptions& o, const json& v) { o.seeds.element_size = v.get<double>(); },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.seeds.element_size ? json(*o.seeds.element_size) : json(nullptr);
       }},
      {.key = "max_elements",
       .type = OptionType::integer,
       .scope = OptionScope::block,
       .help = "Refuse, before meshing, a mesh of more hexes than this (the O-grid's blocks and "
               "the boundary layer counted)",
       .value_name = "N",
       .min = 1,
       .max = 1e12,
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.seeds.max_hexes = v.get<std::int64_t>(); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.seeds.max_hexes; }},
      {.key = "alignment",
       .type = OptionType::choice,
       .scope = OptionScope::block,
       .help = "The automatic block: the tighter of the bounding box and the principal-axes box, "
               "the principal axes (--oriented) or x, y, z (--axis-aligned)",
       .choices = {"tighter", "principal", "axes"},
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             const std::string s = v.get<std::string>();
             o.block.alignment = s == "principal" ? BlockAlignment::principal
                                 : s == "axes"    ? BlockAlignment::axes
                                                  : BlockAlignment::tighter;
           },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return alignment_name(o.block.alignment);
       }},
      {.key = "padding",
       .type = OptionType::number,
       .scope = OptionScope::block,
       .help = "Grow the block by P on every side (surface units)",
       .value_name = "P",
       .min = 0,
       .max = kInf,
       .min_allowed = true,
       .set = [](MeshSurfaceOptions& o, const json& v) { o.block.padding = v.get<double>(); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.block.padding; }},
      {.key = "ogrid",
       .type = OptionType::boolean,
       .scope = OptionScope::block,
       .help = "Mesh an O-grid of the block: a core and a layer of 6 blocks, so no block edge "
               "lies on the surface",
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             if (v.get<bool>()) {
               if (!o.ogrid) o.ogrid = OGrid{};
               // --ogrid is --method ogrid (a later method row may still say otherwise).
               if (o.method != MeshMethod::grid) o.method = MeshMethod::ogrid;
             } else {
               o.ogrid.reset();
             }
           },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.ogrid.has_value(); }},
      {.key = "ogrid_core",
       .type = OptionType::number,
       .scope = OptionScope::block,
       .help = "The O-grid's core as a fraction of the block, in (0, 1)",
       .value_name = "F",
       .min = 0,
       .max = 1,
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { needs_ogrid(o, "ogrid_core").core = v.get<double>(); },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.ogrid ? o.ogrid->core : OGrid{}.core;
       }},
      {.key = "ogrid_axis",
       .type = OptionType::choice,
       .scope = OptionScope::block,
       .help = "Leave the O-grid's faces normal to block axis u, v or w open (a 5-block "
               "butterfly)",
       .choices = {"u", "v", "w"},
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             needs_ogrid(o, "ogrid_axis").axis = v.get<std::string>()[0] - 'u';
           },
       .get = [](const MeshSurfaceOptions& o) -> json {
         if (!o.ogrid || !o.ogrid->axis) return nullptr;
         return std::string(1, static_cast<char>('u' + *o.ogrid->axis));
       }},
      // --- the pipeline (femesh mesh, a project's "meshing")
      {.key = "method",
       .type = OptionType::choice,
       .scope = OptionScope::meshing,
       .help = "Mesher: auto (femesh mesh's default: the block where its mesh is valid, keeps "
               "the topology and lies within 1 % of the diagonal, else the grid; a block whose "
               "projection already lies further off is left before any repair), block, ogrid, "
               "or grid (an overlay grid of cubes, projected and pillowed: any genus, no blocks; "
               "docs/grid_method.md). A project's part takes block or grid",
       .choices = {"auto", "block", "ogrid", "grid"},
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.method = *mesh_method_from_name(v.get<std::string>()); },
       .get = [](const MeshSurfaceOptions& o) -> json { return mesh_method_name(o.method); }},
      {.key = "grid_element_size",
       .type = OptionType::number,
       .scope = OptionScope::meshing,
       .help = "The grid method's cell size H (surface units; default: element_size if given, "
               "else (auto) as many cells as the divisions if given, else about 8000 cells "
               "inside the surface, the thinnest part 2 across)",
       .value_name = "H",
       .min = 0,
       .max = kInf,
       .set = [](MeshSurfaceOptions& o, const json& v) { o.grid_element_size = v.get<double>(); },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.grid_element_size > 0 ? json(o.grid_element_size) : json(nullptr);
       }},
      {.key = "smooth",
       .type = OptionType::integer,
       .scope = OptionScope::meshing,
       .help = "At most N smoothing sweeps of the surface nodes (0: projection only)",
       .value_name = "N",
       .min = 0,
       .max = 1e6,
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.meshing.mesh.smooth.iterations = as_int(v); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.meshing.mesh.smooth.iterations; }},
      {.key = "interior",
       .type = OptionType::choice,
       .scope = OptionScope::meshing,
       .help = "Interior nodes: elliptic (harmonic, then Winslow), harmonic (converged "
               "Laplacian) or transfinite (as interpolated)",
       .choices = {"elliptic", "harmonic", "transfinite"},
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             o.meshing.mesh.interior_method = *interior_method_from_name(v.get<std::string>());
           },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return interior_method_name(o.meshing.mesh.interior_method);
       }},
      {.key = "interior_smooth",
       .type = OptionType::integer,
       .scope = OptionScope::meshing,
       .help = "At most N iterations of the interior's harmonic solve (0: transfinite only)",
       .value_name = "N",
       .min = 0,
       .max = 1e6,
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.meshing.mesh.interior.max_iterations = as_int(v); },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.meshing.mesh.interior.max_iterations;
       }},
      {.key = "projection",
       .type = OptionType::choice,
       .scope = OptionScope::meshing,
       .help = "How the block's outer nodes first reach the surface: closest (point), or lines "
               "(along the grid lines: an O-grid's radial lines from the core)",
       .choices = {"closest", "lines"},
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             o.meshing.mesh.projection = v.get<std::string>() == "lines"
                                             ? Projection::along_grid_lines
                                             : Projection::closest_point;
           },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.meshing.mesh.projection == Projection::along_grid_lines ? "lines" : "closest";
       }},
      {.key = "untangle",
       .type = OptionType::boolean,
       .scope = OptionScope::meshing,
       .help = "Repair folded hexes by moving their nodes (surface nodes stay on the surface)",
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             o.meshing.untangle.max_sweeps = v.get<bool>() ? UntangleOptions{}.max_sweeps : 0;
           },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.meshing.untangle.max_sweeps > 0;
       }},
      {.key = "optimize",
       .type = OptionType::boolean,
       .scope = OptionScope::meshing,
       .help = "Untangle, then improve the worst hexes, by a barrier energy minimised over whole "
               "regions (feature edges stay unless a hex needs them to move)",
       .set = [](MeshSurfaceOptions& o, const json& v) { o.meshing.optimize = v.get<bool>(); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.meshing.optimize; }},
      {.key = "boundary_layer",
       .type = OptionType::boolean,
       .scope = OptionScope::meshing,
       .help = "Once optimized, insert one layer of hexes along the whole surface (pillowing), "
               "so that no hex has two faces on it, and untangle and optimize again",
       .aliases = {"--pillow"},
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.meshing.boundary_layer = v.get<bool>(); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.meshing.boundary_layer; }},
      {.key = "guarded_smooth",
       .type = OptionType::integer,
       .scope = OptionScope::meshing,
       .help = "Sweeps of quality-guarded smoothing of the finished mesh (a move is kept only if "
               "it does not lower the local minimum scaled Jacobian)",
       .value_name = "N",
       .min = 0,
       .max = 1e6,
       .set = [](MeshSurfaceOptions& o, const json& v) { o.meshing.guarded.sweeps = as_int(v); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.meshing.guarded.sweeps; }},
      {.key = "restore_validity",
       .type = OptionType::boolean,
       .scope = OptionScope::meshing,
       .help = "If hexes are still invalid, let their boundary nodes leave the surface as little "
               "as makes them valid (a warning says how far)",
       .set = [](MeshSurfaceOptions& o,
                 const json& v) { o.meshing.restore_validity = v.get<bool>(); },
       .get = [](const MeshSurfaceOptions& o) -> json { return o.meshing.restore_validity; }},
      {.key = "fallback",
       .type = OptionType::boolean,
       .scope = OptionScope::meshing,
       .help = "If hexes are still invalid, mesh once more with the surface quads' worst angles "
               "opened first; then, if hexes are still invalid or the worst is below scaled "
               "Jacobian 0.1, once more with the other interior; each kept only if better "
               "(fewer invalid hexes, then a higher minimum scaled Jacobian, then a smaller "
               "volume error) and each costs one more build, only where it runs",
       .set =
           [](MeshSurfaceOptions& o, const json& v) {
             const bool on = v.get<bool>();
             o.meshing.fallback_surface_quads.sweeps = on ? SurfaceQuadOptions{}.sweeps : 0;
             o.meshing.fallback_interior = on;
           },
       .get = [](const MeshSurfaceOptions& o) -> json {
         return o.meshing.fallback_surface_quads.sweeps > 0 || o.meshing.fallback_interior;
       }},
  };
  return table;
}

std::string type_name(const MeshingOption& r) {
  switch (r.type) {
    case OptionType::boolean:
      return "true or false";
    case OptionType::integer:
      return fmt::format("an integer in {}..{}", static_cast<std::int64_t>(r.min),
                         static_cast<std::int64_t>(r.max));
    case OptionType::number:
      return r.max == kInf
                 ? fmt::format("a number {} {}", r.min_allowed ? ">=" : ">", r.min)
                 : fmt::format("a number in {}{}, {})", r.min_allowed ? "[" : "(", r.min, r.max);
    case OptionType::choice: {
      std::string s = "one of";
      for (std::string_view c : r.choices) s += fmt::format(" {}", c);
      return s;
    }
    case OptionType::text:
      return "text";
  }
  return "";
}

// Whether `v` has the row's type and lies within its bounds. Integers may be
// written as exact floating-point numbers ("2e7", as the README writes them).
// Numbers are open intervals, closed at min where the row allows it.
bool value_fits(const MeshingOption& r, const json& v) {
  switch (r.type) {
    case OptionType::boolean:
      return v.is_boolean();
    case OptionType::integer: {
      if (!v.is_number()) return false;
      const double d = v.get<double>();
      return std::isfinite(d) && d == std::floor(d) && d >= r.min && d <= r.max;
    }
    case OptionType::number: {
      if (!v.is_number()) return false;
      const double d = v.get<double>();
      return std::isfinite(d) && (d > r.min || (r.min_allowed && d == r.min)) && d < r.max;
    }
    case OptionType::choice:
      return v.is_string() && std::ranges::find(r.choices, v.get<std::string>()) != r.choices.end();
    case OptionType::text:
      return v.is_string() && !v.get<std::string>().empty();
  }
  return false;
}

bool in_scopes(const MeshingOption& r, std::span<const OptionScope> scopes) {
  return std::ranges::find(scopes, r.scope) != scopes.end();
}

std::string name_of(const MeshingOption& r, const std::string& where) {
  return where.empty() ? meshing_option_flag(r) : where + "/" + std::string(r.key);
}

std::string valid_keys(std::span<const OptionScope> scopes, bool flags) {
  std::string s;
  for (const MeshingOption& r : rows()) {
    if (!in_scopes(r, scopes)) continue;
    if (!s.empty()) s += ", ";
    s += flags ? meshing_option_flag(r) : std::string(r.key);
  }
  return s;
}

}  // namespace

std::span<const MeshingOption> meshing_option_table() { return rows(); }

const MeshingOption* find_meshing_option(std::string_view key) {
  for (const MeshingOption& r : rows()) {
    if (r.key == key) return &r;
  }
  return nullptr;
}

std::string meshing_option_flag(const MeshingOption& row) {
  std::string flag = "--" + std::string(row.key);
  std::ranges::replace(flag, '_', '-');
  return flag;
}

void apply_meshing_options(const json& values, MeshSurfaceOptions& options,
                           std::span<const OptionScope> scopes, const std::string& where) {
  if (values.is_null()) return;
  if (!values.is_object()) throw InputError(where, "expected an object of meshing options");
  for (const auto& [key, v] : values.items()) {
    const MeshingOption* r = find_meshing_option(key);
    if (r == nullptr || !in_scopes(*r, scopes)) {
      const bool cli = where.empty();
      throw InputError(cli ? "--" + key : where + "/" + key,
                       fmt::format("unknown meshing option; valid: {}", valid_keys(scopes, cli)));
    }
  }
  if (values.contains("divisions") && values.contains("element_size")) {
    throw InputError(where.empty() ? "--element-size" : where + "/element_size",
                     "excludes divisions: give one of them");
  }
  // In the table's order, whatever the object's, so that a row may rely on
  // the rows before it (the O-grid's).
  for (const MeshingOption& r : rows()) {
    const auto v = values.find(r.key);
    if (v == values.end()) continue;
    const std::string name = name_of(r, where);
    if (!value_fits(r, *v)) throw InputError(name, "expected " + type_name(r));
    try {
      r.set(options, *v);
    } catch (const InputError& e) {
      throw InputError(name, e.reason());
    }
  }
}

json meshing_options_json(const MeshSurfaceOptions& options, std::span<const OptionScope> scopes) {
  json j = json::object();
  for (const MeshingOption& r : rows()) {
    if (in_scopes(r, scopes)) j[std::string(r.key)] = r.get(options);
  }
  return j;
}

MeshingOptions project_meshing_options(const json& meshing, const std::string& where) {
  MeshSurfaceOptions o;
  apply_meshing_options(meshing, o, kMeshingScope, where + "#/meshing");
  return o.meshing;
}

std::string meshing_options_markdown() {
  std::string md =
      "# Meshing options\n\n"
      "Generated from the options table (src/femesh/project/meshing_option_table.cpp) by\n"
      "`femesh options --markdown`; a test keeps this page equal to it.\n\n"
      "Each option is a flag of `femesh mesh` (`--key-with-dashes`; a boolean also has\n"
      "`--no-...`). *block* options choose and seed the automatic block: `femesh mesh` and\n"
      "`femesh project new` take them. *meshing* options are the pipeline's: `femesh mesh`\n"
      "and `femesh project new` take them, and a project file keeps them in its `\"meshing\"`\n"
      "object under the key, read by `project build`, `serve` and the Python API.\n\n"
      "| key | flag | scope | value | default | what it does |\n"
      "|---|---|---|---|---|---|\n";
  const MeshSurfaceOptions defaults;
  for (const MeshingOption& r : rows()) {
    std::string flag = meshing_option_flag(r);
    if (r.type == OptionType::boolean) flag += ", --no-" + flag.substr(2);
    for (std::string_view a : r.aliases) flag += ", " + std::string(a);
    md += fmt::format("| `{}` | `{}` | {} | {} | `{}` | {} |\n", r.key, flag,
                      r.scope == OptionScope::block ? "block" : "meshing", type_name(r),
                      r.get(defaults).dump(), r.help);
  }
  return md;
}

}  // namespace femesh
