// Tests of the quality report's parts: histograms, the worst elements, the
// JSON and the HTML page (its structure; tests/cli/quality_report_test.py
// opens it in a browser).
#include "femesh/quality/quality_report.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <random>
#include <regex>
#include <sstream>

#include "femesh/core/error.hpp"
#include "femesh/quality/histogram_svg.hpp"
#include "femesh/quality/quality_format.hpp"
#include "femesh/quality/quality_report_html.hpp"
#include "support/structured_hex_grid.hpp"

namespace femesh {
namespace {

size_t count_of(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t at = text.find(what); at != std::string::npos; at = text.find(what, at + 1)) ++n;
  return n;
}

TEST(QualityHistogram, CountsEveryDefinedValueOnceAndUndefinedApart) {
  std::vector<double> v;
  for (int i = 0; i < 1000; ++i) v.push_back(i / 999.0);
  v.push_back(verdict::kUndefined);
  v.push_back(std::nan(""));
  const Histogram h = make_histogram(v);
  EXPECT_EQ(h.num_undefined, 2);
  EXPECT_EQ(h.num_binned() + h.num_below + h.num_above, 1000);
  EXPECT_EQ(h.num_below + h.num_above, 0);  // no outliers: the whole range
  EXPECT_DOUBLE_EQ(h.lo, 0.0);
  EXPECT_DOUBLE_EQ(h.hi, 1.0);
  EXPECT_EQ(h.counts.size(), 20u);            // Rice: 2 * 1000^(1/3)
  for (Index c : h.counts) EXPECT_EQ(c, 50);  // uniform
}

TEST(QualityHistogram, ClipsOutliersThatWouldSqueezeTheRest) {
  std::vector<double> v(10000, 1.0);
  for (size_t i = 0; i < v.size(); ++i) v[i] += 0.001 * static_cast<double>(i % 100);
  v[3] = 5000.0;  // one edge ratio far out
  const Histogram h = make_histogram(v);
  // Quartiles 1.025 and 1.075: the fences are 0.875 and 1.225, so only the
  // outlier is out; the range runs from the minimum to the upper fence.
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const double q1 = sorted[9999 / 4], q3 = sorted[3 * 9999 / 4];
  EXPECT_NEAR(q1, 1.025, 1e-12);
  EXPECT_NEAR(q3, 1.075, 1e-12);
  EXPECT_EQ(h.num_above, 1);
  EXPECT_EQ(h.num_below, 0);
  EXPECT_DOUBLE_EQ(h.lo, 1.0);
  EXPECT_DOUBLE_EQ(h.hi, q3 + 3 * (q3 - q1));
  EXPECT_EQ(h.num_binned() + h.num_below + h.num_above, 10000);
  EXPECT_EQ(h.counts.size(), 40u);  // at most 40 bins
}

TEST(QualityHistogram, HeavyTailIsCutAtTheFarOutFence) {
  // 900 values in [1, 2] and 100 from 12 to 1002: the quartiles lie in
  // [1, 2], the upper fence below 4, so the 100 are counted above.
  std::vector<double> v;
  for (int i = 0; i < 900; ++i) v.push_back(1.0 + i / 899.0);
  for (int i = 1; i <= 100; ++i) v.push_back(2.0 + 10.0 * i);
  const Histogram h = make_histogram(v);
  std::vector<double> sorted = v;
  std::sort(sorted.begin(), sorted.end());
  const double q1 = sorted[249], q3 = sorted[749], fence = q3 + 3 * (q3 - q1);
  EXPECT_DOUBLE_EQ(h.hi, fence);
  EXPECT_DOUBLE_EQ(h.lo, 1.0);  // the lower fence is below the minimum
  Index above = 0;
  for (double x : v) above += x > fence ? 1 : 0;
  EXPECT_EQ(h.num_above, above);
  EXPECT_EQ(h.num_above, 100);
  EXPECT_EQ(h.num_binned(), 900);
}

TEST(QualityHistogram, CutsOnlyTheSidesAsked) {
  std::vector<double> v(1000);
  for (size_t i = 0; i < v.size(); ++i) v[i] = 0.5 + 0.4 * static_cast<double>(i) / 999.0;
  v[0] = -0.9;  // a folded element's scaled Jacobian, far below the rest
  EXPECT_EQ(make_histogram(v).num_below, 1);
  const Histogram kept = make_histogram(v, {.cut_below = false});
  EXPECT_EQ(kept.num_below, 0);
  EXPECT_DOUBLE_EQ(kept.lo, -0.9);
}

TEST(QualityHistogram, NoSpreadNoCut) {
  // More than half the values equal (a grid of cubes with a few others).
  std::vector<double> v(100, 1.0);
  v.push_back(0.5);
  v.push_back(7.0);
  const Histogram h = make_histogram(v);
  EXPECT_EQ(h.lo, 0.5);
  EXPECT_EQ(h.hi, 7.0);
  EXPECT_EQ(h.num_binned(), 102);
}

TEST(QualityHistogram, SingleValueAndEmpty) {
  const Histogram one = make_histogram(std::vector<double>{0.5, 0.5, 0.5});
  ASSERT_EQ(one.counts.size(), 1u);
  EXPECT_EQ(one.counts[0], 3);
  EXPECT_EQ(one.lo, 0.5);
  EXPECT_EQ(one.hi, 0.5);
  const Histogram none = make_histogram(std::vector<double>{verdict::kUndefined});
  EXPECT_TRUE(none.counts.empty());
  EXPECT_EQ(none.num_undefined, 1);
  EXPECT_TRUE(make_histogram(std::vector<double>{}).counts.empty());
  const nlohmann::json j = to_json(one);
  EXPECT_EQ(j["counts"], nlohmann::json::array({3}));
}

// The definition the histogram follows, written out plainly: the defined
// values copied, quartiles by nth_element, Tukey's fences, Rice's bins.
Histogram reference_histogram(const std::vector<double>& values) {
  Histogram h;
  std::vector<double> v;
  for (double x : values) {
    if (std::abs(x) < verdict::kUndefined) {
      v.push_back(x);
    } else {
      ++h.num_undefined;
    }
  }
  double lo = *std::min_element(v.begin(), v.end()), hi = *std::max_element(v.begin(), v.end());
  const size_t n = v.size();
  auto at = [&](size_t rank) {
    std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(rank), v.end());
    return v[rank];
  };
  const double q1 = at((n - 1) / 4), q3 = at(3 * (n - 1) / 4);
  if (q3 > q1) {
    lo = std::max(lo, q1 - 3 * (q3 - q1));
    hi = std::min(hi, q3 + 3 * (q3 - q1));
  }
  const int bins = std::clamp(static_cast<int>(std::ceil(2.0 * std::cbrt(double(n)))), 1, 40);
  h.lo = lo;
  h.hi = hi;
  h.counts.assign(static_cast<size_t>(bins), 0);
  for (double x : v) {
    if (x < lo) {
      ++h.num_below;
    } else if (x > hi) {
      ++h.num_above;
    } else {
      ++h.counts[static_cast<size_t>(
          std::min(bins - 1, static_cast<int>((x - lo) * (bins / (hi - lo)))))];
    }
  }
  return h;
}

