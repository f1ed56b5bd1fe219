// sample_elements: exact answers on synthetic images, orientation, coverage.
#include "femesh/image/sample_elements.hpp"

#include <gtest/gtest.h>

#include <numeric>

#include "femesh/core/error.hpp"
#include "femesh/image/material_bins.hpp"
#include "image_test_support.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

using test::make_image;
using test::structured_hex_grid;
using test::test_density_modulus;

constexpr SamplingMethod kAllMethods[] = {SamplingMethod::voxel_mean, SamplingMethod::voxel_median,
                                          SamplingMethod::voxel_max, SamplingMethod::gauss_hu,
                                          SamplingMethod::gauss_modulus};

// A grid of cells `cell` voxels wide whose faces lie half-way between voxel
// centres (index -0.5 + cell * n), in physical space of `im`.
HexMesh aligned_grid(const CtImage& im, int nx, int ny, int nz, double cell, double jitter = 0.0) {
  HexMesh m = structured_hex_grid(nx, ny, nz, {.cell_size = 1.0, .jitter = jitter, .seed = 7});
  // Boundary nodes unjittered (jitter < 0.5: rounding restores them), so the
  // grid fills exactly the box it was made for.
  for (size_t n = 0; n < m.nodes.size(); ++n) {
    if (m.node_on_surface[n] != 0) m.nodes[n] = m.nodes[n].array().round();
  }
  for (Vec3& p : m.nodes) p = im.index_to_physical(Vec3::Constant(-0.5) + cell * p);
  return m;
}

TEST(SampleElements, UniformImageGivesOneModulusEverywhere) {
  const DensityModulus dm = test_density_modulus();
  const CtImage im = make_image({20, 18, 16}, Vec3(0.7, 0.8, 1.1), Vec3(-3, 4, 10),
                                Mat3::Identity(), [](Index, Index, Index) { return 1200.0f; });
  // Jittered cells of about 3 voxels: irregular hexes.
  const HexMesh mesh = aligned_grid(im, 5, 5, 4, 3.5, 0.2);
  const double expected = dm.modulus(1200.0);
  for (SamplingMethod method : kAllMethods) {
    const ElementCtValues v = sample_elements(mesh, im, dm, {.method = method});
    ASSERT_EQ(v.modulus.size(), mesh.hexes.size());
    for (size_t h = 0; h < v.modulus.size(); ++h) {
      EXPECT_NEAR(v.hu[h], 1200.0, 1e-9) << sampling_method_name(method) << " element " << h;
      EXPECT_NEAR(v.modulus[h], expected, 1e-9 * expected) << sampling_method_name(method);
    }
  }
}

TEST(SampleElements, LinearRampVoxelMeanIsTheCentroidValue) {
  const DensityModulus dm = test_density_modulus();
  // HU linear in the index; axis-aligned cells of 4 voxels centred on voxel
  // centres' symmetric sets (faces at half-integers).
  auto ramp = [](double i, double j, double k) { return 100.0 + 7.0 * i + 3.0 * j + 5.0 * k; };
  const CtImage im =
      make_image({24, 20, 16}, Vec3(0.5, 1.25, 2.0), Vec3(10, -20, 30), Mat3::Identity(),
                 [&](Index i, Index j, Index k) { return float(ramp(i, j, k)); });
  const HexMesh mesh = aligned_grid(im, 6, 5, 4, 4.0);
  const ElementCtValues mean =
      sample_elements(mesh, im, dm, {.method = SamplingMethod::voxel_mean});
  const ElementCtValues median =
      sample_elements(mesh, im, dm, {.method = SamplingMethod::voxel_median});
  const ElementCtValues gauss = sample_elements(mesh, im, dm, {.method = SamplingMethod::gauss_hu});
  EXPECT_EQ(mean.num_fallback, 0);
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    Vec3 c = Vec3::Zero();
    for (Index n : mesh.hexes[h]) c += im.physical_to_index(mesh.nodes[n]) / 8.0;
    const double at_centroid = ramp(c[0], c[1], c[2]);
    EXPECT_EQ(mean.num_voxels[h], 64);
    EXPECT_NEAR(mean.hu[h], at_centroid, 1e-9) << "element " << h;
    EXPECT_NEAR(median.hu[h], at_centroid, 1e-9) << "element " << h;
    // Inside the voxel centres' hull the interpolant is the ramp itself, and
    // Gauss integration of a linear field is exact; the outer half voxel
    // holds the edge value, so only interior elements are compared.
    const auto ijk = mesh.hex_ijk[h];
    const bool interior =
        ijk[0] > 0 && ijk[1] > 0 && ijk[2] > 0 && ijk[0] < 5 && ijk[1] < 4 && ijk[2] < 3;
    if (interior) EXPECT_NEAR(gauss.hu[h], at_centroid, 1e-9) << "element " << h;
  }
}

