// See register_surfaces.hpp.
#include "femesh/surface/register_surfaces.hpp"

#include <Eigen/Dense>
#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include "femesh/core/error.hpp"
#include "femesh/surface/closest_point_index.hpp"

namespace femesh {

namespace {

// The 3-D thin-plate (biharmonic) kernel, -r: conditionally positive
// definite with that sign, so the smoothing term lambda adds to its diagonal.
double tps_kernel(double r) { return -r; }

using Affine = std::pair<Eigen::Matrix3d, Vec3>;  // linear, translation

std::vector<Vec3> sample_points(const TriangleSurface& s, int max_samples) {
  const std::size_t n = s.points.size();
  const std::size_t stride = std::max<std::size_t>(
      1, (n + static_cast<std::size_t>(max_samples) - 1) / static_cast<std::size_t>(max_samples));
  std::vector<Vec3> out;
  out.reserve(n / stride + 1);
  for (std::size_t i = 0; i < n; i += stride) out.push_back(s.points[i]);
  return out;
}

Vec3 apply(const Affine& a, const Vec3& x) { return a.first * x + a.second; }

// Symmetric closest-point pairs under the map a: (source point, target point).
struct Pairs {
  std::vector<Vec3> from, to;
};

Pairs symmetric_pairs(const Affine& a, const std::vector<Vec3>& src, const std::vector<Vec3>& tgt,
                      const ClosestPointIndex& src_index, const ClosestPointIndex& tgt_index) {
  Pairs p;
  p.from.reserve(src.size() + tgt.size());
  p.to.reserve(src.size() + tgt.size());
  std::vector<Vec3> mapped(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) mapped[i] = apply(a, src[i]);
  const auto hits = closest_points(tgt_index, mapped);
  for (std::size_t i = 0; i < src.size(); ++i) {
    p.from.push_back(src[i]);
    p.to.push_back(hits[i].point);
  }
  const Eigen::Matrix3d inv = a.first.inverse();
  std::vector<Vec3> back(tgt.size());
  for (std::size_t j = 0; j < tgt.size(); ++j) back[j] = inv * (tgt[j] - a.second);
  const auto hits2 = closest_points(src_index, back);
  for (std::size_t j = 0; j < tgt.size(); ++j) {
    p.from.push_back(hits2[j].point);
    p.to.push_back(tgt[j]);
  }
  return p;
}

Eigen::Matrix3Xd as_matrix(const std::vector<Vec3>& v) {
  Eigen::Matrix3Xd m(3, static_cast<Eigen::Index>(v.size()));
  for (std::size_t i = 0; i < v.size(); ++i) m.col(static_cast<Eigen::Index>(i)) = v[i];
  return m;
}

Affine fit_similarity(const Pairs& p) {
  const Eigen::Matrix4d t = Eigen::umeyama(as_matrix(p.from), as_matrix(p.to), true);
  return {t.topLeftCorner<3, 3>(), t.topRightCorner<3, 1>()};
}

Affine fit_affine(const Pairs& p) {
  Eigen::Matrix4d m = Eigen::Matrix4d::Zero();
  Eigen::Matrix<double, 4, 3> b = Eigen::Matrix<double, 4, 3>::Zero();
  for (std::size_t i = 0; i < p.from.size(); ++i) {
    Eigen::Vector4d x;
    x << p.from[i], 1.0;
    m += x * x.transpose();
    b += x * p.to[i].transpose();
  }
  const Eigen::Matrix<double, 4, 3> sol = m.ldlt().solve(b);
  return {sol.topRows<3>().transpose(), sol.row(3).transpose()};
}

double mean_distance(const Affine& a, const std::vector<Vec3>& src,
                     const ClosestPointIndex& tgt_index) {
  std::vector<Vec3> mapped(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) mapped[i] = apply(a, src[i]);
  const auto hits = closest_points(tgt_index, mapped);
  double sum = 0;
  for (const auto& h : hits) sum += std::sqrt(h.distance_squared);
  return src.empty() ? 0.0 : sum / static_cast<double>(src.size());
}

template <class Fit>
Affine icp(Affine a, int iterations, const std::vector<Vec3>& src, const std::vector<Vec3>& tgt,
           const ClosestPointIndex& src_index, const ClosestPointIndex& tgt_index, Fit fit) {
  double last = std::numeric_limits<double>::infinity();
  for (int it = 0; it < iterations; ++it) {
    const Affine next = fit(symmetric_pairs(a, src, tgt, src_index, tgt_index));
    if (!next.first.allFinite() || !(next.first.determinant() > 0)) break;
    a = next;
    const double d = mean_distance(a, src, tgt_index);
    if (std::abs(last - d) <= 1e-6 * (1 + d)) break;
    last = d;
  }
  return a;
}

// Residual of `map` between the surfaces: source samples to the target and
// target samples to the mapped source surface.
StageResidual residual_of(const SurfaceMap& map, const TriangleSurface& source,
                          const std::vector<Vec3>& src, const std::vector<Vec3>& tgt,
                          const ClosestPointIndex& tgt_index) {
  TriangleSurface mapped = source;
  for (Vec3& p : mapped.points) p = map(p);
  const ClosestPointIndex mapped_index(mapped);
  std::vector<Vec3> m(src.size());
  for (std::size_t i = 0; i < src.size(); ++i) m[i] = map(src[i]);
  StageResidual r;
  double sum = 0;
  std::size_t n = 0;
  for (const auto& h : closest_points(tgt_index, m)) {
    const double d = std::sqrt(h.distance_squared);
    sum += d;
    r.max = std::max(r.max, d);
    ++n;
  }
  for (const auto& h : closest_points(mapped_index, tgt)) {
    const double d = std::sqrt(h.distance_squared);
    sum += d;
    r.max = std::max(r.max, d);
    ++n;
  }
  r.mean = n ? sum / static_cast<double>(n) : 0.0;
  return r;
}

SurfaceMap affine_map(const Affine& a) {
  SurfaceMap m;
  m.linear = a.first;
  m.translation = a.second;
  return m;
}

std::vector<Vec3> farthest_points(const std::vector<Vec3>& pts, int count) {
  std::vector<Vec3> out;
  if (pts.empty()) return out;
  std::vector<double> d(pts.size(), std::numeric_limits<double>::infinity());
  std::size_t next = 0;
  for (int k = 0; k < count && k < static_cast<int>(pts.size()); ++k) {
    out.push_back(pts[next]);
    std::size_t best = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      d[i] = std::min(d[i], (pts[i] - pts[next]).squaredNorm());
      if (d[i] > d[best]) best = i;
    }
    next = best;
  }
  return out;
}

// The spline through `centres` with displacements `disp`, smoothed by lambda.
void fit_tps(SurfaceMap& m, const std::vector<Vec3>& centres, const std::vector<Vec3>& disp,
             double lambda) {
  const Eigen::Index n = static_cast<Eigen::Index>(centres.size());
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n + 4, n + 4);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n + 4, 3);
  for (Eigen::Index i = 0; i < n; ++i) {
    for (Eigen::Index j = 0; j < n; ++j) {
      a(i, j) = tps_kernel(
          (centres[static_cast<std::size_t>(i)] - centres[static_cast<std::size_t>(j)]).norm());
    }
    a(i, i) += lambda;
    a(i, n) = a(n, i) = 1.0;
    for (int c = 0; c < 3; ++c)
      a(i, n + 1 + c) = a(n + 1 + c, i) = centres[static_cast<std::size_t>(i)][c];
    b.row(i) = disp[static_cast<std::size_t>(i)].transpose();
  }
  const Eigen::MatrixXd x = a.fullPivLu().solve(b);
  m.tps_centres = centres;
  m.tps_weights.assign(centres.size(), Vec3::Zero());
  for (Eigen::Index i = 0; i < n; ++i)
    m.tps_weights[static_cast<std::size_t>(i)] = x.row(i).transpose();
  for (int c = 0; c < 4; ++c) m.tps_affine.col(c) = x.row(n + c).transpose();
}

}  // namespace

