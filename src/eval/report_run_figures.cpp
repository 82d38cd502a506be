// `lion report`: the figures of a run itself, which need no ground truth: top and side
// view as estimated, speed, health state and output source over time, cost per scan.
#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "report_html_common.h"

namespace lion::report {
namespace {

using svg::escapeXml;

/// Height of an equal-aspect plot 1120 px wide from the extent of its data, 300..760 px.
int equalAspectHeight(double x0, double x1, double y0, double y1) {
  const double aspect = (y1 - y0 + 1e-9) / (x1 - x0 + 1e-9);
  return static_cast<int>(std::clamp(84.0 + 1.15 * 1040.0 * aspect, 300.0, 760.0));
}

std::string topView(const ReportData& data, const ReportOptions& options) {
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  for (const ReportMethod& m : data.methods) {
    for (const StampedPose& p : m.odometry) {
      const Vec3 q = p.T.translation();
      x0 = std::min(x0, q.x()), x1 = std::max(x1, q.x()), y0 = std::min(y0, q.y()), y1 = std::max(y1, q.y());
    }
  }
  svg::Plot plot("fig-top", 1120, equalAspectHeight(x0, x1, y0, y1));
  plot.setTitle("Top view (as estimated, each method in its own W)");
  plot.setXLabel("x [m]");
  plot.setYLabel("y [m]");
  plot.setEqualAspect(true);
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const Trajectory& odo = data.methods[i].odometry;
    std::vector<double> xs, ys;
    for (std::size_t k : svg::decimateStride(odo.size(), options.max_points)) {
      xs.push_back(odo[k].T.translation().x());
      ys.push_back(odo[k].T.translation().y());
    }
    plot.line(data.methods[i].name, xs, ys, methodStyle(i));
    plot.marker(odo.front().T.translation().x(), odo.front().T.translation().y(), solid("#ffffff", 5.0),
                data.methods[i].name + ": start");
  }
  return plotBox(plot);
}

/// Horizontal path length at every pose.
std::vector<double> horizontalDistance(const Trajectory& odo) {
  std::vector<double> d(odo.size(), 0.0);
  for (std::size_t k = 1; k < odo.size(); ++k) {
    d[k] = d[k - 1] + (odo[k].T.translation() - odo[k - 1].T.translation()).head<2>().norm();
  }
  return d;
}

std::string sideView(const ReportData& data, const ReportOptions& options) {
  svg::Plot plot("fig-side", 1120, 300);
  plot.setTitle("Side view: height over the distance travelled (as estimated)");
  plot.setXLabel("horizontal distance travelled [m]");
  plot.setYLabel("z [m]");
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const Trajectory& odo = data.methods[i].odometry;
    const std::vector<double> d = horizontalDistance(odo);
    std::vector<double> xs, ys;
    for (std::size_t k : svg::decimateStride(odo.size(), options.max_points)) {
      xs.push_back(d[k]);
      ys.push_back(odo[k].T.translation().z());
    }
    plot.line(data.methods[i].name, xs, ys, methodStyle(i));
  }
  return plotBox(plot);
}

/// Speed from the positions, over windows of at least `window` seconds (IMU-rate poses are
/// too close for a plain difference).
void speedSeries(const Trajectory& odo, double window, std::vector<double>& t, std::vector<double>& v) {
  std::size_t j = 0;
  for (std::size_t i = 0; i < odo.size(); ++i) {
    while (j < odo.size() && odo[j].t < odo[i].t + window) ++j;
    if (j == odo.size()) break;
    const double dt = odo[j].t - odo[i].t;
    t.push_back(0.5 * (odo[i].t + odo[j].t));
    v.push_back((odo[j].T.translation() - odo[i].T.translation()).norm() / dt);
  }
}

std::string speedFigure(const ReportData& data, const ReportOptions& options, double t0) {
  constexpr double kWindow = 0.5;
  svg::Plot plot("fig-speed", 1120, 300);
  plot.setTitle("Speed (from the positions over 0.5 s)");
  plot.setXLabel("t [s] (since the start of the recording)");
  plot.setYLabel("speed [m/s]");
  addDegenerateBands(plot, data, t0);
  if (data.hasGroundTruth()) {
    std::vector<double> t, v;
    speedSeries(data.ground_truth, kWindow, t, v);
    if (!t.empty()) addTimeSeries(plot, "ground truth", t, v, t0, options.max_points, dashed("#000000", "6 3", 1.5));
  }
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    std::vector<double> t, v;
    speedSeries(data.methods[i].odometry, kWindow, t, v);
    if (!t.empty()) addTimeSeries(plot, data.methods[i].name, t, v, t0, options.max_points, methodStyle(i));
  }
  addSwitchLines(plot, data, t0);
  return plotBox(plot);
}

int healthLevel(const std::string& state) {
  if (state == "OK") return 1;
  if (state == "WARN") return 2;
  if (state == "ERROR") return 3;
  return 0;  // INITIALIZING or unknown
}

/// A step curve through (t_k, level_k), with only the changes kept (plus the end).
void stepCurve(const std::vector<double>& t, const std::vector<double>& level, double t0, std::vector<double>& xs,
               std::vector<double>& ys) {
  for (std::size_t k = 0; k < t.size(); ++k) {
    const bool change = k == 0 || level[k] != level[k - 1];
    if (!change && k + 1 != t.size()) continue;
    if (k > 0) {
      xs.push_back(t[k] - t0);
      ys.push_back(level[k - 1]);
    }
    xs.push_back(t[k] - t0);
    ys.push_back(level[k]);
  }
}

