// The SVG plot writer of `lion report`: scales, ticks, decimation, and closed-form pixel positions.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "lion/eval/report_svg.h"

namespace lion::svg {
namespace {

std::vector<double> values(const std::vector<Tick>& ticks) {
  std::vector<double> v;
  for (const Tick& t : ticks) v.push_back(t.value);
  return v;
}

std::size_t count(const std::string& s, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t p = s.find(what); p != std::string::npos; p = s.find(what, p + what.size())) ++n;
  return n;
}

TEST(ReportSvg, LinearScaleMapsEndsAndMiddle) {
  const Scale x{0.0, 10.0, 100.0, 300.0, false};
  EXPECT_DOUBLE_EQ(x.map(0.0), 100.0);
  EXPECT_DOUBLE_EQ(x.map(10.0), 300.0);
  EXPECT_DOUBLE_EQ(x.map(2.5), 150.0);
  EXPECT_DOUBLE_EQ(x.unmap(150.0), 2.5);
  // A y axis grows upwards: pixel range reversed.
  const Scale y{-1.0, 1.0, 400.0, 0.0, false};
  EXPECT_DOUBLE_EQ(y.map(-1.0), 400.0);
  EXPECT_DOUBLE_EQ(y.map(0.0), 200.0);
  EXPECT_DOUBLE_EQ(y.map(0.5), 100.0);
}

TEST(ReportSvg, LogScaleMapsDecadesEvenly) {
  const Scale y{1.0, 1000.0, 300.0, 0.0, true};
  EXPECT_NEAR(y.map(1.0), 300.0, 1e-12);
  EXPECT_NEAR(y.map(10.0), 200.0, 1e-12);
  EXPECT_NEAR(y.map(100.0), 100.0, 1e-12);
  EXPECT_NEAR(y.map(std::sqrt(10.0)), 250.0, 1e-12);
  EXPECT_NEAR(y.unmap(100.0), 100.0, 1e-9);
  EXPECT_NEAR(y.map(0.0), 300.0, 1e-12);    // non-positive: the bottom
  EXPECT_NEAR(y.map(-5.0), 300.0, 1e-12);
}

TEST(ReportSvg, NiceRangesAndLinearTicks) {
  NiceRange n = niceRange(0.0, 10.0, 5);
  EXPECT_DOUBLE_EQ(n.step, 2.0);
  EXPECT_DOUBLE_EQ(n.lo, 0.0);
  EXPECT_DOUBLE_EQ(n.hi, 10.0);
  n = niceRange(0.3, 9.2, 6);  // raw step 1.48 -> 2
  EXPECT_DOUBLE_EQ(n.step, 2.0);
  EXPECT_DOUBLE_EQ(n.lo, 0.0);
  EXPECT_DOUBLE_EQ(n.hi, 10.0);
  n = niceRange(-0.013, 0.021, 6);  // raw 0.0057 -> 0.01
  EXPECT_NEAR(n.step, 0.01, 1e-15);
  EXPECT_NEAR(n.lo, -0.02, 1e-15);
  EXPECT_NEAR(n.hi, 0.03, 1e-15);
  n = niceRange(5.0, 5.0);  // degenerate range is widened
  EXPECT_LT(n.lo, 5.0);
  EXPECT_GT(n.hi, 5.0);

  const std::vector<Tick> t = linearTicks(-0.2, 0.3, 0.1);
  ASSERT_EQ(t.size(), 6u);
  EXPECT_EQ(t[0].label, "-0.2");
  EXPECT_EQ(t[2].label, "0");  // exactly zero, not 2.8e-17
  EXPECT_EQ(t[3].label, "0.1");
  EXPECT_EQ(t[5].label, "0.3");
}

TEST(ReportSvg, LogRangeAndTicks) {
  auto [lo, hi] = logRange(3.2, 47.0);
  EXPECT_DOUBLE_EQ(lo, 1.0);
  EXPECT_DOUBLE_EQ(hi, 100.0);
  std::tie(lo, hi) = logRange(10.0, 10.0);  // at least one decade
  EXPECT_DOUBLE_EQ(lo, 10.0);
  EXPECT_DOUBLE_EQ(hi, 100.0);
  std::tie(lo, hi) = logRange(0.5, 2000.0);
  EXPECT_DOUBLE_EQ(lo, 0.1);
  EXPECT_DOUBLE_EQ(hi, 10000.0);

  // More than two decades: the decades only.
  std::vector<double> v = values(logTicks(1.0, 10000.0));
  ASSERT_EQ(v.size(), 5u);
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(v[i], std::pow(10.0, i), 1e-9 * std::pow(10.0, i));
  // Two decades: 1, 2, 5 per decade.
  v = values(logTicks(1.0, 100.0));
  const std::vector<double> expected{1, 2, 5, 10, 20, 50, 100};
  ASSERT_EQ(v.size(), expected.size());
  for (std::size_t i = 0; i < v.size(); ++i) EXPECT_NEAR(v[i], expected[i], 1e-9 * expected[i]);
  EXPECT_EQ(logTicks(0.1, 1.0).front().label, "0.1");
}

TEST(ReportSvg, NumberLabelsAndEscaping) {
  EXPECT_EQ(formatNumber(0.0), "0");
  EXPECT_EQ(formatNumber(0.25), "0.25");
  EXPECT_EQ(formatNumber(1500.0), "1500");
  EXPECT_EQ(formatNumber(1e6), "1e+06");
  EXPECT_EQ(formatNumber(0.1 + 0.2), "0.3");
  EXPECT_EQ(escapeXml("a<b & \"c\">"), "a&lt;b &amp; &quot;c&quot;&gt;");
}

TEST(ReportSvg, DecimationKeepsPeaksAndBounds) {
  std::vector<double> y(100000, 0.0);
  y[12345] = 7.0;    // a spike
  y[67890] = -3.0;   // a dip
  const std::vector<std::size_t> idx = decimateMinMax(y, 2000);
  EXPECT_LE(idx.size(), 2000u);
  EXPECT_EQ(idx.front(), 0u);
  EXPECT_EQ(idx.back(), y.size() - 1);
  bool spike = false, dip = false;
  for (std::size_t k = 0; k < idx.size(); ++k) {
    if (k > 0) {
      EXPECT_LT(idx[k - 1], idx[k]);
    }
    spike |= idx[k] == 12345;
    dip |= idx[k] == 67890;
  }
  EXPECT_TRUE(spike);
  EXPECT_TRUE(dip);
  EXPECT_EQ(decimateMinMax(std::vector<double>(10, 1.0), 2000).size(), 10u);

  for (std::size_t n : {1u, 2u, 1999u, 2000u, 2001u, 4000u, 300001u}) {
    const std::vector<std::size_t> s = decimateStride(n, 2000);
    EXPECT_LE(s.size(), 2000u) << n;
    EXPECT_EQ(s.back(), n - 1) << n;
    EXPECT_EQ(s.front(), 0u) << n;
  }
}

TEST(ReportSvg, PlotPixelsAreClosedForm) {
  Plot p("t", 400, 300);  // plot area x 64..384, y 44..260
  p.setXRange(0.0, 10.0);
  p.setYRange(0.0, 1.0);
  p.line("a", {0.0, 5.0, 10.0}, {0.0, 0.5, 1.0}, Style{});
  const Scale sx = p.xScale(), sy = p.yScale();
  EXPECT_DOUBLE_EQ(sx.map(5.0), 224.0);
  EXPECT_DOUBLE_EQ(sy.map(0.5), 152.0);
  const std::string s = p.render();
  EXPECT_NE(s.find("d=\"M64.0 260.0L224.0 152.0L384.0 44.0\""), std::string::npos) << s;
  EXPECT_NE(s.find("<title>a</title>"), std::string::npos);
  EXPECT_NE(s.find("clipPath id=\"t-clip\""), std::string::npos);
}

TEST(ReportSvg, NonFiniteValuesBreakTheCurve) {
  Plot p("t", 400, 300);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  p.line("a", {0, 1, 2, 3, 4}, {1, 2, nan, 3, 4}, Style{});
  const std::string s = p.render();
  const std::size_t path = s.find("<path d=\"");
  ASSERT_NE(path, std::string::npos);
  const std::string d = s.substr(path, s.find('"', path + 9) - path);
  EXPECT_EQ(count(d, "M"), 2u) << d;
  EXPECT_EQ(count(d, "L"), 2u) << d;
}

TEST(ReportSvg, LogAxisRangeFromPositiveData) {
  Plot p("k", 600, 300);
  p.setLogY(true);
  p.line("kappa", {0, 1, 2}, {3.0, 12.0, 47.0}, Style{});
  p.hline(10.0, Style{}, "threshold 10");
  const Scale sy = p.yScale();
  EXPECT_TRUE(sy.log);
  EXPECT_DOUBLE_EQ(sy.d0, 1.0);
  EXPECT_DOUBLE_EQ(sy.d1, 100.0);
  EXPECT_NEAR(sy.map(10.0), 0.5 * (p.top() + p.bottom()), 1e-9);
  const std::string s = p.render();
  EXPECT_NE(s.find(">50</text>"), std::string::npos);  // 1-2-5 ticks over two decades
  EXPECT_NE(s.find("threshold 10"), std::string::npos);
  EXPECT_NE(s.find("data-logy=\"1\""), std::string::npos);
}

TEST(ReportSvg, EqualAspectGivesTheSameScaleOnBothAxes) {
  Plot p("xy", 800, 400);
  p.setEqualAspect(true);
  p.line("track", {0.0, 100.0}, {0.0, 3.0}, Style{});
  const Scale sx = p.xScale(), sy = p.yScale();
  const double ux = (sx.d1 - sx.d0) / (sx.p1 - sx.p0);
  const double uy = (sy.d1 - sy.d0) / (sy.p0 - sy.p1);
  EXPECT_NEAR(ux, uy, 1e-12);
  EXPECT_LE(sx.d0, 0.0);
  EXPECT_GE(sx.d1, 100.0);
  EXPECT_LE(sy.d0, 0.0);
  EXPECT_GE(sy.d1, 3.0);
}

}  // namespace
}  // namespace lion::svg