TEST(SampleElements, VoxelsInsideAreExactNotTheBoundingBox) {
  // One sheared (parallelepiped) element: its inside is {A xi + c, |xi| <= 1},
  // checked here by brute force; its bounding box holds many more centres.
  const DensityModulus dm = test_density_modulus();
  const CtImage im = make_image({30, 30, 30}, Vec3::Ones(), Vec3::Zero(), Mat3::Identity(),
                                [](Index i, Index, Index) { return float(i); });
  Mat3 a;
  a << 6, 3, 0, 0, 5, 2, 1, 0, 4;  // columns: half edge vectors
  const Vec3 c(14.3, 15.1, 13.7);
  HexMesh mesh;
  const int sx[8] = {-1, 1, 1, -1, -1, 1, 1, -1}, sy[8] = {-1, -1, 1, 1, -1, -1, 1, 1},
            sz[8] = {-1, -1, -1, -1, 1, 1, 1, 1};
  for (int n = 0; n < 8; ++n) mesh.nodes.push_back(c + a * Vec3(sx[n], sy[n], sz[n]));
  mesh.hexes.push_back({0, 1, 2, 3, 4, 5, 6, 7});
  const ElementCtValues v = sample_elements(mesh, im, dm, {.method = SamplingMethod::voxel_mean});
  const Mat3 inv = a.inverse();
  int count = 0, in_box = 0;
  double sum = 0;
  for (int k = 0; k < 30; ++k)
    for (int j = 0; j < 30; ++j)
      for (int i = 0; i < 30; ++i) {
        const Vec3 xi = inv * (Vec3(i, j, k) - c);
        if (xi.cwiseAbs().maxCoeff() <= 1.0) {
          ++count;
          sum += i;
        }
        if (std::abs(i - c[0]) <= 9 && std::abs(j - c[1]) <= 7 && std::abs(k - c[2]) <= 5) ++in_box;
      }
  EXPECT_EQ(v.num_voxels[0], count);
  EXPECT_LT(count, in_box * 3 / 4);  // the bounding box would count far more
  EXPECT_NEAR(v.hu[0], sum / count, 1e-9);
}

TEST(SampleElements, RegionsSplitAlongElementFacesGiveExactlyTheExpectedBins) {
  const DensityModulus dm = test_density_modulus();
  // Three slabs along i of 8 voxels each: 200, 800, 1400 HU; cells of 4
  // voxels, so every element lies in one slab.
  const CtImage im = make_image({24, 8, 8}, Vec3(1, 1, 1), Vec3::Zero(), Mat3::Identity(),
                                [](Index i, Index, Index) {
                                  return i < 8 ? 200.0f : i < 16 ? 800.0f : 1400.0f;
                                });
  const HexMesh mesh = aligned_grid(im, 6, 2, 2, 4.0);
  for (SamplingMethod method :
       {SamplingMethod::voxel_mean, SamplingMethod::voxel_median, SamplingMethod::voxel_max}) {
    const ElementCtValues v = sample_elements(mesh, im, dm, {.method = method});
    const MaterialBins bins =
        bin_materials(v.modulus, v.density, {.method = BinningMethod::equal_width, .num_bins = 3});
    ASSERT_EQ(bins.bins.size(), 3u) << sampling_method_name(method);
    const double hu[3] = {200, 800, 1400};
    for (int b = 0; b < 3; ++b) {
      EXPECT_EQ(bins.bins[b].num_elements, 8);
      EXPECT_DOUBLE_EQ(bins.bins[b].modulus, dm.modulus(hu[b]));
    }
    for (size_t h = 0; h < mesh.hexes.size(); ++h) {
      EXPECT_EQ(bins.element_bin[h], mesh.hex_ijk[h][0] / 2) << "element " << h;
    }
    // Explicit boundaries between the three moduli give the same bins.
    const MaterialBins explicit_bins =
        bin_materials(v.modulus, v.density,
                      {.method = BinningMethod::boundaries,
                       .boundaries = {0.5 * (dm.modulus(200) + dm.modulus(800)),
                                      0.5 * (dm.modulus(800) + dm.modulus(1400))}});
    EXPECT_EQ(explicit_bins.element_bin, bins.element_bin);
  }
}