// Large samples where selecting the quartiles by buckets is hard: heavy
// tails (almost every value in the first bucket), many exact ties, values
// within a few ulps, undefined values mixed in. Every field is as defined.
TEST(QualityHistogram, QuartilesBySelectionAreTheDefinitionsOnHardSamples) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  std::vector<std::vector<double>> samples(5);
  for (int i = 0; i < 300000; ++i) {
    const double u = unit(rng);
    samples[0].push_back(1.0 / (1e-6 + u * u * u));                   // heavy tail up to 1e6
    samples[1].push_back(std::floor(u * 7) / 7);                      // 7 values, many ties
    samples[2].push_back(1.0 + std::ldexp(std::floor(u * 64), -52));  // 64 neighbouring doubles
    samples[3].push_back(u < 0.1 ? verdict::kUndefined : u - 0.5);
    samples[4].push_back(i % 1000 == 0 ? -1e29 : std::sin(i * 0.001));  // far outliers below
  }
  for (size_t s = 0; s < samples.size(); ++s) {
    const Histogram got = make_histogram(samples[s]), want = reference_histogram(samples[s]);
    EXPECT_EQ(got.lo, want.lo) << "sample " << s;
    EXPECT_EQ(got.hi, want.hi) << "sample " << s;
    EXPECT_EQ(got.counts, want.counts) << "sample " << s;
    EXPECT_EQ(got.num_below, want.num_below) << "sample " << s;
    EXPECT_EQ(got.num_above, want.num_above) << "sample " << s;
    EXPECT_EQ(got.num_undefined, want.num_undefined) << "sample " << s;
  }
}

