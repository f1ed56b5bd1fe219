// for_each_voxel_inside_hex (the scan of the voxel sampling methods) against
// brute force: full Newton to 1e-12 on every centre of the bounding box, on
// randomly distorted and strongly non-affine valid hexes. Both ways of the
// scan (rows by crossings, Newton per centre) are compared, the latter alone
// on every centre too.
#include <fmt/format.h>
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "femesh/image/voxels_inside_hex.hpp"

namespace femesh {
namespace {

constexpr std::array<Index, 3> kDims{1000, 1000, 1000};
constexpr int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                             {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

// det J of one sign on a 7^3 grid of the closed cube (corners included):
// positive, or negative for a mirrored element.
bool valid(const HexTrilinearMap& map) {
  int positive = 0, negative = 0;
  for (int c = 0; c <= 6; ++c)
    for (int b = 0; b <= 6; ++b)
      for (int a = 0; a <= 6; ++a) {
        const double det = map.jacobian(Vec3(a, b, c) / 3.0 - Vec3::Ones()).determinant();
        positive += det > 0 ? 1 : 0;
        negative += det < 0 ? 1 : 0;
      }
  return positive == 343 || negative == 343;
}

void add_stats(VoxelScanStats& a, const VoxelScanStats& b) {
  a.voxels += b.voxels;
  a.newton_voxels += b.newton_voxels;
  a.evaluations += b.evaluations;
  a.fallbacks += b.fallbacks;
  a.rows += b.rows;
  a.crossing_rows += b.crossing_rows;
  a.certified += b.certified;
  a.elements += b.elements;
}

struct Comparison {
  std::int64_t voxels = 0;  // centres of the bounding box
  std::int64_t inside = 0;  // inside by the reference
  std::int64_t near = 0;    // the reference's |xi| within 1e-7 of 1
  // The scan != the reference near the boundary / elsewhere; != the old call
  // (HexTrilinearMap::contains).
  std::int64_t differ_near = 0, differ_far = 0, differ_old = 0;
  // The same for the scan's Newton per centre alone, on every centre.
  std::int64_t newton_differ_near = 0, newton_differ_far = 0, newton_differ_old = 0;
  VoxelScanStats stats, newton_stats;

  void add(const Comparison& o) {
    voxels += o.voxels;
    inside += o.inside;
    near += o.near;
    differ_near += o.differ_near;
    differ_far += o.differ_far;
    differ_old += o.differ_old;
    newton_differ_near += o.newton_differ_near;
    newton_differ_far += o.newton_differ_far;
    newton_differ_old += o.newton_differ_old;
    add_stats(stats, o.stats);
    add_stats(newton_stats, o.newton_stats);
  }

  std::string summary() const {
    return fmt::format(
        "{} centres, {} inside, {} within 1e-7 of a face; the scan: {} of {} elements certified, "
        "{} of {} rows by crossings, {} centres by Newton, {} old calls; Newton alone: {:.2f} "
        "steps per centre, {} old calls",
        voxels, inside, near, stats.certified, stats.elements, stats.crossing_rows, stats.rows,
        stats.newton_voxels, stats.fallbacks,
        double(newton_stats.evaluations) / double(std::max<std::int64_t>(1, voxels)),
        newton_stats.fallbacks);
  }
};

Comparison compare(const std::array<Vec3, 8>& x) {
  const HexTrilinearMap map(x);
  const IndexBox box = voxel_range(x, kDims);
  Comparison out;
  if (box.empty()) return out;
  const std::array<Index, 3> n{box.hi[0] - box.lo[0] + 1, box.hi[1] - box.lo[1] + 1,
                               box.hi[2] - box.lo[2] + 1};
  auto at = [&](Index i, Index j, Index k) {
    return (i - box.lo[0]) + n[0] * ((j - box.lo[1]) + n[1] * (k - box.lo[2]));
  };
  std::vector<char> fast(static_cast<size_t>(n[0]) * n[1] * n[2], 0);
  Index previous = -1;
  for_each_voxel_inside_hex(
      x, map, box,
      [&](Index i, Index j, Index k) {
        const Index v = at(i, j, k);
        EXPECT_GT(v, previous) << "k, j, i ascending, each once";
        previous = v;
        fast[static_cast<size_t>(v)] = 1;
      },
      &out.stats);
  const detail::HexNewtonClassifier newton(map);
  for (Index k = box.lo[2]; k <= box.hi[2]; ++k)
    for (Index j = box.lo[1]; j <= box.hi[1]; ++j)
      for (Index i = box.lo[0]; i <= box.hi[0]; ++i) {
        const double p[3] = {double(i), double(j), double(k)};
        Vec3 xi;
        const bool converged = map.inverse(Vec3(i, j, k), xi, 1e-12, 100);
        const double m = xi.cwiseAbs().maxCoeff();
        const bool reference = converged && m <= 1.0 + kVoxelInsideSlack;
        const bool near = converged && std::abs(m - 1.0) < 1e-7;
        const bool old = map.contains(Vec3(i, j, k));
        ++out.voxels;
        out.inside += reference ? 1 : 0;
        out.near += near ? 1 : 0;
        const bool f = fast[static_cast<size_t>(at(i, j, k))] != 0;
        if (f != reference) ++(near ? out.differ_near : out.differ_far);
        if (f != old) ++out.differ_old;
        const bool g = newton.inside(p, &out.newton_stats);
        if (g != reference) ++(near ? out.newton_differ_near : out.newton_differ_far);
        if (g != old) ++out.newton_differ_old;
      }
  return out;
}

// The same as the reference and as the old call, near the boundary too.
void expect_same(const Comparison& c, const std::string& what) {
  EXPECT_EQ(c.differ_far, 0) << what;
  EXPECT_EQ(c.differ_near, 0) << what << " (" << c.near << " centres within 1e-7 of a face)";
  EXPECT_EQ(c.differ_old, 0) << what;
  EXPECT_EQ(c.newton_differ_far, 0) << what;
  EXPECT_EQ(c.newton_differ_near, 0) << what;
  EXPECT_EQ(c.newton_differ_old, 0) << what;
  EXPECT_EQ(c.stats.voxels, c.voxels) << what;
  EXPECT_GT(c.inside, 0) << what;
}

// A cube's corners, half-width h, each coordinate moved by up to
// jitter * 2h (the edge), rotated by r, at c.
std::array<Vec3, 8> distorted_cube(std::mt19937_64& rng, double h, double jitter, const Mat3& r,
                                   const Vec3& c) {
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  std::array<Vec3, 8> x;
  for (int a = 0; a < 8; ++a) {
    const Vec3 local = h * Vec3(kSign[a][0], kSign[a][1], kSign[a][2]) +
                       jitter * 2 * h * Vec3(u(rng), u(rng), u(rng));
    x[a] = c + r * local;
  }
  return x;
}

Mat3 random_rotation(std::mt19937_64& rng) {
  std::normal_distribution<double> g;
  Eigen::Quaterniond q(g(rng), g(rng), g(rng), g(rng));
  return q.normalized().toRotationMatrix();
}

// The twisted hex of voxels_inside_hex.hpp, its axis (xi) along i: square
// sections of half-width w, rotated from -22.5 to +22.5 degrees along a
// length `len`.
std::array<Vec3, 8> twisted_hex(double w, double len, const Vec3& c) {
  std::array<Vec3, 8> x;
  for (int a = 0; a < 8; ++a) {
    const double angle = kSign[a][0] * std::numbers::pi / 8;
    const double y = w * kSign[a][1], z = w * kSign[a][2];
    x[a] = c + Vec3(kSign[a][0] * len / 2, std::cos(angle) * y - std::sin(angle) * z,
                    std::sin(angle) * y + std::cos(angle) * z);
  }
  return x;
}

TEST(VoxelsInsideHex, RandomlyDistortedHexesMatchFullNewton) {
  std::mt19937_64 rng(20240611);
  std::uniform_real_distribution<double> size(0.7, 9.0), jitter(0.0, 0.3), offset(50.0, 900.0);
  Comparison all;
  int made = 0, rotated = 0, mirrored_by_crossings = 0;
  while (made < 3000) {
    // Every other hex axis-aligned, as a structured mesh over the image;
    // one in 5 mirrored (det J < 0, as through an image's flipped axis).
    const bool rotate = made % 2 == 1;
    Mat3 r = rotate ? random_rotation(rng) : Mat3::Identity();
    const bool mirror = made % 5 == 2;
    if (mirror) r.col(0) *= -1;
    const std::array<Vec3, 8> x = distorted_cube(rng, size(rng) / 2, jitter(rng), r,
                                                 Vec3(offset(rng), offset(rng), offset(rng)));
    if (!valid(HexTrilinearMap(x))) continue;
    ++made;
    rotated += rotate ? 1 : 0;
    const Comparison c = compare(x);
    EXPECT_EQ(c.differ_far + c.newton_differ_far, 0) << "hex " << made;
    mirrored_by_crossings += mirror && c.stats.crossing_rows > 0 ? 1 : 0;
    all.add(c);
  }
  expect_same(all, "random hexes");
  std::printf("%d hexes (%d rotated): %s\n", made, rotated, all.summary().c_str());
  // Continuous corners: no centre within 1e-7 of a face in practice.
  EXPECT_LE(all.near, all.voxels / 100000);
  EXPECT_LT(all.stats.fallbacks, all.voxels / 100000);
  // Newton alone: the old call where Newton wanders 30 steps (outside both).
  EXPECT_LT(all.newton_stats.fallbacks, all.voxels / 200);
  // Most rows classified by their crossings (the rest and the centres near
  // a crossing by Newton, checked alone above on every centre).
  EXPECT_GT(all.stats.crossing_rows, all.stats.rows * 9 / 10);
  EXPECT_GT(mirrored_by_crossings, made / 10);  // det J < 0 certified too
}

TEST(VoxelsInsideHex, StronglyNonAffineHexesMatchFullNewton) {
  std::vector<std::pair<std::string, std::array<Vec3, 8>>> hexes;
  const Vec3 c(300.37, 211.81, 405.13);
  hexes.emplace_back("twisted 45 degrees", twisted_hex(10.0, 14.0, c));
  {
    // Tapered: the top face a quarter of the bottom, and shifted.
    std::array<Vec3, 8> x;
    for (int a = 0; a < 8; ++a) {
      const double s = kSign[a][2] < 0 ? 8.0 : 2.0;
      x[a] = c + Vec3(s * kSign[a][0] + (kSign[a][2] > 0 ? 4.0 : 0.0), s * kSign[a][1],
                      6.0 * kSign[a][2]);
    }
    hexes.emplace_back("tapered", x);
  }
  {
    // Saddle faces: two opposite corners of each horizontal face lifted,
    // the other two lowered.
    std::array<Vec3, 8> x;
    for (int a = 0; a < 8; ++a) {
      const double lift = kSign[a][0] * kSign[a][1] > 0 ? 3.0 : -3.0;
      x[a] = c + Vec3(7.0 * kSign[a][0], 7.0 * kSign[a][1], 6.0 * kSign[a][2] + lift);
    }
    hexes.emplace_back("saddle", x);
  }
  {
    // Bent: the top face shifted and tilted, a strong xi zeta term.
    std::array<Vec3, 8> x;
    for (int a = 0; a < 8; ++a) {
      const bool top = kSign[a][2] > 0;
      x[a] = c + Vec3(6.0 * kSign[a][0] + (top ? 5.0 : 0.0), 5.0 * kSign[a][1],
                      5.0 * kSign[a][2] + (top ? 3.0 * kSign[a][0] : 0.0));
    }
    hexes.emplace_back("bent", x);
  }
  {
    // Flat: about 20 x 20 x 1.5 voxels, corners jittered by 0.3 of the
    // thickness.
    std::mt19937_64 rng(5);
    const std::array<Vec3, 8> x = distorted_cube(rng, 0.75, 0.3, Mat3::Identity(), c);
    std::array<Vec3, 8> flat = x;
    for (int a = 0; a < 8; ++a) flat[a] = c + Vec3(13.3, 13.3, 1.0).cwiseProduct(x[a] - c);
    hexes.emplace_back("flat", flat);
  }
  {
    // Integer corners: three planar faces through voxel centres (on the
    // boundary, counted inside), one corner pulled out along the diagonal.
    std::array<Vec3, 8> x;
    for (int a = 0; a < 8; ++a)
      x[a] = Vec3(400, 500, 600) + Vec3(3.0 * kSign[a][0], 4.0 * kSign[a][1], 2.0 * kSign[a][2]);
    x[6] += Vec3(2, 2, 2);
    hexes.emplace_back("integer corners", x);
  }
  for (const auto& [name, x] : hexes) {
    ASSERT_TRUE(valid(HexTrilinearMap(x))) << name;
    const Comparison c = compare(x);
    expect_same(c, name);
    std::printf("%s: %s\n", name.c_str(), c.summary().c_str());
  }
}

TEST(VoxelsInsideHex, CentresOnASharedFaceCountForBothElements) {
  // Two boxes sharing the plane i = 410, the one behind skewed so that its
  // other faces are not planar.
  std::array<Vec3, 8> left, right;
  for (int a = 0; a < 8; ++a) {
    const Vec3 s(kSign[a][0], kSign[a][1], kSign[a][2]);
    left[a] = Vec3(405, 300.3, 200.6) + Vec3(5, 4.1, 3.3).cwiseProduct(s);
    right[a] = left[a] + Vec3(10, 0, 0);
  }
  for (int a : {1, 2, 5, 6}) right[a] += Vec3(1.5, 0.7 * kSign[a][2], 0.4 * kSign[a][1]);
  std::vector<std::array<Index, 3>> on_left, on_right;
  for_each_voxel_inside_hex(left, HexTrilinearMap(left), voxel_range(left, kDims),
                            [&](Index i, Index j, Index k) {
                              if (i == 410) on_left.push_back({i, j, k});
                            });
  for_each_voxel_inside_hex(right, HexTrilinearMap(right), voxel_range(right, kDims),
                            [&](Index i, Index j, Index k) {
                              if (i == 410) on_right.push_back({i, j, k});
                            });
  EXPECT_EQ(on_left.size(), 8u * 6u);  // j 297..304, k 198..203
  EXPECT_EQ(on_left, on_right);
  expect_same(compare(left), "left");
  expect_same(compare(right), "right");
}

TEST(VoxelsInsideHex, ARowCanMeetAValidHexInTwoIntervals) {
  // Why the scan does not fill in between a row's entry and exit: the twisted
  // hex is valid, yet the row along its axis at distance w = 10 through the
  // middle of a face is inside near both ends (sections reaching 1.08 w) and
  // outside in the middle (0.92 w).
  const Vec3 c(300.5, 200, 400);  // end faces at i = 293.5, 307.5
  const std::array<Vec3, 8> x = twisted_hex(10.0, 14.0, c);
  const HexTrilinearMap map(x);
  ASSERT_TRUE(valid(map));
  const Index j = 210, k = 400;
  std::vector<Index> row;
  for_each_voxel_inside_hex(x, map, voxel_range(x, kDims), [&](Index i, Index jj, Index kk) {
    if (jj == j && kk == k) row.push_back(i);
  });
  int runs = 0;
  for (size_t n = 0; n < row.size(); ++n) runs += (n == 0 || row[n] != row[n - 1] + 1) ? 1 : 0;
  EXPECT_EQ(runs, 2);
  Index inside = 0;
  for (Index i = 280; i <= 320; ++i) inside += map.contains(Vec3(i, j, k)) ? 1 : 0;
  EXPECT_EQ(inside, static_cast<Index>(row.size()));
}

}  // namespace
}  // namespace femesh