// The image `im` stored with flipped and permuted axes: the same voxels at
// the same physical places, another index order and direction matrix.
CtImage reoriented(const CtImage& im) {
  // New index (a, b, c) = (j, nx-1-i, nz-1-k): axes permuted and two flipped.
  CtImage out;
  out.dims = {im.dims[1], im.dims[0], im.dims[2]};
  out.spacing = Vec3(im.spacing[1], im.spacing[0], im.spacing[2]);
  const Mat3 d = im.direction;
  out.direction.col(0) = d.col(1);
  out.direction.col(1) = -d.col(0);
  out.direction.col(2) = -d.col(2);
  out.origin = im.index_to_physical(Vec3(im.dims[0] - 1, 0, im.dims[2] - 1));
  out.values.resize(im.values.size());
  for (Index c = 0; c < out.dims[2]; ++c)
    for (Index b = 0; b < out.dims[1]; ++b)
      for (Index a = 0; a < out.dims[0]; ++a) {
        const Index i = im.dims[0] - 1 - b, j = a, k = im.dims[2] - 1 - c;
        out.values[out.linear_index(a, b, c)] = im.at(i, j, k);
      }
  return out;
}

TEST(SampleElements, FlippedAndPermutedAxesGiveTheSameValues) {
  const DensityModulus dm = test_density_modulus();
  const CtImage identity = make_image(
      {22, 17, 13}, Vec3(0.6, 0.9, 1.3), Vec3(-5, 2, 40), Mat3::Identity(),
      [](Index i, Index j, Index k) { return float((i * 37 + j * 11 + k * 53) % 97) * 15.0f; });
  const CtImage flipped = reoriented(identity);
  EXPECT_NEAR(flipped.direction.determinant(), -1.0, 1e-12);  // a reflection, not a rotation
  // The same voxel at the same place (the construction is right).
  EXPECT_NEAR(flipped.at(3, 4, 5),
              identity.at(identity.dims[0] - 1 - 4, 3, identity.dims[2] - 1 - 5), 0);
  EXPECT_TRUE(flipped.index_to_physical(Vec3(3, 4, 5))
                  .isApprox(identity.index_to_physical(
                      Vec3(identity.dims[0] - 1 - 4, 3, identity.dims[2] - 1 - 5))));
  const HexMesh mesh = aligned_grid(identity, 5, 4, 3, 3.7, 0.25);
  for (SamplingMethod method : kAllMethods) {
    const ElementCtValues a = sample_elements(mesh, identity, dm, {.method = method});
    const ElementCtValues b = sample_elements(mesh, flipped, dm, {.method = method});
    for (size_t h = 0; h < mesh.hexes.size(); ++h) {
      EXPECT_NEAR(a.hu[h], b.hu[h], 1e-6) << sampling_method_name(method) << " element " << h;
      EXPECT_NEAR(a.modulus[h], b.modulus[h], 1e-6 * a.modulus[h]) << sampling_method_name(method);
      EXPECT_EQ(a.num_voxels[h], b.num_voxels[h]);
    }
  }
}

TEST(SampleElements, MeshInRasGivesTheSameValuesAsInLps) {
  const DensityModulus dm = test_density_modulus();
  const CtImage im =
      make_image({16, 16, 16}, Vec3::Ones(), Vec3(-8, -8, 0), Mat3::Identity(),
                 [](Index i, Index j, Index k) { return float(i + 10 * j + 100 * k); });
  const HexMesh lps = aligned_grid(im, 4, 4, 4, 4.0, 0.2);
  HexMesh ras = lps;
  for (Vec3& p : ras.nodes) p = convert_point(p, Frame::lps, Frame::ras);
  const ElementCtValues a = sample_elements(lps, im, dm, {.method = SamplingMethod::gauss_hu});
  const ElementCtValues b =
      sample_elements(ras, im, dm, {.method = SamplingMethod::gauss_hu, .mesh_frame = Frame::ras});
  for (size_t h = 0; h < lps.hexes.size(); ++h) EXPECT_NEAR(a.hu[h], b.hu[h], 1e-9);
  // Taken as LPS, the RAS mesh lies elsewhere: refused, not sampled.
  EXPECT_THROW(sample_elements(ras, im, dm), InputError);
}

TEST(SampleElements, SmallElementsFallBackToGaussIntegration) {
  const DensityModulus dm = test_density_modulus();
  const CtImage im =
      make_image({10, 10, 10}, Vec3::Ones(), Vec3::Zero(), Mat3::Identity(),
                 [](Index i, Index j, Index k) { return float(50 * i + 7 * j + k); });
  // Cells of 0.5 voxel: one in 8 holds a centre on its corner region, most none.
  HexMesh mesh = structured_hex_grid(8, 8, 8, {.cell_size = 0.5, .origin = Vec3(2.1, 2.1, 2.1)});
  const ElementCtValues voxel =
      sample_elements(mesh, im, dm, {.method = SamplingMethod::voxel_mean});
  const ElementCtValues gauss = sample_elements(mesh, im, dm, {.method = SamplingMethod::gauss_hu});
  Index empty = 0;
  for (size_t h = 0; h < mesh.hexes.size(); ++h) {
    if (voxel.num_voxels[h] == 0) {
      ++empty;
      EXPECT_DOUBLE_EQ(voxel.hu[h], gauss.hu[h]);
    }
  }
  EXPECT_GT(empty, 0);
  EXPECT_LT(empty, mesh.num_hexes());
  EXPECT_EQ(voxel.num_fallback, empty);
  EXPECT_EQ(gauss.num_fallback, 0);
}

