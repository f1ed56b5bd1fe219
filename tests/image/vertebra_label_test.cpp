// A vertebra-like label map meshed as a user meshes one: `femesh mesh
// X.nii.gz --label N --json`. The label is made here from the vertebra-like
// ring of surface/sample_shapes (genus 1: the vertebral foramen), voxelised in
// an oblique, anisotropic, shifted frame and written as NIfTI beside a second
// label touching it. Asserted on the CLI's own output: every hex valid, the
// mesh boundary's Euler characteristic that of the ring (0: the foramen kept
// open) and the label surface's, the mesh volume within 2 % of the label's
// voxels, and the written .vtu read back with as many hexes, all valid.
#include <fmt/format.h>
#include <gtest/gtest.h>
#include <unistd.h>

#include <array>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <nlohmann/json.hpp>

#include "femesh/io/read_hex_mesh.hpp"
#include "femesh/mesh/ray_surface_index.hpp"
#include "femesh/quality/hex_quality.hpp"
#include "femesh/surface/diagnose_surface.hpp"
#include "femesh/surface/sample_shapes.hpp"
#include "support/label_maps.hpp"

namespace femesh {
namespace {

namespace fs = std::filesystem;

struct TempDir {
  fs::path path =
      fs::temp_directory_path() / ("femesh_vertebra_label_" + std::to_string(::getpid()));
  TempDir() { fs::create_directories(path); }
  ~TempDir() { fs::remove_all(path); }
};

// Inside by the parity of the crossings of one oblique ray (the surface is
// closed and manifold; the direction avoids the grid's planes).
bool inside(const RaySurfaceIndex& rays, const Vec3& p, double reach) {
  const Vec3 dir = Vec3(1, 0.31, 0.17).normalized();
  Vec3 from = p;
  int crossings = 0;
  while (const auto hit = rays.first_hit(from, p + reach * dir)) {
    ++crossings;
    from = hit->point + 1e-7 * dir;
  }
  return crossings % 2 == 1;
}

// Runs the command, returns its exit status and standard output.
std::pair<int, std::string> run(const std::string& command) {
  std::string out;
  FILE* pipe = ::popen(command.c_str(), "r");
  if (pipe == nullptr) return {-1, out};
  std::array<char, 4096> buffer{};
  size_t n = 0;
  while ((n = std::fread(buffer.data(), 1, buffer.size(), pipe)) > 0) out.append(buffer.data(), n);
  const int status = ::pclose(pipe);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, out};
}

TEST(VertebraLabelMap, MeshesValidKeepingTheForamenAndTheVolume) {
  const TriangleSurface ring = make_vertebra_like();
  const SurfaceDiagnosis ring_d = diagnose_surface(ring);
  ASSERT_EQ(ring_d.euler_characteristic, 0) << "the vertebra-like ring is of genus 1";
  const RaySurfaceIndex rays(ring);
  const Bounds b = ring.bounds();
  const Vec3 spacing(0.6, 0.7, 0.8);
  const Vec3 low = b.min - 2 * spacing;  // two background voxels on every side
  std::array<Index, 3> dims{};
  for (int a = 0; a < 3; ++a)
    dims[a] = static_cast<Index>(std::ceil((b.max[a] - b.min[a]) / spacing[a])) + 5;
  const double reach = 2 * b.diagonal();
  constexpr int kVertebra = 7, kNeighbour = 3;
  // The image frame is a rotation and shift of the shape's (the label's
  // volume and topology are the shape's voxelised); label 3, a slab below the
  // body, touches the vertebra's voxels without being part of it.
  const Mat3 direction = Eigen::AngleAxisd(0.4, Vec3(1, -2, 0.5).normalized()).toRotationMatrix();
  const CtImage im = test::make_label_image(
      dims, spacing, Vec3(-31.5, 12.25, 140), direction, [&](Index i, Index j, Index k) {
        const Vec3 x = low + spacing.cwiseProduct(Vec3(double(i), double(j), double(k)));
        if (inside(rays, x, reach)) return kVertebra;
        return k < 2 ? kNeighbour : 0;
      });
  Index voxels = 0;
  for (float v : im.values) voxels += v == kVertebra ? 1 : 0;
  const double label_volume = double(voxels) * spacing.prod();
  ASSERT_GT(voxels, 10000);

  TempDir dir;
  const fs::path nii = dir.path / "vertebra_labels.nii.gz";
  test::write_nifti_labels(nii, im);
  const fs::path vtu = dir.path / "vertebra.vtu";
  const auto [status, out] = run(fmt::format("'{}' mesh '{}' --label {} -o '{}' --json --quiet",
                                             FEMESH_EXE, nii.string(), kVertebra, vtu.string()));
  ASSERT_EQ(status, 0) << out;
  const nlohmann::json j = nlohmann::json::parse(out);
  EXPECT_EQ(j["label"], kVertebra);
  EXPECT_EQ(j["method"]["name"], "grid") << j["method"].dump();
  EXPECT_EQ(j["quality"]["num_invalid"], 0);
  EXPECT_GT(j["quality"]["metrics"]["scaled_jacobian"]["min"].get<double>(), 0.0);
  EXPECT_EQ(j["topology"]["surface_euler_characteristic"], 0) << j["topology"].dump();
  EXPECT_EQ(j["topology"]["boundary_euler_characteristic"], 0) << j["topology"].dump();
  EXPECT_TRUE(j["topology"]["kept"].get<bool>());
  const double mesh_volume = j["fit"]["volume"].get<double>();
  EXPECT_NEAR(mesh_volume / label_volume, 1.0, 0.02)
      << mesh_volume << " mm3 meshed, " << label_volume << " mm3 of label voxels";
  EXPECT_EQ(j["extraction"]["mask_voxels"], voxels);
  std::cout << "vertebra-like label: " << voxels << " voxels, " << j["mesh"]["hexes"]
            << " hexes, min SJ " << j["quality"]["metrics"]["scaled_jacobian"]["min"]
            << ", volume " << mesh_volume / label_volume << " of the label's\n";
  // The written mesh, read back: the reported hexes, each proven valid
  // (det J's Bernstein coefficients all positive) by femesh's own check.
  const HexMesh mesh = read_hex_mesh(vtu);
  EXPECT_EQ(mesh.num_hexes(), j["mesh"]["hexes"].get<Index>());
  EXPECT_GT(mesh.num_hexes(), 1000);
  const HexQuality q = compute_hex_quality(mesh.nodes, mesh.hexes);
  Index invalid = 0;
  for (Index h = 0; h < mesh.num_hexes(); ++h) invalid += q.valid(static_cast<size_t>(h)) ? 0 : 1;
  EXPECT_EQ(invalid, 0);
}

}  // namespace
}  // namespace femesh
