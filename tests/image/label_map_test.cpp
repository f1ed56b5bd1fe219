// Label maps: reading (NIfTI, MetaImage, NRRD), per-label statistics, the
// label's surface (closed, manifold, outward, genus, volume, physical frame),
// and meshing it.
#include "femesh/image/label_map.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <iostream>
#include <random>
#include <set>

#include "femesh/core/error.hpp"
#include "femesh/image/label_surface.hpp"
#include "femesh/image/read_image.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/mesh/ray_surface_index.hpp"
#include "femesh/surface/closest_point_index.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/read_surface.hpp"
#include "femesh/surface/signed_volume.hpp"
#include "support/label_maps.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path = fs::temp_directory_path() / ("femesh_label_test_" + std::to_string(::getpid()) +
                                               "_" + std::to_string(counter++));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
  static inline int counter = 0;
};

Mat3 rotation(const Vec3& axis, double degrees) {
  return Eigen::AngleAxisd(degrees * M_PI / 180.0, axis.normalized()).toRotationMatrix();
}

// Two labels in an oblique, anisotropic, shifted frame: a ball (1) and a box (4).
CtImage two_label_image() {
  const auto b = test::ball(Vec3(10, 12, 11), 7.2, 1);
  return test::make_label_image({30, 26, 22}, Vec3(0.7, 0.9, 1.3), Vec3(12.5, -40, 7),
                                rotation(Vec3(1, 2, 3), 25), [&](Index i, Index j, Index k) {
                                  if (i >= 19 && i <= 26 && j >= 3 && j <= 9 && k >= 2 && k <= 19)
                                    return 4;
                                  return b(i, j, k);
                                });
}

// The expected statistics, by brute force over every voxel's 8 corners.
LabelStatistics brute_force(const CtImage& im, int label) {
  LabelStatistics s;
  s.label = label;
  for (Index k = 0; k < im.dims[2]; ++k)
    for (Index j = 0; j < im.dims[1]; ++j)
      for (Index i = 0; i < im.dims[0]; ++i) {
        if (im.at(i, j, k) != label) continue;
        ++s.num_voxels;
        for (int c = 0; c < 8; ++c) {
          s.bounds.add(im.index_to_physical(Vec3(
              i + ((c & 1) ? 0.5 : -0.5), j + ((c & 2) ? 0.5 : -0.5), k + ((c & 4) ? 0.5 : -0.5))));
        }
      }
  s.volume = static_cast<double>(s.num_voxels) * im.spacing.prod();
  return s;
}

void expect_statistics(const CtImage& im) {
  const LabelMapSummary s = label_statistics(im);
  ASSERT_EQ(s.labels.size(), 2u);
  EXPECT_EQ(s.labels[0].label, 1);
  EXPECT_EQ(s.labels[1].label, 4);
  std::int64_t labelled = 0;
  for (const LabelStatistics& l : s.labels) {
    const LabelStatistics e = brute_force(im, l.label);
    EXPECT_EQ(l.num_voxels, e.num_voxels) << "label " << l.label;
    EXPECT_DOUBLE_EQ(l.volume, e.volume);
    EXPECT_LT((l.bounds.min - e.bounds.min).norm(), 1e-9) << l.bounds.min.transpose();
    EXPECT_LT((l.bounds.max - e.bounds.max).norm(), 1e-9) << l.bounds.max.transpose();
    labelled += l.num_voxels;
  }
  EXPECT_EQ(s.labels[1].num_voxels, 8 * 7 * 18);  // the box
  EXPECT_EQ(s.background_voxels + labelled, im.num_voxels());
  EXPECT_DOUBLE_EQ(s.voxel_volume, im.spacing.prod());
}

TEST(LabelMap, StatisticsAreExactInEveryFormat) {
  TempDir dir;
  const CtImage im = two_label_image();
  expect_statistics(im);
  test::write_nifti_labels(dir.path / "labels.nii.gz", im);
  test::write_mha_labels(dir.path / "labels.mha", im);
  test::write_nrrd_labels(dir.path / "labels.nrrd", im);
  for (const char* name : {"labels.nii.gz", "labels.mha", "labels.nrrd"}) {
    SCOPED_TRACE(name);
    const ImageReadResult r = read_label_map(dir.path / name);
    EXPECT_EQ(r.image.values, im.values);
    // NIfTI stores its sform in float32.
    EXPECT_LT((r.image.origin - im.origin).norm(), 1e-4);
    EXPECT_LT((r.image.spacing - im.spacing).norm(), 1e-5);
    EXPECT_LT((r.image.direction - im.direction).norm(), 1e-5);
    expect_statistics(r.image);
  }
}

