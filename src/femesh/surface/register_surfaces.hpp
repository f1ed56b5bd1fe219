// Registration of one bone surface (the source, e.g. a template's) onto
// another (the target, a new subject's), for re-fitting a block structure
// (project/refit_project.hpp).
//
// Stages, each starting from the last:
//  1. similarity from the principal axes: centroids matched, scale from the
//     RMS radii, rotation taking the source's principal axes onto the
//     target's. Axes are only defined up to sign and order (near-equal
//     eigenvalues swap), so every one of the 24 proper rotations mapping axes
//     onto axes is tried with a short ICP and the best kept; the best improper
//     one (a mirror image: a left bone against a right) is scored too and
//     reported, never used (it would turn blocks inside out);
//  2. similarity by ICP (Umeyama's closed form on symmetric closest-point
//     pairs: source samples to the target and target samples to the mapped
//     source, which keeps the scale from shrinking);
//  3. affine by ICP (linear least squares on the same pairs);
//  4. optionally a smooth non-rigid map: a thin-plate spline (kernel r, the
//     biharmonic one in 3-D, regularised by `tps_regularization`) through
//     control points spread by farthest-point sampling, refit a few times to
//     the updated closest points (a non-rigid ICP). Chosen over coherent point
//     drift because it is deterministic, needs no tuning beyond the stiffness,
//     and maps any point of space (block vertices lie off the surface).
// Residual: the distances of the symmetric pairs after the final map (source
// samples to the target surface, target samples to the mapped source).
// Cost: O(iterations x samples x log #T) closest-point queries, a dense solve
// of (controls + 4)^2 for the spline.
#pragma once

#include <optional>
#include <vector>

#include "femesh/core/types.hpp"
#include "femesh/surface/triangle_surface.hpp"

namespace femesh {

struct RegistrationOptions {
  int max_samples = 2000;   // surface points used from each side
  int icp_iterations = 40;  // per stage
  bool deform = false;      // stage 4
  int tps_controls = 200;   // control points of the spline
  int tps_iterations = 4;
  double tps_regularization = 0.1;  // smoothing, relative to the target's size
};

// x -> linear * x + translation, then (if any) the spline.
struct SurfaceMap {
  Eigen::Matrix3d linear = Eigen::Matrix3d::Identity();
  Vec3 translation = Vec3::Zero();
  // Thin-plate spline applied after the affine part: f(y) = y - sum_i w_i |y - c_i|
  // + a * [1, y]; empty centres: none.
  std::vector<Vec3> tps_centres;
  std::vector<Vec3> tps_weights;
  Eigen::Matrix<double, 3, 4> tps_affine = Eigen::Matrix<double, 3, 4>::Zero();

  Vec3 operator()(const Vec3& x) const;
  // The map's local volume scale (det of its Jacobian) at x.
  double volume_scale(const Vec3& x) const;
};

struct StageResidual {
  double mean = 0, max = 0;
};

struct Registration {
  SurfaceMap map;
  double scale = 1.0;  // of the similarity (stage 2)
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Vec3 stretch = Vec3::Ones();  // singular values of the affine part over the scale
  StageResidual axes, similarity, affine;
  std::optional<StageResidual> deformed;
  StageResidual residual;    // of the final map
  double mirrored_mean = 0;  // best mirror-image similarity's mean residual
  double target_size = 0;    // the target's bounding-box diagonal
};

// Throws InputError for a surface without triangles.
Registration register_surfaces(const TriangleSurface& source, const TriangleSurface& target,
                               const RegistrationOptions& options = {});

}  // namespace femesh
