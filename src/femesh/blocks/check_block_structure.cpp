// See check_block_structure.hpp.
#include "femesh/blocks/check_block_structure.hpp"

#include <algorithm>
#include <cmath>

#include "femesh/blocks/block_topology.hpp"
#include "femesh/blocks/edge_chains.hpp"

namespace femesh {
namespace {

std::string face_name(const FaceKey& f) {
  return "face " + std::to_string(f[0].value) + "-" + std::to_string(f[1].value) + "-" +
         std::to_string(f[2].value) + "-" + std::to_string(f[3].value);
}

// True if b is a cyclic rotation of the reverse of a.
bool reverse_cycle(const std::array<VertexId, 4>& a, const std::array<VertexId, 4>& b) {
  for (size_t shift = 0; shift < 4; ++shift) {
    bool same = true;
    for (size_t k = 0; k < 4 && same; ++k) same = a[k] == b[(shift + 4 - k) % 4];
    if (same) return true;
  }
  return false;
}

std::string format_number(double x) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3g", x);
  return buf;
}

}  // namespace

std::array<double, 8> corner_scaled_jacobians(const BlockCorners& c) {
  std::array<double, 8> out{};
  for (size_t k = 0; k < 8; ++k) {
    const auto& f = hex::kCornerFrames[k];
    const Vec3 e1 = c[static_cast<size_t>(f[0])] - c[k];
    const Vec3 e2 = c[static_cast<size_t>(f[1])] - c[k];
    const Vec3 e3 = c[static_cast<size_t>(f[2])] - c[k];
    const double len = e1.norm() * e2.norm() * e3.norm();
    out[k] = len > 0 ? e1.cross(e2).dot(e3) / len : 0.0;
  }
  return out;
}

std::vector<Diagnostic> check_block_structure(const BlockStructure& s,
                                              const CheckOptions& options) {
  std::vector<Diagnostic> out;
  auto error = [&out](std::string item, std::string message) {
    out.push_back({Severity::error, std::move(item), std::move(message)});
  };
  auto warning = [&out](std::string item, std::string message) {
    out.push_back({Severity::warning, std::move(item), std::move(message)});
  };

  for (const VertexId v : s.vertex_ids()) {
    if (!s.vertex(v).position.allFinite()) error(item_name(v), "position is not finite");
  }
  // Block references; blocks with bad references are left out of the rest.
  BlockStructure usable = s;
  for (const BlockId id : s.block_ids()) {
    const Block& b = s.block(id);
    bool ok = true;
    for (const VertexId v : b.vertices) {
      if (!s.has_vertex(v)) {
        error(item_name(id), "refers to unknown " + item_name(v));
        ok = false;
      }
    }
    std::array<VertexId, 8> sorted = b.vertices;
    std::sort(sorted.begin(), sorted.end());
    if (const auto it = std::adjacent_find(sorted.begin(), sorted.end()); it != sorted.end()) {
      error(item_name(id), "uses " + item_name(*it) + " more than once");
      ok = false;
    }
    if (!ok) {
      usable.blocks[static_cast<size_t>(id.value)].reset();
      continue;
    }
    const auto sj = corner_scaled_jacobians(s.corners(id));
    const double worst = *std::min_element(sj.begin(), sj.end());
    if (worst <= 0) {
      warning(item_name(id), "is inverted (a corner Jacobian is " + format_number(worst) +
                                 "); meshing may still untangle it");
    } else if (worst < options.min_scaled_jacobian) {
      warning(item_name(id),
              "is badly distorted (smallest corner scaled Jacobian " + format_number(worst) + ")");
    }
  }

  const BlockTopology topo = block_topology(usable);
  for (const TopologyFace& f : topo.faces) {
    if (f.uses.size() > 2) {
      std::string list;
      for (const BlockFace& u : f.uses) list += (list.empty() ? "" : ", ") + item_name(u.block);
      error(face_name(f.key), "is shared by " + std::to_string(f.uses.size()) + " blocks (" + list +
                                  "); at most 2 may share a face");
    } else if (f.uses.size() == 2) {
      const auto a = face_vertices(usable.block(f.uses[0].block), f.uses[0].side);
      const auto b = face_vertices(usable.block(f.uses[1].block), f.uses[1].side);
      if (!reverse_cycle(a, b)) {
        error(face_name(f.key), "is oriented the same way by " + item_name(f.uses[0].block) +
                                    " and " + item_name(f.uses[1].block) +
                                    " (one of them is inverted or mirrored)");
      }
    }
  }

  const EdgeChains chains = edge_chains(usable);
  for (const EdgeChain& chain : chains.chains) {
    std::optional<EdgeSeed> first;  // in the chain's direction
    EdgeKey first_edge{};
    bool graded = false;
    for (const ChainEdge& e : chain.edges) {
      const auto it = s.seeds.find(e.edge);
      if (it == s.seeds.end()) {
        error(item_name(e.edge), "has no divisions");
        continue;
      }
      EdgeSeed seed = it->second;
      if (seed.divisions <= 0) {
        error(item_name(e.edge),
              "has " + std::to_string(seed.divisions) + " divisions; it needs at least 1");
      }
      if (!(std::isfinite(seed.grading) && seed.grading > 0)) {
        error(item_name(e.edge),
              "has grading " + format_number(seed.grading) + "; it must be a positive number");
        continue;
      }
      if (e.reversed) seed.grading = 1.0 / seed.grading;
      graded = graded || std::abs(seed.grading - 1.0) > 1e-12;
      if (!first) {
        first = seed;
        first_edge = e.edge;
      } else if (seed.divisions != first->divisions) {
        error(item_name(e.edge), "has " + std::to_string(seed.divisions) + " divisions but " +
                                     item_name(first_edge) + " of the same chain has " +
                                     std::to_string(first->divisions));
      } else if (chain.orientable &&
                 std::abs(seed.grading - first->grading) > 1e-9 * first->grading) {
        error(item_name(e.edge),
              "has a grading that differs from " + item_name(first_edge) + " of the same chain");
      }
    }
    if (!chain.orientable && graded) {
      warning(item_name(chain.edges.front().edge),
              "is graded but its chain cannot be directed consistently; use grading 1");
    }
  }
  return out;
}

bool is_valid(const std::vector<Diagnostic>& diagnostics) { return num_errors(diagnostics) == 0; }

Index num_errors(const std::vector<Diagnostic>& diagnostics) {
  return static_cast<Index>(
      std::count_if(diagnostics.begin(), diagnostics.end(),
                    [](const Diagnostic& d) { return d.severity == Severity::error; }));
}

}  // namespace femesh
