// What the CalculiX tests share: running ccx on a deck, reading the tables of
// its .dat output, selecting nodes and boundary faces of a model by their
// coordinates, and the vector area of element faces (for load resultants).
#pragma once

#include <gtest/gtest.h>

#include <array>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "femesh/model/add_part.hpp"
#include "femesh/core/element_faces.hpp"
#include "femesh/model/fe_model.hpp"

namespace femesh::test {

inline bool ccx_available() { return std::system("command -v ccx >/dev/null 2>&1") == 0; }

struct CcxRun {
  int status = -1;
  std::string log;  // stdout and stderr
};

// Runs `ccx -i <job>` in dir (job.inp there), single-threaded.
inline CcxRun run_ccx(const std::filesystem::path& dir, const std::string& job) {
  const std::string cmd =
      "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 ccx -i " + job + " > " + job + ".log 2>&1";
  CcxRun r;
  r.status = std::system(cmd.c_str());
  std::ifstream in(dir / (job + ".log"));
  std::stringstream ss;
  ss << in.rdbuf();
  r.log = ss.str();
  return r;
}

// One table of a CalculiX .dat: "<kind> (...) for set <SET> and time <t>"
// followed by rows of numbers (node or element ids first).
struct DatTable {
  std::string kind;  // "displacements", "forces", "total force", "stresses", ...
  std::string set;   // upper case, as CalculiX prints it
  std::vector<std::vector<double>> rows;
};

inline std::vector<DatTable> read_dat(const std::filesystem::path& path) {
  std::vector<DatTable> tables;
  std::ifstream in(path);
  for (std::string line; std::getline(in, line);) {
    const size_t for_set = line.find(" for set ");
    if (for_set != std::string::npos) {
      DatTable t;
      const size_t first = line.find_first_not_of(' ');
      const size_t paren = line.find('(');
      t.kind = line.substr(first, std::min(paren, for_set) - first);
      while (!t.kind.empty() && t.kind.back() == ' ') t.kind.pop_back();
      std::istringstream rest(line.substr(for_set + 9));
      rest >> t.set;
      tables.push_back(std::move(t));
      continue;
    }
    if (tables.empty()) continue;
    std::istringstream ls(line);
    std::vector<double> row;
    for (std::string w; ls >> w;) {
      char* end = nullptr;
      const double v = std::strtod(w.c_str(), &end);
      if (end == w.c_str() || *end != '\0') {
        row.clear();
        break;
      }
      row.push_back(v);
    }
    if (!row.empty()) tables.back().rows.push_back(std::move(row));
  }
  return tables;
}

// The last table of that kind and set (the last increment), or null.
inline const DatTable* find_table(const std::vector<DatTable>& tables, const std::string& kind,
                                  const std::string& set) {
  const DatTable* found = nullptr;
  for (const DatTable& t : tables) {
    if (t.kind == kind && t.set == set) found = &t;
  }
  return found;
}

inline std::string upper(std::string s) {
  for (char& c : s) c = static_cast<char>(std::toupper(static_cast<unsigned char>(c)));
  return s;
}

// The nodes of part `part` whose coordinates satisfy `keep`, as a set.
inline NodeSet select_nodes(const FeModel& m, Index part, std::string name,
                            const std::function<bool(const Vec3&)>& keep) {
  const FePart& p = m.parts[part];
  NodeSet s{std::move(name), {}};
  for (Index n = p.first_node; n < p.first_node + p.num_nodes; ++n) {
    if (keep(m.nodes[n])) s.nodes.push_back(n);
  }
  return s;
}

// Model node ids of face f of model element e: 4 corners (outward cycle), then
// for a 20-node element the 4 mid-edge nodes; returns how many.
inline int face_nodes(const FeModel& m, Index part, Index e, int f, std::array<Index, 8>& out) {
  const FePart& p = m.parts[part];
  const int k = nodes_per_element(p.element_type);
  const Index* c = p.connectivity.data() + static_cast<size_t>(e - p.first_element) * k;
  for (int i = 0; i < 4; ++i) out[i] = c[kFaceCorners[f][i]];
  if (k == 8) return 4;
  for (int i = 0; i < 4; ++i) out[4 + i] = c[kFaceMidEdges[f][i]];
  return 8;
}

// The boundary faces of part `part` all of whose nodes satisfy `keep`.
inline FeSurface select_faces(const FeModel& m, Index part, std::string name,
                              const std::function<bool(const Vec3&)>& keep) {
  FeSurface all = part_boundary_surface(m, part, name);
  FeSurface s{std::move(name), {}};
  for (const ElementFace& f : all.faces) {
    std::array<Index, 8> nodes;
    const int n = face_nodes(m, part, f.element, f.face, nodes);
    bool ok = true;
    for (int i = 0; i < n; ++i) ok = ok && keep(m.nodes[nodes[i]]);
    if (ok) s.faces.push_back(f);
  }
  return s;
}

// The outward vector area of a 4- or 8-node face, integral of x_xi x x_eta
// over [-1,1]^2 by 3x3 Gauss points (exact: the integrand has degree 3 in each
// variable). A 4-node face is the 8-node one with straight mid-edges.
inline Vec3 face_vector_area(const std::array<Vec3, 8>& x_in, int n) {
  std::array<Vec3, 8> x = x_in;
  if (n == 4) {
    for (int i = 0; i < 4; ++i) x[4 + i] = 0.5 * (x[i] + x[(i + 1) % 4]);
  }
  const double r[8][2] = {{-1, -1}, {1, -1}, {1, 1}, {-1, 1}, {0, -1}, {1, 0}, {0, 1}, {-1, 0}};
  const double g[3] = {-std::sqrt(0.6), 0.0, std::sqrt(0.6)};
  const double w[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
  Vec3 area = Vec3::Zero();
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      const double s = g[i], t = g[j];
      Vec3 xs = Vec3::Zero(), xt = Vec3::Zero();
      for (int a = 0; a < 8; ++a) {
        const double sa = r[a][0], ta = r[a][1];
        double ds, dt;
        if (a < 4) {
          ds = 0.25 * sa * (1 + t * ta) * (2 * s * sa + t * ta);
          dt = 0.25 * ta * (1 + s * sa) * (s * sa + 2 * t * ta);
        } else if (sa == 0) {
          ds = -s * (1 + t * ta);
          dt = 0.5 * (1 - s * s) * ta;
        } else {
          ds = 0.5 * sa * (1 - t * t);
          dt = -t * (1 + s * sa);
        }
        xs += ds * x[a];
        xt += dt * x[a];
      }
      area += w[i] * w[j] * xs.cross(xt);
    }
  }
  return area;
}

// The resultant force of a uniform pressure p (positive into the elements) on
// a surface: -p times the sum of the outward vector areas.
inline Vec3 pressure_resultant(const FeModel& m, Index part, const FeSurface& s, double p) {
  Vec3 sum = Vec3::Zero();
  for (const ElementFace& f : s.faces) {
    std::array<Index, 8> ids;
    const int n = face_nodes(m, part, f.element, f.face, ids);
    std::array<Vec3, 8> x;
    for (int i = 0; i < n; ++i) x[i] = m.nodes[ids[i]];
    sum += face_vector_area(x, n);
  }
  return -p * sum;
}

}  // namespace femesh::test