TEST(LabelMap, AxisAlignedBoundsAreTheVoxelBoxes) {
  const CtImage im = test::make_label_image(
      {10, 8, 6}, Vec3(0.5, 2, 3), Vec3(-5, 10, 100), Mat3::Identity(),
      [](Index i, Index j, Index k) { return i >= 2 && i <= 6 && j == 3 && k >= 1 ? 7 : 0; });
  const LabelMapSummary s = label_statistics(im);
  ASSERT_EQ(s.labels.size(), 1u);
  EXPECT_EQ(s.labels[0].num_voxels, 5 * 1 * 5);
  EXPECT_DOUBLE_EQ(s.labels[0].volume, 25 * 0.5 * 2 * 3);
  EXPECT_TRUE(s.labels[0].bounds.min.isApprox(Vec3(-5 + 1.5 * 0.5, 10 + 2.5 * 2, 100 + 0.5 * 3)));
  EXPECT_TRUE(s.labels[0].bounds.max.isApprox(Vec3(-5 + 6.5 * 0.5, 10 + 3.5 * 2, 100 + 5.5 * 3)));
}

TEST(LabelMap, RefusesNonIntegerImages) {
  TempDir dir;
  CtImage im = two_label_image();
  im.values[im.linear_index(3, 4, 5)] = 2.5f;
  test::write_mha_labels(dir.path / "ok_as_int16.mha", im);  // int16 truncates 2.5 to 2
  EXPECT_NO_THROW(read_label_map(dir.path / "ok_as_int16.mha"));
  try {
    check_label_values(im, "ct.mha");
    FAIL() << "a value of 2.5 was accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where(), "ct.mha");
    EXPECT_NE(std::string(e.what()).find("not a label map: voxel (3, 4, 5) holds 2.5"),
              std::string::npos)
        << e.what();
  }
}

TEST(LabelMap, AbsentLabelNamesTheFileAndTheLabelsPresent) {
  const LabelMapSummary s = label_statistics(two_label_image());
  EXPECT_EQ(label_list(s), "1, 4");
  EXPECT_EQ(find_label(s, 4, "seg.nii.gz").num_voxels, 8 * 7 * 18);
  try {
    find_label(s, 3, "seg.nii.gz");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "seg.nii.gz: no label 3 in the label map; labels present: 1, 4");
  }
  EXPECT_THROW(find_label(s, 0, "seg.nii.gz"), InputError);
  EXPECT_THROW(extract_label_surface(two_label_image(), 3), InputError);
}

void expect_closed_manifold(const TriangleSurface& s, int euler) {
  const SurfaceDiagnosis d = diagnose_surface(s);
  EXPECT_TRUE(d.closed()) << d.num_boundary_edges << " boundary edges";
  EXPECT_TRUE(d.manifold()) << d.num_nonmanifold_edges << " edges, " << d.num_nonmanifold_vertices
                            << " vertices non-manifold";
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_FALSE(d.inside_out);
  EXPECT_GT(d.signed_volume, 0);
  EXPECT_EQ(d.num_components, 1);
  EXPECT_EQ(d.num_degenerate_triangles, 0);
  EXPECT_EQ(d.euler_characteristic, euler);
}

TEST(LabelSurface, BallIsAClosedSphereInThePhysicalFrame) {
  // An oblique, anisotropic, shifted frame: the surface must come out where
  // the ball is in LPS, not in index space.
  const Vec3 centre_ijk(16, 15, 11);
  const double radius_mm = 10.0;
  const Vec3 spacing(0.6, 0.7, 0.95);
  const CtImage im =
      test::make_label_image({33, 31, 24}, spacing, Vec3(-80, 35, 210),
                             rotation(Vec3(3, -1, 2), 40), [&](Index i, Index j, Index k) {
                               const Vec3 d = (Vec3(i, j, k) - centre_ijk).cwiseProduct(spacing);
                               return d.norm() <= radius_mm ? 3 : 0;
                             });
  const Vec3 centre = im.index_to_physical(centre_ijk);
  const LabelSurface staircase = extract_label_surface(im, 3, {.smoothing_iterations = 0});
  expect_closed_manifold(staircase.surface, 2);
  // The voxel faces enclose exactly the voxels.
  EXPECT_NEAR(staircase.report.surface_volume, staircase.report.mask_volume,
              1e-9 * staircase.report.mask_volume);
  EXPECT_EQ(staircase.report.mask_voxels, staircase.report.label_voxels);

  const LabelSurface smooth = extract_label_surface(im, 3);
  expect_closed_manifold(smooth.surface, 2);
  EXPECT_NEAR(smooth.report.surface_volume / smooth.report.mask_volume, 1.0, 0.03);
  double worst = 0;
  for (const Vec3& p : smooth.surface.points)
    worst = std::max(worst, std::abs((p - centre).norm() - radius_mm));
  EXPECT_LT(worst, 0.5) << "largest distance from the sphere of the ball, mm";
}