TEST(SampleElements, MeshOutsideOrPartlyOutsideTheImageIsRefused) {
  const DensityModulus dm = test_density_modulus();
  const CtImage im = make_image({10, 10, 10}, Vec3::Ones(), Vec3::Zero(), Mat3::Identity(),
                                [](Index, Index, Index) { return 500.0f; });
  const HexMesh outside = structured_hex_grid(2, 2, 2, {.origin = Vec3(50, 50, 50)});
  try {
    sample_elements(outside, im, dm);
    FAIL() << "a mesh outside the image must be refused";
  } catch (const InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("does not overlap"), std::string::npos) << what;
    EXPECT_NE(what.find("mesh bounds [50, 50, 50] .. [52, 52, 52]"), std::string::npos) << what;
    EXPECT_NE(what.find("image bounds [-0.5, -0.5, -0.5] .. [9.5, 9.5, 9.5]"), std::string::npos)
        << what;
  }
  const HexMesh partly = structured_hex_grid(4, 2, 2, {.cell_size = 1.0, .origin = Vec3(7, 2, 2)});
  try {
    sample_elements(partly, im, dm);
    FAIL() << "a mesh partly outside the image must be refused";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("only partly"), std::string::npos) << e.what();
  }
  // Exactly on the image's box is inside.
  const HexMesh on_box =
      structured_hex_grid(2, 2, 2, {.cell_size = 5.0, .origin = Vec3(-0.5, -0.5, -0.5)});
  EXPECT_NO_THROW(sample_elements(on_box, im, dm));
}

TEST(SampleElements, MetalVoxelsInsideElementsAreCounted) {
  const DensityModulus dm = test_density_modulus();
  CtImage im = make_image({20, 20, 20}, Vec3::Ones(), Vec3::Zero(), Mat3::Identity(),
                          [](Index, Index, Index) { return 400.0f; });
  im.values[im.linear_index(5, 6, 7)] = 5000;
  im.values[im.linear_index(6, 6, 7)] = 3500;
  im.values[im.linear_index(18, 18, 18)] = 9000;  // outside the mesh: not counted
  const HexMesh mesh =
      structured_hex_grid(3, 3, 3, {.cell_size = 4.0, .origin = Vec3(0.3, 0.3, 0.3)});
  const ElementCtValues v = sample_elements(mesh, im, dm, {.method = SamplingMethod::gauss_hu});
  EXPECT_EQ(v.metal.num_voxels, 2);
  EXPECT_EQ(v.metal.num_elements, 1);
  EXPECT_DOUBLE_EQ(v.metal.max_hu, 5000);
  EXPECT_TRUE(v.metal.bounds.min.isApprox(Vec3(5, 6, 7)));
  EXPECT_TRUE(v.metal.bounds.max.isApprox(Vec3(6, 6, 7)));
  const ElementCtValues none =
      sample_elements(mesh, im, dm, {.method = SamplingMethod::gauss_hu, .metal_threshold = 6000});
  EXPECT_EQ(none.metal.num_voxels, 0);
}

TEST(SampleElements, GaussModulusIntegratesTheModulus) {
  // Two halves 0 and 1000 HU; an element straddling the face integrates E,
  // which is not E of the mean HU (the power law is convex).
  const DensityModulus dm = test_density_modulus();
  const CtImage im = make_image({4, 2, 2}, Vec3::Ones(), Vec3::Zero(), Mat3::Identity(),
                                [](Index i, Index, Index) { return i < 2 ? 0.0f : 1000.0f; });
  const HexMesh mesh = structured_hex_grid(1, 1, 1, {.cell_size = 1.0, .origin = Vec3(1, 0, 0)});
  const ElementCtValues hu =
      sample_elements(mesh, im, dm, {.method = SamplingMethod::gauss_hu, .gauss_points = 5});
  const ElementCtValues e =
      sample_elements(mesh, im, dm, {.method = SamplingMethod::gauss_modulus, .gauss_points = 5});
  EXPECT_NEAR(hu.hu[0], 500.0, 1e-9);  // a linear ramp between the centres, symmetric
  EXPECT_NEAR(e.hu[0], 500.0, 1e-9);
  EXPECT_GT(e.modulus[0], hu.modulus[0]);
  // The exact mean of E over the ramp: integral of 6850 (0.8 t)^1.49 dt on [0, 1].
  const double exact = 6850.0 * std::pow(0.8, 1.49) / 2.49;
  EXPECT_NEAR(e.modulus[0], exact, 2e-3 * exact);
}

}  // namespace
}  // namespace femesh
