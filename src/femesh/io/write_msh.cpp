// Gmsh 4.1 output of an FE model; see write_msh.hpp.
#include "femesh/io/write_msh.hpp"

#include <tbb/parallel_sort.h>

#include <algorithm>
#include <array>
#include <cstdint>
#include <numeric>
#include <span>
#include <vector>

#include "femesh/io/text_chunks.hpp"
#include "femesh/model/check_fe_model.hpp"
#include "femesh/core/element_faces.hpp"

namespace femesh {
namespace {

// Gmsh's hex20 node i is femesh's (Abaqus) node kGmshHex20[i]: Gmsh orders the
// mid-edges 0-1, 0-3, 0-4, 1-2, 1-5, 2-3, 2-6, 3-7, 4-5, 4-7, 5-6, 6-7.
constexpr std::array<int, 20> kGmshHex20 = {0,  1, 2,  3,  4,  5,  6,  7,  8,  11,
                                            16, 9, 17, 10, 18, 19, 12, 15, 13, 14};

// Items (elements, nodes or faces) with the same key (their part) and held by
// the same sets: one Gmsh entity, whose physical groups are those sets.
struct Group {
  Index key = 0;
  std::vector<int> sets;     // indices into the list of sets
  std::vector<Index> items;  // increasing
};

// Groups items 0..n-1 by (key[i], the sets of `members` holding i); items in
// no set are dropped unless keep_unset. One bit per item and set, no
// per-item allocation. Cost O(n #sets / 64 log n).
std::vector<Group> group_items(size_t n, const std::vector<Index>& key,
                               const std::vector<std::span<const Index>>& members,
                               bool keep_unset) {
  const size_t num_sets = members.size(), words = (num_sets + 63) / 64;
  std::vector<std::uint64_t> bits(n * words, 0);
  for (size_t s = 0; s < num_sets; ++s) {
    for (Index i : members[s]) bits[i * words + s / 64] |= std::uint64_t{1} << (s % 64);
  }
  auto key_less = [&](Index a, Index b) {
    if (key[a] != key[b]) return key[a] < key[b];
    for (size_t w = 0; w < words; ++w) {
      if (bits[a * words + w] != bits[b * words + w])
        return bits[a * words + w] < bits[b * words + w];
    }
    return false;
  };
  auto is_set = [&](Index i) {
    for (size_t w = 0; w < words; ++w) {
      if (bits[i * words + w] != 0) return true;
    }
    return false;
  };
  std::vector<Index> order;
  order.reserve(n);
  for (size_t i = 0; i < n; ++i) {
    if (keep_unset || is_set(static_cast<Index>(i))) order.push_back(static_cast<Index>(i));
  }
  tbb::parallel_sort(order.begin(), order.end(), [&](Index a, Index b) {
    return key_less(a, b) || (!key_less(b, a) && a < b);
  });
  std::vector<Group> out;
  for (size_t i = 0; i < order.size(); ++i) {
    const Index e = order[i];
    if (i == 0 || key_less(order[i - 1], e)) {
      Group g{key[e], {}, {}};
      for (size_t s = 0; s < num_sets; ++s) {
        if ((bits[e * words + s / 64] >> (s % 64)) & 1) g.sets.push_back(static_cast<int>(s));
      }
      out.push_back(std::move(g));
    }
    out.back().items.push_back(e);
  }
  return out;
}

std::vector<int> tags(const std::vector<int>& sets, int first_tag) {
  std::vector<int> t;
  for (int s : sets) t.push_back(first_tag + s);
  return t;
}

void append_box_and_groups(std::string& out, const Bounds& b, const std::vector<int>& groups) {
  for (int d = 0; d < 3; ++d) {
    append_shortest(out, b.min[d]);
    out += ' ';
  }
  for (int d = 0; d < 3; ++d) {
    append_shortest(out, b.max[d]);
    out += ' ';
  }
  append_int(out, static_cast<std::int64_t>(groups.size()));
  for (int g : groups) {
    out += ' ';
    append_int(out, g);
  }
  out += " 0\n";  // no bounding entities
}

}  // namespace

void write_msh(const std::filesystem::path& path, const FeModel& m) {
  check_fe_model(m, path.string());
  std::vector<Index> part_of(m.num_elements());
  for (Index p = 0; p < static_cast<Index>(m.parts.size()); ++p) {
    std::fill_n(part_of.begin() + m.parts[p].first_element, m.parts[p].num_elements, p);
  }
  std::vector<std::span<const Index>> members;
  for (const ElementSet& s : m.element_sets) members.emplace_back(s.elements);
  const std::vector<Group> vols = group_items(part_of.size(), part_of, members, true);
  // Nodes by the node sets holding them: one point element per node.
  members.clear();
  for (const NodeSet& s : m.node_sets) members.emplace_back(s.nodes);
  const std::vector<Group> points =
      group_items(m.nodes.size(), std::vector<Index>(m.nodes.size(), 0), members, false);
  // Faces: the distinct faces of all surfaces, by part and the surfaces holding them.
  std::vector<ElementFace> faces;
  for (const FeSurface& s : m.surfaces) faces.insert(faces.end(), s.faces.begin(), s.faces.end());
  const auto face_less = [](const ElementFace& a, const ElementFace& b) {
    return a.element != b.element ? a.element < b.element : a.face < b.face;
  };
  std::sort(faces.begin(), faces.end(), face_less);
  faces.erase(std::unique(faces.begin(), faces.end()), faces.end());
  std::vector<std::vector<Index>> face_members(m.surfaces.size());
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    for (const ElementFace& f : m.surfaces[s].faces) {
      face_members[s].push_back(static_cast<Index>(
          std::lower_bound(faces.begin(), faces.end(), f, face_less) - faces.begin()));
    }
  }
  members.assign(face_members.begin(), face_members.end());
  std::vector<Index> face_part(faces.size());
  for (size_t i = 0; i < faces.size(); ++i) face_part[i] = part_of[faces[i].element];
  const std::vector<Group> face_groups = group_items(faces.size(), face_part, members, false);
  Bounds box;
  for (const Vec3& x : m.nodes) box.add(x);
  if (box.empty()) box.add(Vec3::Zero());

