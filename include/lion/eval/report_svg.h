#pragma once
/// A small SVG plot writer for `lion report`: linear and log10 axes with "nice" ticks,
/// polylines (broken at non-finite values), vertical/horizontal reference lines, markers,
/// arrows, a legend, equal axis scale, and hover tooltips (<title>). No dependencies.
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

namespace lion::svg {

/// Map from the data interval [d0, d1] to the pixel interval [p0, p1] (p1 < p0 for a y
/// axis that grows upwards); log10 when `log` (d0, d1 > 0; values <= 0 map to d0).
struct Scale {
  double d0 = 0.0, d1 = 1.0;
  double p0 = 0.0, p1 = 1.0;
  bool log = false;
  double map(double v) const;
  double unmap(double p) const;
};

struct Tick {
  double value = 0.0;
  std::string label;
};

/// [lo, hi] widened to multiples of a 1, 2 or 5 x 10^k step giving about `target` intervals.
struct NiceRange {
  double lo = 0.0, hi = 1.0, step = 0.1;
};
NiceRange niceRange(double lo, double hi, int target = 6);
/// Multiples of `step` inside [lo, hi] (with a tolerance of 1e-9 step).
std::vector<Tick> linearTicks(double lo, double hi, double step);
/// [lo, hi] (both > 0) widened to whole decades; at least one decade.
std::pair<double, double> logRange(double lo, double hi);
/// The decades 10^k inside [lo, hi]; when [lo, hi] spans at most two decades also
/// 2 x 10^k and 5 x 10^k.
std::vector<Tick> logTicks(double lo, double hi);
/// Compact label: "0", "0.25", "1500", "1e+06", "2e-05".
std::string formatNumber(double v);
std::string escapeXml(const std::string& s);

/// Indices to plot of a long series: all when it has at most `max_points`, else the
/// first, the last, and the minimum and maximum of each of max_points / 2 - 1 buckets
/// (in order), so peaks survive. At most max_points indices (max_points >= 4).
std::vector<std::size_t> decimateMinMax(const std::vector<double>& y, std::size_t max_points);
/// Every k-th index (and the last) so that at most max_points remain (x-y curves).
std::vector<std::size_t> decimateStride(std::size_t n, std::size_t max_points);

struct Style {
  std::string color = "#000000";
  double width = 1.5;
  std::string dash;  ///< stroke-dasharray, "" = solid
  double opacity = 1.0;
};

class Plot {
 public:
  /// `id` must be unique in the page (it names the clip path).
  Plot(std::string id, int width, int height);

  void setTitle(const std::string& title) { title_ = title; }
  void setXLabel(const std::string& label) { xlabel_ = label; }
  void setYLabel(const std::string& label) { ylabel_ = label; }
  void setLogY(bool log) { log_y_ = log; }
  /// One data unit is the same number of pixels on both axes (x-y trajectories).
  void setEqualAspect(bool equal) { equal_aspect_ = equal; }
  void setXRange(double lo, double hi);
  void setYRange(double lo, double hi);
  /// Ticks and grid off (for the eigenvector panels).
  void setAxesVisible(bool visible) { axes_visible_ = visible; }

  /// A curve; an empty `name` keeps it out of the legend. Non-finite points break it.
  void line(const std::string& name, const std::vector<double>& x, const std::vector<double>& y, const Style& style);
  void vline(double x, const Style& style, const std::string& tooltip);
  /// A shaded vertical stretch [x0, x1] over the whole plot height (under the curves),
  /// filled with style.color at style.opacity; class "band" in the SVG.
  void band(double x0, double x1, const Style& style, const std::string& tooltip);
  void hline(double y, const Style& style, const std::string& label);
  void marker(double x, double y, const Style& style, const std::string& tooltip);
  /// A scatter of dots of diameter style.width (one SVG path: cheap for many points).
  void points(const std::vector<double>& x, const std::vector<double>& y, const Style& style);
  void arrow(double x0, double y0, double x1, double y1, const Style& style, const std::string& tooltip);
  /// Text at a data position (left-aligned).
  void text(double x, double y, const std::string& text, const std::string& color);
  /// A legend entry without a curve.
  void legendEntry(const std::string& name, const Style& style);

  /// The scales after the ranges are fixed (data range, nice widening, equal aspect).
  Scale xScale() const;
  Scale yScale() const;
  std::string render() const;

  int width() const { return width_; }
  int height() const { return height_; }
  // Plot area in pixels.
  double left() const { return 64.0; }
  double right() const { return width_ - 16.0; }
  double top() const { return 44.0; }
  double bottom() const { return height_ - 40.0; }

 private:
  struct Curve {
    std::string name;
    std::vector<double> x, y;
    Style style;
  };
  struct Ref {
    double v;
    Style style;
    std::string label;
  };
  struct Marker {
    double x, y;
    Style style;
    std::string tooltip;
  };
  struct Scatter {
    std::vector<double> x, y;
    Style style;
  };
  struct Arrow {
    double x0, y0, x1, y1;
    Style style;
    std::string tooltip;
  };
  struct Band {
    double x0, x1;
    Style style;
    std::string tooltip;
  };
  struct Label {
    double x, y;
    std::string text, color;
  };
  struct Ranges {
    double x0, x1, y0, y1, xstep, ystep;
  };
  Ranges ranges() const;

  std::string id_;
  int width_, height_;
  std::string title_, xlabel_, ylabel_;
  bool log_y_ = false;
  bool equal_aspect_ = false;
  bool axes_visible_ = true;
  bool fixed_x_ = false, fixed_y_ = false;
  double fx0_ = 0.0, fx1_ = 1.0, fy0_ = 0.0, fy1_ = 1.0;
  std::vector<Curve> curves_;
  std::vector<Ref> vlines_, hlines_;
  std::vector<Scatter> scatters_;
  std::vector<Band> bands_;
  std::vector<Marker> markers_;
  std::vector<Arrow> arrows_;
  std::vector<Label> labels_;
  std::vector<std::pair<std::string, Style>> legend_;
};

}  // namespace lion::svg