TEST(LabelSurface, DoubleTorusHasGenusTwo) {
  // Two tori whose rings overlap: one body with two holes, Euler characteristic -2.
  const auto a = test::torus(Vec3(15, 15, 8), 10, 4, 1), b = test::torus(Vec3(36, 15, 8), 10, 4, 1);
  const CtImage im = test::make_label_image(
      {52, 31, 17}, Vec3(0.6, 0.6, 0.6), Vec3(-7, 3, 11), rotation(Vec3(0, 0, 1), 15),
      [&](Index i, Index j, Index k) { return std::max(a(i, j, k), b(i, j, k)); });
  const LabelSurface s = extract_label_surface(im, 1);
  expect_closed_manifold(s.surface, -2);
  EXPECT_NEAR(s.report.surface_volume / s.report.mask_volume, 1.0, 0.03);
}

TEST(LabelSurface, TorusHasGenusOne) {
  const CtImage im =
      test::make_label_image({44, 44, 20}, Vec3(0.5, 0.5, 0.5), Vec3(1, 2, 3), Mat3::Identity(),
                             test::torus(Vec3(21.5, 21.5, 9.5), 13, 6, 2));
  for (int iterations : {0, 20}) {
    SCOPED_TRACE(iterations);
    const LabelSurface s = extract_label_surface(im, 2, {.smoothing_iterations = iterations});
    expect_closed_manifold(s.surface, 0);
    EXPECT_NEAR(s.report.surface_volume / s.report.mask_volume, 1.0, 0.03);
  }
}

TEST(LabelSurface, LeftHandedFrameStaysOutward) {
  Mat3 mirror = rotation(Vec3(0, 1, 1), 30);
  mirror.col(2) *= -1;  // det -1
  const CtImage im = test::make_label_image({20, 20, 20}, Vec3(1, 1, 2), Vec3(5, 5, 5), mirror,
                                            test::ball(Vec3(9.5, 9.5, 9.5), 6, 1));
  const LabelSurface s = extract_label_surface(im, 1);
  expect_closed_manifold(s.surface, 2);
  EXPECT_NEAR(s.report.surface_volume / s.report.mask_volume, 1.0, 0.03);
}

TEST(LabelSurface, VoxelsTouchingByAnEdgeOrACornerGiveAManifold) {
  // A path of voxels whose ends touch by an edge (0,0,0)-(1,1,0), and a
  // corner contact (2,2,1)-(1,1,0): 6-connected through the top.
  const std::set<std::array<Index, 3>> on = {{0, 0, 0}, {0, 0, 1}, {0, 1, 1}, {1, 1, 1},
                                             {1, 1, 0}, {2, 1, 1}, {2, 2, 1}, {2, 2, 2}};
  const CtImage im = test::make_label_image(
      {5, 5, 5}, Vec3(1, 1, 1), Vec3::Zero(), Mat3::Identity(), [&](Index i, Index j, Index k) {
        return i >= 1 && j >= 1 && k >= 1 && on.count({i - 1, j - 1, k - 1}) ? 1 : 0;
      });
  const LabelSurface s = extract_label_surface(im, 1, {.smoothing_iterations = 0});
  EXPECT_GT(s.report.split_vertices, 0);
  const SurfaceDiagnosis d = diagnose_surface(s.surface);
  EXPECT_TRUE(d.closed());
  EXPECT_TRUE(d.manifold());
  EXPECT_TRUE(d.orientation_consistent);
  EXPECT_NEAR(d.signed_volume, 8.0, 1e-12);
  EXPECT_EQ(d.num_components, 1);
}