  // Physical tags: element sets 1.., surfaces and node sets after them.
  const int first_surface_tag = static_cast<int>(m.element_sets.size()) + 1;
  const int first_node_set_tag = first_surface_tag + static_cast<int>(m.surfaces.size());
  TextChunks out;
  std::string head = "$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$PhysicalNames\n";
  append_int(head, static_cast<std::int64_t>(m.element_sets.size() + m.surfaces.size() +
                                             m.node_sets.size()));
  head += '\n';
  for (size_t s = 0; s < m.element_sets.size(); ++s) {
    head += "3 " + std::to_string(s + 1) + " \"" + m.element_sets[s].name + "\"\n";
  }
  for (size_t s = 0; s < m.surfaces.size(); ++s) {
    head += "2 " + std::to_string(first_surface_tag + s) + " \"" + m.surfaces[s].name + "\"\n";
  }
  for (size_t s = 0; s < m.node_sets.size(); ++s) {
    head += "0 " + std::to_string(first_node_set_tag + s) + " \"" + m.node_sets[s].name + "\"\n";
  }
  head += "$EndPhysicalNames\n$Entities\n" + std::to_string(points.size()) + " 0 " +
          std::to_string(face_groups.size()) + " " + std::to_string(vols.size()) + "\n";
  for (size_t g = 0; g < points.size(); ++g) {
    const Vec3& x = m.nodes[points[g].items.front()];
    head += std::to_string(g + 1);
    for (int d = 0; d < 3; ++d) {
      head += ' ';
      append_shortest(head, x[d]);
    }
    const std::vector<int> t = tags(points[g].sets, first_node_set_tag);
    head += ' ' + std::to_string(t.size());
    for (int tag : t) head += ' ' + std::to_string(tag);
    head += '\n';
  }
  for (size_t g = 0; g < face_groups.size(); ++g) {
    head += std::to_string(g + 1) + ' ';
    append_box_and_groups(head, box, tags(face_groups[g].sets, first_surface_tag));
  }
  std::vector<int> first_volume_of_part(m.parts.size(), 0);
  for (size_t v = vols.size(); v-- > 0;)
    first_volume_of_part[vols[v].key] = static_cast<int>(v) + 1;
  for (size_t v = 0; v < vols.size(); ++v) {
    head += std::to_string(v + 1) + ' ';
    append_box_and_groups(head, box, tags(vols[v].sets, 1));
  }
  head += "$EndEntities\n$Nodes\n";
  head += std::to_string(m.parts.size()) + ' ' + std::to_string(m.num_nodes()) + " 1 " +
          std::to_string(m.num_nodes()) + '\n';
  out.push_back(std::move(head));