Vec3 SurfaceMap::operator()(const Vec3& x) const {
  Vec3 y = linear * x + translation;
  if (tps_centres.empty()) return y;
  Vec3 d = tps_affine.col(0) + tps_affine.rightCols<3>() * y;
  for (std::size_t i = 0; i < tps_centres.size(); ++i)
    d += tps_weights[i] * tps_kernel((y - tps_centres[i]).norm());
  return y + d;
}

double SurfaceMap::volume_scale(const Vec3& x) const {
  Eigen::Matrix3d j = linear;
  if (!tps_centres.empty()) {
    const Vec3 y = linear * x + translation;
    Eigen::Matrix3d g = Eigen::Matrix3d::Identity() + tps_affine.rightCols<3>();
    for (std::size_t i = 0; i < tps_centres.size(); ++i) {
      const Vec3 r = y - tps_centres[i];
      const double n = r.norm();
      if (n > 0) g -= tps_weights[i] * (r / n).transpose();  // d/dy of -|y - c|
    }
    j = g * linear;
  }
  return j.determinant();
}

Registration register_surfaces(const TriangleSurface& source, const TriangleSurface& target,
                               const RegistrationOptions& options) {
  if (source.triangles.empty()) throw InputError("source surface", "has no triangles");
  if (target.triangles.empty()) throw InputError("target surface", "has no triangles");
  const std::vector<Vec3> src = sample_points(source, options.max_samples);
  const std::vector<Vec3> tgt = sample_points(target, options.max_samples);
  const ClosestPointIndex src_index(source);
  const ClosestPointIndex tgt_index(target);
  Registration reg;
  reg.target_size = target.bounds().diagonal();

  // 1. Principal axes.
  auto frame = [](const std::vector<Vec3>& pts) {
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : pts) c += p;
    c /= static_cast<double>(pts.size());
    Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
    for (const Vec3& p : pts) cov += (p - c) * (p - c).transpose();
    cov /= static_cast<double>(pts.size());
    const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> e(cov);
    return std::tuple{c, Eigen::Matrix3d(e.eigenvectors()), std::sqrt(cov.trace())};
  };
  const auto [cs, es, rs] = frame(src);
  const auto [ct, et, rt] = frame(tgt);
  const double s0 = rs > 0 ? rt / rs : 1.0;
  // Short ICP runs from every axis correspondence; proper and mirrored apart.
  std::array<int, 3> perm = {0, 1, 2};
  Affine best_proper;
  double best_proper_score = std::numeric_limits<double>::infinity();
  double best_mirror_score = std::numeric_limits<double>::infinity();
  const std::vector<Vec3> src_few = sample_points(source, 400);
  const std::vector<Vec3> tgt_few = sample_points(target, 400);
  do {
    for (int signs = 0; signs < 8; ++signs) {
      Eigen::Matrix3d d = Eigen::Matrix3d::Zero();
      for (int k = 0; k < 3; ++k) d(perm[k], k) = (signs >> k & 1) ? -1.0 : 1.0;
      // Source axis k goes to target axis perm[k].
      const Eigen::Matrix3d r = et * d * es.transpose();
      const bool proper = r.determinant() > 0;
      Affine a{s0 * r, ct - s0 * r * cs};
      if (proper) {
        a = icp(a, 6, src_few, tgt_few, src_index, tgt_index, fit_similarity);
        const double score = mean_distance(a, src_few, tgt_index);
        if (score < best_proper_score) {
          best_proper_score = score;
          best_proper = a;
        }
      } else {
        // Score the mirror image by mirrored ICP: flip, fit properly, flip back.
        const double score = mean_distance(a, src_few, tgt_index);
        best_mirror_score = std::min(best_mirror_score, score);
      }
    }
  } while (std::next_permutation(perm.begin(), perm.end()));
  reg.axes = residual_of(affine_map(best_proper), source, src, tgt, tgt_index);

  // 2. Similarity ICP.
  Affine sim =
      icp(best_proper, options.icp_iterations, src, tgt, src_index, tgt_index, fit_similarity);
  reg.similarity = residual_of(affine_map(sim), source, src, tgt, tgt_index);
  reg.scale = std::cbrt(sim.first.determinant());
  reg.rotation = sim.first / reg.scale;

  // The mirror image's score, after the same similarity ICP from its best
  // axis start would be fairer; a plain mirrored start is enough to tell a
  // left from a right when the proper fit is poor.
  reg.mirrored_mean = best_mirror_score;

  // 3. Affine ICP.
  const Affine aff = icp(sim, options.icp_iterations, src, tgt, src_index, tgt_index, fit_affine);
  reg.map = affine_map(aff);
  reg.affine = residual_of(reg.map, source, src, tgt, tgt_index);
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(aff.first / reg.scale);
  reg.stretch = svd.singularValues();

  // 4. Thin-plate spline.
  if (options.deform) {
    std::vector<Vec3> mapped(src.size());
    for (std::size_t i = 0; i < src.size(); ++i) mapped[i] = apply(aff, src[i]);
    const std::vector<Vec3> centres = farthest_points(mapped, options.tps_controls);
    const double lambda = options.tps_regularization * reg.target_size;
    SurfaceMap m = reg.map;
    for (int it = 0; it < options.tps_iterations; ++it) {
      std::vector<Vec3> moved(centres.size());
      SurfaceMap spline_only;  // the spline on already-affine points
      spline_only.linear = Eigen::Matrix3d::Identity();
      spline_only.tps_centres = m.tps_centres;
      spline_only.tps_weights = m.tps_weights;
      spline_only.tps_affine = m.tps_affine;
      for (std::size_t i = 0; i < centres.size(); ++i) moved[i] = spline_only(centres[i]);
      const auto hits = closest_points(tgt_index, moved);
      std::vector<Vec3> disp(centres.size());
      for (std::size_t i = 0; i < centres.size(); ++i) disp[i] = hits[i].point - centres[i];
      fit_tps(m, centres, disp, lambda);
    }
    reg.deformed = residual_of(m, source, src, tgt, tgt_index);
    if (reg.deformed->mean < reg.affine.mean) reg.map = m;
  }
  reg.residual = reg.map.tps_centres.empty() ? reg.affine : *reg.deformed;
  return reg;
}

}  // namespace femesh
