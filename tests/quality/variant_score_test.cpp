// The one acceptance rule: fewer invalid hexes, then a higher minimum scaled
// Jacobian, then a smaller volume error; ties keep the incumbent. And its
// figures are the quality report's own.
#include "femesh/quality/variant_score.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

namespace femesh {
namespace {

TEST(VariantScore, FewerInvalidHexesWinOverEverythingElse) {
  const VariantScore few_invalid{.invalid = 1, .min_scaled_jacobian = -0.9, .volume_error = 0.5};
  const VariantScore more_invalid{.invalid = 2, .min_scaled_jacobian = 0.9, .volume_error = 0.0};
  EXPECT_TRUE(better_variant(few_invalid, more_invalid));
  EXPECT_FALSE(better_variant(more_invalid, few_invalid));
}

TEST(VariantScore, ThenTheHigherMinimumScaledJacobian) {
  const VariantScore high{.invalid = 0, .min_scaled_jacobian = 0.4, .volume_error = 0.3};
  const VariantScore low{.invalid = 0, .min_scaled_jacobian = 0.3, .volume_error = 0.0};
  EXPECT_TRUE(better_variant(high, low));
  EXPECT_FALSE(better_variant(low, high));
}

TEST(VariantScore, ThenTheSmallerVolumeError) {
  const VariantScore close{.invalid = 3, .min_scaled_jacobian = 0.2, .volume_error = 0.01};
  const VariantScore far{.invalid = 3, .min_scaled_jacobian = 0.2, .volume_error = 0.02};
  EXPECT_TRUE(better_variant(close, far));
  EXPECT_FALSE(better_variant(far, close));
}

TEST(VariantScore, ATieKeepsTheIncumbent) {
  const VariantScore a{.invalid = 2, .min_scaled_jacobian = 0.1, .volume_error = 0.05};
  EXPECT_FALSE(better_variant(a, a));
}

// Sorting random scores by the rule gives the lexicographic order of
// (invalid ascending, min SJ descending, volume error ascending).
TEST(VariantScore, IsTheLexicographicOrderOfItsThreeFigures) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> invalid(0, 3), sj(-2, 2), err(0, 2);
  std::vector<VariantScore> v;
  for (int i = 0; i < 300; ++i) v.push_back({invalid(rng), 0.25 * sj(rng), 0.1 * err(rng)});
  std::vector<VariantScore> by_rule = v;
  std::stable_sort(by_rule.begin(), by_rule.end(), better_variant);
  for (size_t i = 1; i < by_rule.size(); ++i) {
    const VariantScore &a = by_rule[i - 1], &b = by_rule[i];
    ASSERT_FALSE(better_variant(b, a)) << i;
    ASSERT_TRUE(a.invalid < b.invalid ||
                (a.invalid == b.invalid && (a.min_scaled_jacobian > b.min_scaled_jacobian ||
                                            (a.min_scaled_jacobian == b.min_scaled_jacobian &&
                                             a.volume_error <= b.volume_error))))
        << i;
  }
}

// A unit cube, and the same with one corner pushed through the opposite face
// (inverted): the score counts it as the report does.
TEST(VariantScore, ItsFiguresAreTheQualitySummarys) {
  std::vector<Vec3> nodes;
  std::vector<Hex> hexes;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) nodes.push_back(Vec3(i, j, k));
  auto id = [](int i, int j, int k) { return Index(i + 3 * (j + 2 * k)); };
  for (int i = 0; i < 2; ++i)
    hexes.push_back({id(i, 0, 0), id(i + 1, 0, 0), id(i + 1, 1, 0), id(i, 1, 0), id(i, 0, 1),
                     id(i + 1, 0, 1), id(i + 1, 1, 1), id(i, 1, 1)});
  const VariantScore good = score_hexes(nodes, hexes, 2.0);
  EXPECT_EQ(good.invalid, 0);
  EXPECT_NEAR(good.min_scaled_jacobian, 1.0, 1e-12);
  EXPECT_NEAR(good.volume_error, 0.0, 1e-12);
  nodes[id(2, 1, 1)] = Vec3(0.5, 0.2, 0.1);  // the second hex folds
  const HexQuality q = compute_hex_quality(nodes, hexes);
  const QualitySummary s = summarize_quality(q);
  const VariantScore bad = score_hexes(nodes, hexes, 2.0);
  EXPECT_EQ(bad.invalid, 1);
  EXPECT_EQ(bad.invalid, s.num_invalid);
  EXPECT_EQ(bad.min_scaled_jacobian, s[HexMetric::scaled_jacobian].min);
  EXPECT_LT(bad.min_scaled_jacobian, 0.0);
  EXPECT_GT(bad.volume_error, 0.0);
  EXPECT_TRUE(better_variant(good, bad));
}

}  // namespace
}  // namespace femesh
