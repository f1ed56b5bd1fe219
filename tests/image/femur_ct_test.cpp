// The right femur of the shared CT: meshed from its segmentation, sampled
// from the NIfTI and from the MetaImage copy.
#include <gtest/gtest.h>

#include <filesystem>

#include "femesh/image/read_image.hpp"
#include "femesh/image/sample_elements.hpp"
#include "femesh/mesh/mesh_surface.hpp"
#include "femesh/surface/read_surface.hpp"
#include "image_test_support.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;
const fs::path kData = FEMESH_SHARED_DATA;

const HexMesh& femur_mesh() {
  static const HexMesh mesh = [] {
    const LoadedSurface s = read_surface(kData / "surfaces/ct_femur_right.stl");
    MeshSurfaceOptions options;
    options.block.alignment = BlockAlignment::principal;
    options.seeds.element_size = 4.5;
    PhaseLog log;
    return mesh_surface(s.surface, options, log).mesh;
  }();
  return mesh;
}

class FemurCt : public ::testing::Test {
 protected:
  void SetUp() override {
    for (const char* f :
         {"ct/example_ct.nii.gz", "ct/example_ct_LPS.mha", "surfaces/ct_femur_right.stl"}) {
      if (!fs::exists(kData / f)) GTEST_SKIP() << "shared data not found: " << kData / f;
    }
  }
};

TEST_F(FemurCt, NiftiAndMetaImageGiveTheSameValues) {
  const CtImage nii = read_image(kData / "ct/example_ct.nii.gz");
  const CtImage mha = read_image(kData / "ct/example_ct_LPS.mha");
  const DensityModulus dm = test::test_density_modulus();
  for (SamplingMethod method : {SamplingMethod::voxel_mean, SamplingMethod::gauss_hu}) {
    const ElementCtValues a = sample_elements(femur_mesh(), nii, dm, {.method = method});
    const ElementCtValues b = sample_elements(femur_mesh(), mha, dm, {.method = method});
    ASSERT_EQ(a.hu.size(), b.hu.size());
    for (size_t h = 0; h < a.hu.size(); ++h) {
      ASSERT_NEAR(a.hu[h], b.hu[h], 1e-3) << sampling_method_name(method) << " element " << h;
      ASSERT_EQ(a.num_voxels[h], b.num_voxels[h]);
    }
  }
}

TEST_F(FemurCt, ModuliArePlausibleAndTheShellIsStifferThanTheCore) {
  const HexMesh& mesh = femur_mesh();
  ASSERT_GT(mesh.num_hexes(), 500);
  const CtImage ct = read_image(kData / "ct/example_ct_LPS.mha");
  const DensityModulus dm = test::test_density_modulus();
  const ElementCtValues v = sample_elements(mesh, ct, dm, {.method = SamplingMethod::gauss_hu});
  // Bone: the mean HU is that of bone, not of air (-1000) nor metal.
  double hu_sum = 0;
  for (double hu : v.hu) hu_sum += hu;
  const double hu_mean = hu_sum / static_cast<double>(v.hu.size());
  EXPECT_GT(hu_mean, 100.0);
  EXPECT_LT(hu_mean, 1500.0);
  for (double e : v.modulus) {
    EXPECT_GE(e, dm.law.min_modulus);
    EXPECT_LT(e, 25000.0);  // cortical bone is at most ~20 GPa
  }
  // Shell: elements with a node on the surface; core: the others.
  double shell = 0, core = 0;
  Index num_shell = 0, num_core = 0;
  for (Index h = 0; h < mesh.num_hexes(); ++h) {
    bool on_surface = false;
    for (Index n : mesh.hexes[h]) on_surface = on_surface || mesh.node_on_surface[n] != 0;
    (on_surface ? shell : core) += v.modulus[h];
    ++(on_surface ? num_shell : num_core);
  }
  ASSERT_GT(num_core, 0);
  ASSERT_GT(num_shell, 0);
  EXPECT_GT(shell / num_shell, core / num_core)
      << "shell " << shell / num_shell << " MPa, core " << core / num_core << " MPa";
  EXPECT_EQ(v.metal.num_voxels, 0) << "the right femur has no implant";
}

}  // namespace
}  // namespace femesh
