// `lion report` page: method styles and the helpers the figures share.
#include <algorithm>
#include <cmath>
#include <cstdio>

#include "report_html_common.h"

namespace lion::report {
namespace {

const char* const kPalette[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b", "#e377c2", "#17becf"};
// Solid first, then dash patterns that differ from each other where two curves overlap.
const char* const kDashes[] = {"", "7 4", "2 3", "10 3 2 3", "4 2", "12 5", "1 2", "6 2 1 2"};
constexpr std::size_t kPaletteSize = sizeof(kPalette) / sizeof(kPalette[0]);

}  // namespace

std::string methodColor(std::size_t i) { return kPalette[i % kPaletteSize]; }

svg::Style methodStyle(std::size_t i) {
  svg::Style s;
  s.color = methodColor(i);
  s.width = std::max(1.2, 3.2 - 0.6 * static_cast<double>(i));
  s.dash = kDashes[i % kPaletteSize];
  return s;
}

std::string fmt(double v, const char* format) {
  if (!std::isfinite(v)) return "&ndash;";
  char buf[64];
  std::snprintf(buf, sizeof(buf), format, v);
  return buf;
}

svg::Style solid(const std::string& color, double width) {
  svg::Style s;
  s.color = color;
  s.width = width;
  return s;
}

svg::Style dashed(const std::string& color, const std::string& dash, double width) {
  svg::Style s = solid(color, width);
  s.dash = dash;
  return s;
}

void addTimeSeries(svg::Plot& plot, const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                   double t0, std::size_t max_points, const svg::Style& style) {
  std::vector<double> xs, ys;
  for (std::size_t i : svg::decimateMinMax(y, max_points)) {
    xs.push_back(t[i] - t0);
    ys.push_back(y[i]);
  }
  plot.line(name, xs, ys, style);
}

std::string switchText(const ReportMethod& m, const SwitchEvent& s, double t0) {
  return m.name + ": " + s.from + " -> " + s.to + " at t = " + svg::formatNumber(std::round((s.t - t0) * 100.0) / 100.0) +
         " s" + (s.reason.empty() ? "" : " (" + s.reason + ")");
}

void addSwitchLines(svg::Plot& plot, const ReportData& data, double t0) {
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    for (const SwitchEvent& s : data.methods[i].switches) {
      plot.vline(s.t - t0, dashed(methodColor(i), "2 3", 1.2), "switch " + switchText(data.methods[i], s, t0));
    }
  }
}

std::vector<std::pair<double, double>> degenerateStretches(const std::vector<ObservabilitySample>& obs) {
  std::vector<std::pair<double, double>> out;
  for (std::size_t k = 0; k < obs.size(); ++k) {
    if (!obs[k].degenerate) continue;
    const double end = k + 1 < obs.size() ? obs[k + 1].t : obs[k].t;
    if (!out.empty() && k > 0 && obs[k - 1].degenerate) {
      out.back().second = end;
    } else {
      out.emplace_back(obs[k].t, end);
    }
  }
  return out;
}

void addDegenerateBands(svg::Plot& plot, const ReportData& data, double t0) {
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    svg::Style style = solid(methodColor(i));
    style.opacity = 0.13;
    for (const auto& [a, b] : degenerateStretches(data.methods[i].observability)) {
      plot.band(a - t0, b - t0, style,
                data.methods[i].name + ": degenerate (low observability) from " + fmt(a - t0, "%.1f") + " s to " +
                    fmt(b - t0, "%.1f") + " s");
    }
  }
}

std::string figure(const std::string& heading, const std::string& body, const std::string& caption) {
  return "<section>\n<h2>" + heading + "</h2>\n" + body + "<p class=\"caption\">" + caption + "</p>\n</section>\n";
}

std::string plotBox(const svg::Plot& plot) { return "<div class=\"plotbox\">\n" + plot.render() + "</div>\n"; }

}  // namespace lion::report
