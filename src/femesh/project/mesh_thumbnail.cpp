// See mesh_thumbnail.hpp.
#include "femesh/project/mesh_thumbnail.hpp"

#include <fmt/format.h>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>

#include "femesh/core/element_faces.hpp"

namespace femesh {

std::string mesh_thumbnail_svg(const HexMesh& mesh, std::span<const double> scaled_jacobian,
                               int width_px) {
  if (mesh.nodes.empty() || mesh.hexes.empty()) {
    return R"(<svg class="thumbnail" viewBox="0 0 10 10"></svg>)";
  }
  Vec3 centre = Vec3::Zero();
  for (const Vec3& p : mesh.nodes) centre += p;
  centre /= static_cast<double>(mesh.nodes.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (const Vec3& p : mesh.nodes) cov += (p - centre) * (p - centre).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig(cov);
  // Eigenvalues ascending: view along the smallest, the largest across the page.
  const Vec3 view = eig.eigenvectors().col(0);
  const Vec3 right = eig.eigenvectors().col(2);
  const Vec3 up = view.cross(right);

  struct Face {
    double depth;
    std::array<double, 8> xy;
    double shade;
    double sj;
  };
  std::vector<Face> faces;
  const std::vector<ElementFace> boundary = boundary_element_faces(mesh.hexes);
  faces.reserve(boundary.size());
  double xmin = 1e300, xmax = -1e300, ymin = 1e300, ymax = -1e300;
  for (const Vec3& p : mesh.nodes) {
    const Vec3 d = p - centre;
    xmin = std::min(xmin, d.dot(right));
    xmax = std::max(xmax, d.dot(right));
    ymin = std::min(ymin, -d.dot(up));
    ymax = std::max(ymax, -d.dot(up));
  }
  for (const ElementFace& f : boundary) {
    const Hex& h = mesh.hexes[static_cast<std::size_t>(f.element)];
    std::array<Vec3, 4> c;
    for (int i = 0; i < 4; ++i) c[i] = mesh.nodes[h[kFaceCorners[f.face][i]]] - centre;
    const Vec3 n = (c[2] - c[0]).cross(c[3] - c[1]);
    const double len = n.norm();
    if (len <= 0) continue;
    // The viewer looks along -view (from +view towards the centre).
    const double facing = n.dot(view) / len;
    if (facing <= 0) continue;
    Face face;
    face.depth = (c[0] + c[1] + c[2] + c[3]).dot(view) / 4;
    for (int i = 0; i < 4; ++i) {
      face.xy[2 * i] = c[i].dot(right);
      face.xy[2 * i + 1] = -c[i].dot(up);
    }
    face.shade = 0.35 + 0.65 * facing;
    face.sj = scaled_jacobian.size() == mesh.hexes.size()
                  ? scaled_jacobian[static_cast<std::size_t>(f.element)]
                  : 1.0;
    faces.push_back(face);
  }
  std::sort(faces.begin(), faces.end(),
            [](const Face& a, const Face& b) { return a.depth < b.depth; });
  const double w = std::max(xmax - xmin, 1e-12), hgt = std::max(ymax - ymin, 1e-12);
  const double s = width_px / w;
  const int height_px = std::max(1, static_cast<int>(std::ceil(hgt * s)));
  std::string out =
      fmt::format(R"(<svg class="thumbnail" viewBox="0 0 {} {}" width="{}" height="{}">)", width_px,
                  height_px, width_px, height_px);
  for (const Face& f : faces) {
    // Base colour by quality, scaled by the shade.
    double r = 0.72, g = 0.76, b = 0.80;
    if (f.sj <= 0) {
      r = 0.90, g = 0.10, b = 0.10;
    } else if (f.sj < 0.3) {
      r = 0.95, g = 0.60, b = 0.15;
    }
    auto channel = [&](double c) { return static_cast<int>(std::lround(255 * c * f.shade)); };
    out += fmt::format(
        R"(<polygon points="{:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f} {:.1f},{:.1f}" fill="#{:02x}{:02x}{:02x}"/>)",
        (f.xy[0] - xmin) * s, (f.xy[1] - ymin) * s, (f.xy[2] - xmin) * s, (f.xy[3] - ymin) * s,
        (f.xy[4] - xmin) * s, (f.xy[5] - ymin) * s, (f.xy[6] - xmin) * s, (f.xy[7] - ymin) * s,
        channel(r), channel(g), channel(b));
  }
  out += "</svg>";
  return out;
}

}  // namespace femesh