  for (size_t p = 0; p < m.parts.size(); ++p) {
    const FePart& part = m.parts[p];
    out.push_back("3 " + std::to_string(first_volume_of_part[p]) + " 0 " +
                  std::to_string(part.num_nodes) + '\n');
    append_in_chunks(out, part.num_nodes, 8, [&](std::string& s, size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        append_int(s, static_cast<std::int64_t>(part.first_node + i) + 1);
        s += '\n';
      }
    });
    append_in_chunks(out, part.num_nodes, 60, [&](std::string& s, size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        const Vec3& x = m.nodes[part.first_node + i];
        append_shortest(s, x[0]);
        s += ' ';
        append_shortest(s, x[1]);
        s += ' ';
        append_shortest(s, x[2]);
        s += '\n';
      }
    });
  }

  size_t num_faces = 0, num_points = 0;
  for (const Group& g : face_groups) num_faces += g.items.size();
  for (const Group& g : points) num_points += g.items.size();
  const std::int64_t num_elements = m.num_elements();
  const std::int64_t total = num_elements + static_cast<std::int64_t>(num_faces + num_points);
  out.push_back("$EndNodes\n$Elements\n" +
                std::to_string(vols.size() + face_groups.size() + points.size()) + ' ' +
                std::to_string(total) + " 1 " + std::to_string(total) + '\n');

  for (size_t v = 0; v < vols.size(); ++v) {
    const FePart& part = m.parts[vols[v].key];
    const int k = nodes_per_element(part.element_type);
    const std::vector<Index>& els = vols[v].items;
    out.push_back("3 " + std::to_string(v + 1) + (k == 20 ? " 17 " : " 5 ") +
                  std::to_string(els.size()) + '\n');
    append_in_chunks(out, els.size(), 9 * (k + 1), [&](std::string& s, size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        const Index e = els[i];
        append_int(s, static_cast<std::int64_t>(e) + 1);
        const Index* c = part.connectivity.data() + static_cast<size_t>(e - part.first_element) * k;
        for (int a = 0; a < k; ++a) {
          s += ' ';
          append_int(s, static_cast<std::int64_t>(c[k == 20 ? kGmshHex20[a] : a]) + 1);
        }
        s += '\n';
      }
    });
  }
  std::int64_t tag = num_elements + 1;
  for (size_t g = 0; g < face_groups.size(); ++g) {
    const FePart& part = m.parts[face_groups[g].key];
    const int k = nodes_per_element(part.element_type), n = k == 20 ? 8 : 4;
    std::string s = "2 " + std::to_string(g + 1) + (n == 8 ? " 16 " : " 3 ") +
                    std::to_string(face_groups[g].items.size()) + '\n';
    for (Index i : face_groups[g].items) {
      const ElementFace& f = faces[i];
      const Index* c =
          part.connectivity.data() + static_cast<size_t>(f.element - part.first_element) * k;
      append_int(s, tag++);
      for (int j = 0; j < n; ++j) {
        s += ' ';
        append_int(s, static_cast<std::int64_t>(j < 4 ? c[kFaceCorners[f.face][j]]
                                                      : c[kFaceMidEdges[f.face][j - 4]]) +
                          1);
      }
      s += '\n';
    }
    out.push_back(std::move(s));
  }
  for (size_t g = 0; g < points.size(); ++g) {
    const std::vector<Index>& nodes = points[g].items;
    out.push_back("0 " + std::to_string(g + 1) + " 15 " + std::to_string(nodes.size()) + '\n');
    const std::int64_t first_tag = tag;
    append_in_chunks(out, nodes.size(), 16, [&](std::string& s, size_t first, size_t last) {
      for (size_t i = first; i < last; ++i) {
        append_int(s, first_tag + static_cast<std::int64_t>(i));
        s += ' ';
        append_int(s, static_cast<std::int64_t>(nodes[i]) + 1);
        s += '\n';
      }
    });
    tag += static_cast<std::int64_t>(nodes.size());
  }
  out.push_back("$EndElements\n");
  write_text_chunks(path, out);
}

}  // namespace femesh