TEST(QualityFormat, NumbersAndRanges) {
  EXPECT_EQ(format_quality_number(0.812345), "0.8123");
  EXPECT_EQ(format_quality_number(0), "0");
  EXPECT_EQ(format_quality_number(1e30), "\u221e");
  EXPECT_EQ(format_range({-1e30, 1e30}), "[\u2212\u221e, \u221e]");
  EXPECT_EQ(format_range({0.5, 1}), "[0.5, 1]");
  EXPECT_EQ(html_escape("a<b>&\"c'"), "a&lt;b&gt;&amp;&quot;c&#39;");
}

TEST(QualityHistogramSvg, BarsOutsideTheAcceptableRangeAreMarked) {
  std::vector<double> v;
  for (int i = 0; i < 100; ++i) v.push_back(-1.0 + 2.0 * i / 99.0);  // scaled Jacobians
  const Histogram h = make_histogram(v);
  const std::string svg = histogram_svg(h, metric_info(HexMetric::scaled_jacobian));
  EXPECT_EQ(svg.rfind("<svg class=\"histogram\" data-metric=\"scaled_jacobian\"", 0), 0u);
  const size_t bars = count_of(svg, "<rect class=\"bar");
  const size_t outside = count_of(svg, "<rect class=\"bar outside\"");
  EXPECT_EQ(bars, h.counts.size());  // every bin has values
  // Acceptable [0.5, 1]: the bins whose centre is below 0.5, three quarters.
  EXPECT_NEAR(static_cast<double>(outside) / static_cast<double>(bars), 0.75, 0.1);
  EXPECT_EQ(count_of(svg, "class=\"acceptable\""), 1u);
  EXPECT_EQ(svg.find("http"), std::string::npos);  // no namespace URL, no resource
}

// A 4 x 3 x 2 grid of unit cubes in 2 blocks, one hex inverted by moving a node.
HexMesh test_mesh() {
  return test::structured_hex_grid(4, 3, 2, {.cell_size = 1.0});  // blocks 0 and 1
}

TEST(QualityWorstElements, InvalidFirstThenByScaledJacobianWithLocation) {
  HexMesh m = test_mesh();
  // Push the top corner of hex 7 through it: that hex and its neighbours fold.
  const Index node = m.hexes[7][6];
  m.nodes[static_cast<size_t>(node)] -= Vec3(1.2, 1.2, 1.2);
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  const std::vector<WorstElement> worst = worst_elements(m, q, 5);
  ASSERT_EQ(worst.size(), 5u);
  size_t num_invalid = 0;
  for (size_t h = 0; h < m.hexes.size(); ++h) num_invalid += q.valid(h) ? 0 : 1;
  ASSERT_GT(num_invalid, 0u);
  for (size_t i = 0; i < worst.size(); ++i) {
    const WorstElement& w = worst[i];
    EXPECT_EQ(w.element_id, w.hex + 1);
    EXPECT_EQ(w.valid, q.valid(static_cast<size_t>(w.hex)));
    EXPECT_EQ(w.valid, i >= num_invalid) << i;
    ASSERT_TRUE(w.block.has_value());
    EXPECT_EQ(*w.block, m.hex_block[static_cast<size_t>(w.hex)]);
    Vec3 centroid = Vec3::Zero();
    for (Index n : m.hexes[static_cast<size_t>(w.hex)]) centroid += m.nodes[static_cast<size_t>(n)];
    EXPECT_TRUE(w.centroid.isApprox(centroid / 8.0));
    if (i > 0 && worst[i - 1].valid == w.valid) {
      EXPECT_LE(worst[i - 1].scaled_jacobian, w.scaled_jacobian);
    }
  }
  // No block ids: none reported; more requested than there are hexes.
  m.hex_block.clear();
  const std::vector<WorstElement> all = worst_elements(m, q, 1000);
  EXPECT_EQ(all.size(), m.hexes.size());
  EXPECT_FALSE(all[0].block.has_value());
}

TEST(QualityReport, JsonHasTheFiguresOfThePage) {
  const HexMesh m = test_mesh();
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  const QualityReport r = make_quality_report("grid.vtu", m, q, check_hex_topology(m));
  EXPECT_TRUE(r.valid);
  EXPECT_TRUE(r.has_block_ids);
  EXPECT_EQ(r.worst.size(), 20u);
  const nlohmann::json j = to_json(r);
  EXPECT_EQ(j["file"], "grid.vtu");
  EXPECT_EQ(j["mesh"]["hexes"], 24);
  EXPECT_EQ(j["valid"], true);
  EXPECT_EQ(j["quality"]["num_invalid"], 0);
  EXPECT_EQ(j["worst_elements"].size(), 20u);
  EXPECT_EQ(j["worst_elements"][0]["element_id"], r.worst[0].element_id);
  EXPECT_EQ(j["worst_elements"][0]["centroid"].size(), 3u);
  EXPECT_EQ(j["histograms"].size(), kHexMetrics.size());
  EXPECT_EQ(j["histograms"]["shape"]["counts"][0], 24);  // all unit cubes: one value
  const QualityReport without =
      make_quality_report("g", m, q, check_hex_topology(m), {.num_worst = 3, .histograms = false});
  EXPECT_TRUE(without.histograms.empty());
  EXPECT_FALSE(to_json(without).contains("histograms"));
  EXPECT_EQ(without.worst.size(), 3u);
}