TEST(LabelSurface, RandomVoxelSetsAlwaysGiveClosedManifolds) {
  std::mt19937 random(17);
  std::bernoulli_distribution coin(0.45);
  for (int trial = 0; trial < 20; ++trial) {
    SCOPED_TRACE(trial);
    const CtImage im = test::make_label_image(
        {9, 8, 7}, Vec3(1, 1.5, 0.5), Vec3(1, 2, 3), rotation(Vec3(1, 1, 0), 10.0 * trial),
        [&](Index, Index, Index) { return coin(random) ? 5 : 0; });
    for (int iterations : {0, 10}) {
      const LabelSurface s = extract_label_surface(im, 5, {.smoothing_iterations = iterations});
      const SurfaceDiagnosis d = diagnose_surface(s.surface);
      EXPECT_TRUE(d.closed());
      EXPECT_TRUE(d.manifold()) << "iterations " << iterations << ": " << d.num_nonmanifold_edges
                                << " edges, " << d.num_nonmanifold_vertices << " vertices";
      EXPECT_TRUE(d.orientation_consistent);
      EXPECT_EQ(d.num_components, 1);
      EXPECT_EQ(d.euler_characteristic % 2, 0);
      if (iterations == 0) {
        EXPECT_NEAR(d.signed_volume, s.report.mask_volume, 1e-9 * s.report.mask_volume);
      }
    }
  }
}

TEST(LabelSurface, SmallerPiecesAreDroppedAndCavitiesFilled) {
  // A hollow ball (a cavity of radius 3 inside radius 7) and a separate 2x2x2 cube.
  const CtImage im = test::make_label_image(
      {24, 20, 20}, Vec3::Ones(), Vec3::Zero(), Mat3::Identity(), [](Index i, Index j, Index k) {
        if (i >= 20 && i <= 21 && j >= 2 && j <= 3 && k >= 2 && k <= 3) return 1;
        const double r = (Vec3(i, j, k) - Vec3(9.5, 9.5, 9.5)).norm();
        return r <= 7 && r > 3 ? 1 : 0;
      });
  const LabelSurface s = extract_label_surface(im, 1);
  EXPECT_EQ(s.report.num_components, 2);
  EXPECT_EQ(s.report.dropped_voxels, 8);
  const auto solid = test::ball(Vec3(9.5, 9.5, 9.5), 7, 1);
  std::int64_t ball_voxels = 0;
  for (Index k = 0; k < 20; ++k)
    for (Index j = 0; j < 20; ++j)
      for (Index i = 0; i < 20; ++i) ball_voxels += solid(i, j, k);
  EXPECT_EQ(s.report.mask_voxels, ball_voxels);
  EXPECT_EQ(s.report.filled_voxels, s.report.mask_voxels - (s.report.label_voxels - 8));
  expect_closed_manifold(s.surface, 2);
  // Kept as they are: two surfaces around the ball and the cavity, and the cube's.
  const LabelSurface raw = extract_label_surface(
      im, 1, {.mask = {.keep_largest_component = false, .fill_cavities = false}});
  EXPECT_EQ(diagnose_surface(raw.surface).num_components, 3);
}

TEST(LabelSurface, NiftiFileGivesTheSameSurfaceAsTheImageInMemory) {
  TempDir dir;
  const CtImage im = two_label_image();
  test::write_nifti_labels(dir.path / "labels.nii", im);
  const LabelSurface a = extract_label_surface(im, 1);
  const LabelSurface b = extract_label_surface(read_label_map(dir.path / "labels.nii").image, 1);
  // The same vertices; a quad's diagonal may differ where both are as long.
  ASSERT_EQ(a.surface.num_points(), b.surface.num_points());
  EXPECT_NEAR(a.report.surface_volume, b.report.surface_volume, 1e-3 * a.report.surface_volume);
  double worst = 0;
  for (Index p = 0; p < a.surface.num_points(); ++p)
    worst = std::max(worst, (a.surface.points[p] - b.surface.points[p]).norm());
  EXPECT_LT(worst, 1e-3);
}