std::string healthFigure(const ReportData& data, double t0) {
  bool any = false;
  svg::Plot plot("fig-health", 1120, 260);
  plot.setTitle("Health state (health.csv) and source switches");
  plot.setXLabel("t [s] (since the start of the recording)");
  plot.setYLabel("state");
  plot.setYRange(-0.4, 3.6);
  const char* names[] = {"INITIALIZING", "OK", "WARN", "ERROR"};
  for (int l = 0; l < 4; ++l) plot.hline(l, solid("#dddddd", 1.0), names[l]);
  addDegenerateBands(plot, data, t0);
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.health.empty()) continue;
    any = true;
    std::vector<double> t, level, xs, ys;
    // Each method a little higher, so that equal states stay apart.
    for (const HealthSample& h : m.health) t.push_back(h.t), level.push_back(healthLevel(h.state) + 0.07 * i);
    stepCurve(t, level, t0, xs, ys);
    plot.line(m.name, xs, ys, methodStyle(i));
  }
  addSwitchLines(plot, data, t0);
  return any ? plotBox(plot) : "";
}

/// The supervisor's active source over time, one level per source name.
std::string sourceFigure(const ReportData& data, double t0) {
  std::map<std::string, int> level;
  std::vector<std::string> order;
  for (const ReportMethod& m : data.methods) {
    for (const SwitchEvent& s : m.switches) {
      if (level.emplace(s.to, static_cast<int>(order.size())).second) order.push_back(s.to);
    }
  }
  if (order.empty()) return "";
  svg::Plot plot("fig-source", 1120, 220);
  plot.setTitle("Output source of the supervisor (switches.csv)");
  plot.setXLabel("t [s] (since the start of the recording)");
  plot.setYLabel("source");
  plot.setYRange(-0.5, static_cast<double>(order.size()) - 0.5);
  for (std::size_t l = 0; l < order.size(); ++l) plot.hline(static_cast<double>(l), solid("#dddddd", 1.0), order[l]);
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.switches.empty()) continue;
    std::vector<double> t, lv, xs, ys;
    for (const SwitchEvent& s : m.switches) t.push_back(s.t), lv.push_back(level[s.to]);
    // Held to the method's last pose.
    t.push_back(std::max(m.odometry.back().t, t.back()));
    lv.push_back(lv.back());
    stepCurve(t, lv, t0, xs, ys);
    plot.line(m.name, xs, ys, methodStyle(i));
    for (const SwitchEvent& s : m.switches) {
      plot.marker(s.t - t0, level[s.to], solid(methodColor(i), 4.0), "switch " + switchText(m, s, t0));
    }
  }
  return plotBox(plot);
}

std::string costFigure(const ReportData& data, const ReportOptions& options, double t0) {
  bool any = false;
  svg::Plot plot("fig-cost", 1120, 300);
  plot.setTitle("Cost per scan (health.csv): front-end solid, back-end (smoother) dotted");
  plot.setXLabel("t [s] (since the start of the recording)");
  plot.setYLabel("time per scan [ms]");
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.health.empty()) continue;
    any = true;
    std::vector<double> t, fe, be;
    for (const HealthSample& h : m.health) {
      t.push_back(h.t);
      fe.push_back(h.frontend_ms);
      be.push_back(h.backend_ms);
    }
    svg::Style front = solid(methodColor(i), std::max(1.0, 1.8 - 0.3 * static_cast<double>(i)));
    addTimeSeries(plot, m.name + " front-end", t, fe, t0, options.max_points, front);
    svg::Style back = front;
    back.dash = "2 2";
    addTimeSeries(plot, m.name + " back-end", t, be, t0, options.max_points, back);
  }
  return any ? plotBox(plot) : "";
}

}  // namespace

std::string runFigures(const ReportData& data, const ReportOptions& options, bool top_view) {
  const double t0 = data.t0;
  std::string out;
  if (top_view) {
    out += figure("Trajectory: top view", topView(data, options),
                  "Each method's odometry as estimated (its own W, not aligned to anything), equal axis scale; the "
                  "white circle is its start.");
  }
  out += figure("Trajectory: side view", sideView(data, options),
                "Height z of each method's odometry against the horizontal distance it travelled.");
  out += figure("Speed", speedFigure(data, options, t0),
                "Speed of each method's positions over 0.5 s windows (and of the ground truth, dashed, when there is "
                "one); degenerate stretches shaded.");
  const std::string health = healthFigure(data, t0) + sourceFigure(data, t0);
  if (!health.empty()) {
    out += figure("Health and source over time", health,
                  "The health state of each method per scan (health.csv; methods slightly offset so equal states stay "
                  "apart), degenerate stretches shaded, the supervisor's switches dotted; below, the supervisor's "
                  "active source (hover a circle for the reason).");
  }
  const std::string cost = costFigure(data, options, t0);
  if (!cost.empty()) {
    out += figure("Cost per scan", cost,
                  "Wall time of the front-end (deskew, registration, observability) and of the smoother for each "
                  "processed scan, from health.csv.");
  }
  return out;
}

}  // namespace lion::report