TEST(QualityReport, HistogramsKeepFoldedElementsInView) {
  HexMesh m = test::structured_hex_grid(12, 12, 12, {.jitter = 0.05});
  m.nodes[static_cast<size_t>(m.hexes[700][6])] -= Vec3(1.2, 1.2, 1.2);
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  const QualityReport r = make_quality_report("m", m, q, check_hex_topology(m));
  const Histogram& sj = r.histograms[index_of(HexMetric::scaled_jacobian)];
  EXPECT_LT(sj.lo, 0.0);  // the folded ones are drawn, far below the rest
  EXPECT_EQ(sj.num_below, 0);
  EXPECT_DOUBLE_EQ(sj.lo, r.summary[HexMetric::scaled_jacobian].min);
  // The oddy of the folded corners is undefined, and that of their neighbours
  // is far above the rest: cut there (its normal range is unbounded above).
  const Histogram& oddy = r.histograms[index_of(HexMetric::oddy)];
  EXPECT_GT(oddy.num_undefined, 0);
  EXPECT_GT(oddy.num_above, 0);
  EXPECT_EQ(oddy.num_below, 0);
}

TEST(QualityReport, HtmlHasEveryPartAndNothingExternal) {
  HexMesh m = test_mesh();
  m.nodes[static_cast<size_t>(m.hexes[7][6])] -= Vec3(1.2, 1.2, 1.2);
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  const QualityReport r = make_quality_report("dir/<bad>&name.inp", m, q, check_hex_topology(m));
  ASSERT_FALSE(r.valid);
  const std::string html = quality_report_html(r);
  EXPECT_EQ(html.rfind("<!DOCTYPE html>", 0), 0u);
  EXPECT_EQ(count_of(html, "<svg class=\"histogram\""), kHexMetrics.size());
  for (HexMetric metric : kHexMetrics) {
    EXPECT_NE(html.find("data-metric=\"" + std::string(metric_name(metric)) + "\""),
              std::string::npos);
  }
  EXPECT_EQ(count_of(html, "<tr class=\"metric\""), kHexMetrics.size());
  EXPECT_EQ(count_of(html, "<tr class=\"determinant\""), 2u);
  EXPECT_EQ(count_of(html, "<table class=\"worst\""), 1u);
  EXPECT_NE(html.find("class=\"verdict invalid\""), std::string::npos);
  EXPECT_NE(html.find("dir/&lt;bad&gt;&amp;name.inp"), std::string::npos);
  EXPECT_EQ(html.find("<bad>"), std::string::npos);
  EXPECT_EQ(html.find("<script"), std::string::npos);
  EXPECT_EQ(html.find("http"), std::string::npos);
  EXPECT_EQ(html.find("src="), std::string::npos);
  EXPECT_EQ(html.find("<link"), std::string::npos);
  // Balanced elements.
  EXPECT_EQ(count_of(html, "<svg"), count_of(html, "</svg>"));
  EXPECT_EQ(count_of(html, "<table"), count_of(html, "</table>"));
  EXPECT_EQ(count_of(html, "<tr"), count_of(html, "</tr>"));
}

TEST(QualityReport, WritesAtomicallyOrThrowsNamingThePath) {
  const HexMesh m = test_mesh();
  const HexQuality q = compute_hex_quality(m.nodes, m.hexes);
  const QualityReport r = make_quality_report("grid.vtu", m, q, check_hex_topology(m));
  const auto dir = std::filesystem::temp_directory_path() / "femesh_quality_report_test";
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  write_quality_report_html(dir / "r.html", r);
  std::ifstream in(dir / "r.html");
  std::stringstream text;
  text << in.rdbuf();
  EXPECT_EQ(text.str(), quality_report_html(r));
  try {
    write_quality_report_html(dir / "missing" / "r.html", r);
    FAIL() << "no throw";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("missing"), std::string::npos) << e.what();
  }
  EXPECT_EQ(std::distance(std::filesystem::directory_iterator(dir),
                          std::filesystem::directory_iterator()),
            1);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace femesh