TEST(LabelMesh, BallLabelMeshesValidWithItsVolume) {
  const CtImage im = test::make_label_image({30, 30, 30}, Vec3(0.8, 0.8, 0.8), Vec3(-10, 20, 5),
                                            rotation(Vec3(1, 0, 1), 20),
                                            test::ball(Vec3(14.5, 14.5, 14.5), 11, 1));
  const LabelSurface s = extract_label_surface(im, 1);
  PhaseLog log;
  const MeshSurfaceResult r = mesh_surface(s.surface, {}, log);
  EXPECT_EQ(r.summary.num_invalid, 0);
  EXPECT_GT(r.mesh.num_hexes(), 1000);
  EXPECT_NEAR(r.fit.volume / s.report.mask_volume, 1.0, 0.04);
}

}  // namespace
}  // namespace femesh

namespace femesh {
namespace {

// The right proximal femur of the shared CT as a label map: the voxels of
// the CT (its real, RAS or LPS, geometry) whose centres lie inside
// ct_femur_right.stl, which was segmented from that CT and overlays it in LPS.
// From the NIfTI (RAS) and the MetaImage (LPS) copies the label and its
// surface must be the same, and lie on the reference femur.
bool inside_by_parity(const RaySurfaceIndex& rays, const Vec3& p, double reach) {
  const Vec3 dir = Vec3(1, 0.31, 0.17).normalized();
  Vec3 from = p;
  int crossings = 0;
  while (const auto hit = rays.first_hit(from, p + reach * dir)) {
    ++crossings;
    from = hit->point + 1e-6 * dir;
  }
  return crossings % 2 == 1;
}

TEST(LabelSurface, SharedCtFemurLabelLiesOnTheReferenceFemur) {
  const fs::path data = FEMESH_SHARED_DATA;
  const fs::path nii = data / "ct/example_ct.nii.gz", mha = data / "ct/example_ct_LPS.mha",
                 stl = data / "surfaces/ct_femur_right.stl";
  if (!fs::exists(nii) || !fs::exists(mha) || !fs::exists(stl))
    GTEST_SKIP() << "shared CT or femur not found in " << data;
  const TriangleSurface femur = read_surface(stl).surface;
  const RaySurfaceIndex rays(femur);
  const Bounds box = femur.bounds();
  auto label_femur = [&](CtImage im) {
    for (Index k = 0; k < im.dims[2]; ++k)
      for (Index j = 0; j < im.dims[1]; ++j)
        for (Index i = 0; i < im.dims[0]; ++i) {
          const Vec3 p = im.index_to_physical(Vec3(i, j, k));
          const bool in_box =
              (p.array() >= box.min.array()).all() && (p.array() <= box.max.array()).all();
          im.values[im.linear_index(i, j, k)] =
              in_box && inside_by_parity(rays, p, 2 * box.diagonal()) ? 8.0f : 0.0f;
        }
    return im;
  };
  const CtImage from_nii = label_femur(read_image(nii));
  const CtImage from_mha = label_femur(read_image(mha));
  const LabelSurface a = extract_label_surface(from_nii, 8);
  const LabelSurface b = extract_label_surface(from_mha, 8);
  expect_closed_manifold(a.surface, 2);
  EXPECT_EQ(a.report.mask_voxels, b.report.mask_voxels);
  EXPECT_EQ(label_statistics(from_nii).labels.at(0).num_voxels,
            label_statistics(from_mha).labels.at(0).num_voxels);
  const Bounds ba = a.surface.bounds(), bb = b.surface.bounds();
  EXPECT_LT((ba.min - bb.min).norm(), 1e-3);
  EXPECT_LT((ba.max - bb.max).norm(), 1e-3);

  const ClosestPointIndex index(femur);
  double sum = 0;
  for (const Vec3& p : a.surface.points) sum += std::sqrt(index.closest(p).distance_squared);
  const double mean = sum / static_cast<double>(a.surface.num_points());
  const double voxel = from_nii.spacing.maxCoeff();
  EXPECT_LT(mean, 0.5 * voxel) << "mean distance to the reference femur, mm";
  const double reference = diagnose_surface(femur).enclosed_volume;
  EXPECT_NEAR(a.report.surface_volume / reference, 1.0, 0.05)
      << a.report.surface_volume << " vs " << reference << " mm3";
  std::cout << "femur label: " << a.report.mask_voxels << " voxels, volume "
            << a.report.surface_volume << " mm3 (voxels " << a.report.mask_volume << ", reference "
            << reference << "), mean distance " << mean << " mm\n";
}

}  // namespace
}  // namespace femesh
