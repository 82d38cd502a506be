// `lion report`: the HTML page (inline SVG figures, metrics and switch tables, a little
// inline JavaScript for a hover read-out). Self-contained: no external resource.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>

#include "lion/eval/report.h"
#include "lion/eval/report_svg.h"
#include "report_html_common.h"

namespace lion {
namespace {

using svg::escapeXml;
using namespace report;  // NOLINT: the page's shared helpers

const char* const kAxisColors[] = {"#1f77b4", "#2ca02c", "#d62728"};  // x, y, z
const char* const kGroundTruthColor = "#000000";

std::string errorFigure(const ReportData& data, const ReportOptions& options, double t0, bool attitude) {
  svg::Plot plot(attitude ? "fig-attitude-error" : "fig-position-error", 1120, 340);
  plot.setTitle(attitude ? "Attitude error ||Log(R_gt^T R_est)||" : "Position error ||p_gt - p_est||");
  plot.setXLabel("t [s] (since the start of the recording)");
  plot.setYLabel(attitude ? "attitude error [rad]" : "position error [m]");
  addDegenerateBands(plot, data, t0);
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    addTimeSeries(plot, m.name, m.errors.t, attitude ? m.errors.attitude_error : m.errors.position_error, t0,
                  options.max_points, methodStyle(i));
  }
  addSwitchLines(plot, data, t0);
  return plotBox(plot);
}

/// p_est' - p_gt along x, y and z, one plot per axis.
std::string axisErrorFigures(const ReportData& data, const ReportOptions& options, double t0) {
  std::string out;
  const char* axes[] = {"x", "y", "z"};
  for (int a = 0; a < 3; ++a) {
    svg::Plot plot(std::string("fig-error-") + axes[a], 1120, 260);
    plot.setTitle(std::string("Error along ") + axes[a] + ": p_est - p_gt");
    plot.setXLabel("t [s] (since the start of the recording)");
    plot.setYLabel(std::string(axes[a]) + " error [m]");
    addDegenerateBands(plot, data, t0);
    plot.hline(0.0, solid("#999999", 1.0), "");
    for (std::size_t i = 0; i < data.methods.size(); ++i) {
      const ErrorSeries& e = data.methods[i].errors;
      std::vector<double> v;
      for (std::size_t k = 0; k < e.position.size(); ++k) v.push_back(e.position[k][a] - e.position_gt[k][a]);
      addTimeSeries(plot, data.methods[i].name, e.t, v, t0, options.max_points, methodStyle(i));
    }
    addSwitchLines(plot, data, t0);
    out += plotBox(plot);
  }
  return out;
}

/// The signed error across the direction of travel against the distance travelled: the
/// top view's lateral error, at a scale where it shows.
std::string lateralErrorFigure(const ReportData& data, const ReportOptions& options) {
  svg::Plot plot("fig-lateral-error", 1120, 300);
  plot.setTitle("Lateral error (across the ground truth's direction of travel, left positive)");
  plot.setXLabel("distance along the ground truth [m]");
  plot.setYLabel("lateral error [m]");
  plot.hline(0.0, solid("#999999", 1.0), "");
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ErrorSeries& e = data.methods[i].errors;
    std::vector<double> xs, ys;
    for (std::size_t k : svg::decimateStride(e.distance.size(), options.max_points)) {
      xs.push_back(e.distance[k]);
      ys.push_back(e.lateral_error[k]);
    }
    plot.line(data.methods[i].name, xs, ys, methodStyle(i));
  }
  return plotBox(plot);
}

std::string trajectoryFigure(const ReportData& data, const ReportOptions& options, double t0) {
  // Height from the aspect ratio of the data (equal axis scale), within 300..760 px.
  double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
  const auto extend = [&](const Vec3& p) {
    x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
  };
  for (const StampedPose& p : data.ground_truth) extend(p.T.translation());
  for (const ReportMethod& m : data.methods) {
    for (const Vec3& p : m.errors.position) extend(p);
  }
  const double aspect = (y1 - y0 + 1e-9) / (x1 - x0 + 1e-9);
  const int height = static_cast<int>(std::clamp(84.0 + 1.15 * 1040.0 * aspect, 300.0, 760.0));
  svg::Plot plot("fig-xy", 1120, height);
  plot.setTitle("x-y trajectories");
  plot.setXLabel("x [m]");
  plot.setYLabel("y [m]");
  plot.setEqualAspect(true);
  std::vector<double> xs, ys;
  const Trajectory& gt = data.ground_truth;
  for (std::size_t i : svg::decimateStride(gt.size(), options.max_points)) {
    xs.push_back(gt[i].T.translation().x());
    ys.push_back(gt[i].T.translation().y());
  }
  plot.line("ground truth", xs, ys, dashed(kGroundTruthColor, "6 3", 2.0));
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    xs.clear();
    ys.clear();
    for (std::size_t k : svg::decimateStride(m.errors.position.size(), options.max_points)) {
      xs.push_back(m.errors.position[k].x());
      ys.push_back(m.errors.position[k].y());
    }
    plot.line(m.name, xs, ys, methodStyle(i));
  }
  svg::Style start = solid("#ffffff", 5.0);
  plot.marker(gt.front().T.translation().x(), gt.front().T.translation().y(), start, "start");
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    for (const SwitchEvent& s : m.switches) {
      if (m.errors.t.empty()) break;
      const auto it = std::lower_bound(m.errors.t.begin(), m.errors.t.end(), s.t);
      std::size_t k = static_cast<std::size_t>(it - m.errors.t.begin());
      if (k == m.errors.t.size() || (k > 0 && s.t - m.errors.t[k - 1] < m.errors.t[k] - s.t)) --k;
      plot.marker(m.errors.position[k].x(), m.errors.position[k].y(), solid(methodColor(i), 5.0),
                  "switch " + switchText(m, s, t0));
    }
  }
  return plotBox(plot);
}

/// Top view of each method's map (map.pcd) with its trajectory as estimated (in the map's W).
std::string mapFigures(const ReportData& data, const ReportOptions& options) {
  std::string out;
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.map_points.empty()) continue;
    double x0 = 1e300, x1 = -1e300, y0 = 1e300, y1 = -1e300;
    std::vector<double> mx, my;
    for (const Vec3& p : m.map_points) {
      mx.push_back(p.x());
      my.push_back(p.y());
      x0 = std::min(x0, p.x()), x1 = std::max(x1, p.x()), y0 = std::min(y0, p.y()), y1 = std::max(y1, p.y());
    }
    const double aspect = (y1 - y0 + 1e-9) / (x1 - x0 + 1e-9);
    const int height = static_cast<int>(std::clamp(84.0 + 1.15 * 1040.0 * aspect, 300.0, 760.0));
    svg::Plot plot("fig-map-" + std::to_string(i), 1120, height);
    plot.setTitle("map: " + m.name + " (" + std::to_string(m.map_points.size()) + " points shown)");
    plot.setXLabel("x [m]");
    plot.setYLabel("y [m]");
    plot.setEqualAspect(true);
    svg::Style dot = solid("#7a7a7a", 1.6);
    dot.opacity = 0.6;
    plot.points(mx, my, dot);
    std::vector<double> xs, ys;
    for (std::size_t k : svg::decimateStride(m.odometry.size(), options.max_points)) {
      xs.push_back(m.odometry[k].T.translation().x());
      ys.push_back(m.odometry[k].T.translation().y());
    }
    plot.line(m.name, xs, ys, methodStyle(i));
    out += plotBox(plot);
  }
  return out;
}

std::string extrinsicsFigures(const ReportData& data, const ReportOptions& options, double t0) {
  std::string body;
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.extrinsics.empty()) continue;
    const bool fixed = m.extrinsicFixed();
    svg::Plot plot("fig-extrinsics-" + std::to_string(i), 1120, 300);
    plot.setTitle(m.name + ": extrinsic translation of T_B_L" + (fixed ? " - fixed (not estimated)" : ""));
    plot.setXLabel("t [s] (since the start of the recording)");
    plot.setYLabel("translation [m]");
    std::vector<double> t;
    for (const ExtrinsicSample& e : m.extrinsics) t.push_back(e.t);
    const char* axes[] = {"tx", "ty", "tz"};
    for (int a = 0; a < 3; ++a) {
      std::vector<double> v;
      for (const ExtrinsicSample& e : m.extrinsics) v.push_back(e.translation[a]);
      addTimeSeries(plot, std::string(axes[a]) + " estimate", t, v, t0, options.max_points, solid(kAxisColors[a], 1.8));
    }
    if (data.T_B_L_true) {
      for (int a = 0; a < 3; ++a) {
        const double v = data.T_B_L_true->translation()[a];
        plot.hline(v, dashed(kAxisColors[a]), "");
        plot.legendEntry(std::string(axes[a]) + " true = " + svg::formatNumber(v), dashed(kAxisColors[a]));
      }
    }
    addSwitchLines(plot, data, t0);
    if (fixed) {
      body += "<p class=\"fixed\" title=\"every row of extrinsics.csv holds the same T_B_L: the extrinsic was not "
              "estimated online (extrinsics.estimate_online off), the flat lines are the configured value\">" +
              escapeXml(m.name) + ": <b>fixed</b> extrinsic (not estimated)</p>\n";
    }
    body += plotBox(plot);
  }
  if (body.empty()) body = "<p class=\"note\">No method wrote an extrinsics.csv.</p>\n";
  return body;
}

/// Scans for the eigenvector snapshots: four evenly spaced, and the lowest and highest kappa.
std::vector<std::size_t> snapshotScans(const std::vector<ObservabilitySample>& obs) {
  std::vector<std::size_t> idx;
  const std::size_t n = obs.size();
  if (n == 0) return idx;
  for (int k = 0; k < 4; ++k) idx.push_back(static_cast<std::size_t>((k + 0.5) / 4.0 * static_cast<double>(n - 1) + 0.5));
  const auto by_kappa = [](const ObservabilitySample& a, const ObservabilitySample& b) { return a.kappa < b.kappa; };
  idx.push_back(static_cast<std::size_t>(std::min_element(obs.begin(), obs.end(), by_kappa) - obs.begin()));
  idx.push_back(static_cast<std::size_t>(std::max_element(obs.begin(), obs.end(), by_kappa) - obs.begin()));
  std::sort(idx.begin(), idx.end());
  idx.erase(std::unique(idx.begin(), idx.end()), idx.end());
  return idx;
}

std::string eigenPanel(const ObservabilitySample& s, double t0, const std::string& id) {
  svg::Plot plot(id, 270, 290);
  plot.setTitle("t = " + fmt(s.t - t0, "%.1f") + " s, \xCE\xBA = " + fmt(s.kappa, "%.2f"));
  plot.setXRange(-1.1, 1.1);
  plot.setYRange(-1.1, 1.1);
  plot.setEqualAspect(true);
  plot.setXLabel("x (lidar)");
  plot.setYLabel("y (lidar)");
  svg::Style axis = solid("#bbbbbb", 1.0);
  plot.hline(0.0, axis, "");
  plot.vline(0.0, axis, "");
  const double lmax = std::max({std::abs(s.eigenvalues[0]), std::abs(s.eigenvalues[1]), std::abs(s.eigenvalues[2])});
  const char* names[] = {"min", "mid", "max"};
  const char* colors[] = {"#d62728", "#2ca02c", "#1f77b4"};
  std::string legend;
  for (int j = 0; j < 3; ++j) {
    const double scale = lmax > 0.0 ? std::abs(s.eigenvalues[j]) / lmax : 0.0;
    const Vec3 e = s.eigenvectors.col(j);
    const std::string tip = std::string("e_") + names[j] + " = (" + fmt(e.x(), "%.3f") + ", " + fmt(e.y(), "%.3f") +
                            ", " + fmt(e.z(), "%.3f") + "), lambda = " + fmt(s.eigenvalues[j], "%.4g") +
                            " (x " + fmt(scale, "%.3f") + ")";
    // An eigenvector has no sign: both directions.
    plot.arrow(0.0, 0.0, scale * e.x(), scale * e.y(), solid(colors[j], 2.2), tip);
    plot.arrow(0.0, 0.0, -scale * e.x(), -scale * e.y(), solid(colors[j], 2.2), tip);
    plot.legendEntry(names[j], solid(colors[j], 2.2));
    // The projection hides the z component: each vector's length and its 3D components below.
    legend += "<div style=\"color:" + std::string(colors[j]) + "\">" + names[j] + ": " + fmt(scale, "%.2f") + " (" +
              fmt(e.x(), "%+.2f") + ", " + fmt(e.y(), "%+.2f") + ", " + fmt(e.z(), "%+.2f") + ")</div>";
  }
  return plot.render() + "<div class=\"eig\">" + legend + "</div>\n";
}

std::string observabilityFigure(const ReportData& data, const ReportOptions& options, double t0) {
  std::size_t first = data.methods.size();
  svg::Plot plot("fig-kappa", 1120, 340);
  plot.setTitle("Condition number kappa(A_tt), degenerate stretches shaded");
  plot.setXLabel("t [s] (since the start of the recording)");
  addDegenerateBands(plot, data, t0);
  plot.setYLabel("kappa(A_tt)");
  plot.setLogY(true);
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.observability.empty()) continue;
    if (first == data.methods.size()) first = i;
    std::vector<double> t, k;
    for (const ObservabilitySample& s : m.observability) {
      t.push_back(s.t);
      k.push_back(s.kappa);
    }
    addTimeSeries(plot, m.name, t, k, t0, options.max_points, methodStyle(i));
  }
  if (first == data.methods.size()) return "<p class=\"note\">No method wrote an observability.csv.</p>\n";
  if (data.kappa_threshold) {
    plot.hline(*data.kappa_threshold, dashed("#555555"), "threshold " + svg::formatNumber(*data.kappa_threshold));
  }
  const ReportMethod& m = data.methods[first];
  const std::vector<std::size_t> snaps = snapshotScans(m.observability);
  for (std::size_t k : snaps) {
    const ObservabilitySample& s = m.observability[k];
    plot.marker(s.t - t0, s.kappa, solid("#ffd700", 4.0),
                "snapshot t = " + fmt(s.t - t0, "%.1f") + " s, kappa = " + fmt(s.kappa, "%.2f"));
  }
  addSwitchLines(plot, data, t0);
  std::string body = plotBox(plot);
  body += "<h3>Eigenvectors of A_tt (" + escapeXml(m.name) + "), scaled by eigenvalue / largest eigenvalue</h3>\n";
  body += "<div class=\"panels\">\n";
  for (std::size_t j = 0; j < snaps.size(); ++j) {
    body += "<div class=\"plotbox\">\n" + eigenPanel(m.observability[snaps[j]], t0, "fig-eigen-" + std::to_string(j)) +
            "</div>\n";
  }
  body += "</div>\n";
  return body;
}

/// "~" with a tooltip before a number that means little: the rotation of an ATE alignment
/// about a nearly straight ground-truth path is not fixed by the positions.
std::string rotationFlag(const ReportData& data, const EvalResult& r) {
  const bool straight = data.gt_heading_change_deg < kStraightPathHeadingDeg;
  if (r.ate.rotation_determined && !straight) return "";
  return "<span class=\"flag\" title=\"means little: the ground-truth path is nearly straight (heading change " +
         fmt(data.gt_heading_change_deg, "%.1f") + " deg, spread ratio " + fmt(r.ate.path_spread_ratio, "%.3g") +
         "), so the alignment's rotation about it is not fixed by the positions; R (rad) is the attitude error "
         "without that alignment\">~</span>";
}

std::string metricsTable(const ReportData& data) {
  std::ostringstream os;
  os << "<table class=\"metrics\">\n<tr><th>method</th><th>poses</th><th>associated</th><th>duration [s]</th>"
        "<th>path [m]</th><th>t (m)</th><th>t (%)</th><th>R (rad)</th><th>final error [m]</th>"
        "<th>ATE RMSE [m]</th><th>ATE rot. RMSE [rad]</th><th>RPE RMSE [m]</th></tr>\n";
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    const EvalResult& r = m.eval;
    os << "<tr><td><span class=\"swatch\" style=\"background:" << methodColor(i) << "\"></span>" << escapeXml(m.name)
       << "</td><td>" << r.est_poses << "</td><td>" << r.pairs << "</td><td>" << fmt(r.paper.duration, "%.1f")
       << "</td><td>" << fmt(r.paper.path_length, "%.2f") << "</td><td>" << fmt(r.paper.t_m, "%.3f") << "</td><td>"
       << fmt(r.paper.t_percent, "%.2f") << "</td><td>" << fmt(r.paper.R_rad, "%.4f") << "</td><td>"
       << fmt(r.paper.final_position_error, "%.3f") << "</td><td>" << fmt(r.ate.translation.rmse, "%.3f")
       << "</td><td>" << rotationFlag(data, r) << fmt(r.ate.rotation.rmse, "%.4f") << "</td><td>"
       << (r.rpe.translation.count > 0 ? fmt(r.rpe.translation.rmse, "%.3f") : "&ndash;") << "</td></tr>\n";
  }
  os << "</table>\n";
  return os.str();
}

std::string switchesTable(const ReportData& data, double t0) {
  std::ostringstream os;
  std::size_t count = 0;
  os << "<table class=\"switches\">\n<tr><th>method</th><th>t [s]</th><th>from</th><th>to</th><th>reason</th></tr>\n";
  for (const ReportMethod& m : data.methods) {
    for (const SwitchEvent& s : m.switches) {
      ++count;
      os << "<tr><td>" << escapeXml(m.name) << "</td><td>" << fmt(s.t - t0, "%.2f") << "</td><td>" << escapeXml(s.from)
         << "</td><td>" << escapeXml(s.to) << "</td><td>" << escapeXml(s.reason) << "</td></tr>\n";
    }
  }
  os << "</table>\n";
  if (count == 0) return "";
  return os.str();
}

const char* const kStyle = R"(body{font-family:sans-serif;margin:16px 24px;color:#222;max-width:1160px}
h1{font-size:22px;margin:0 0 6px}h2{font-size:17px;margin:22px 0 6px;border-bottom:1px solid #ccc}
h3{font-size:14px;margin:10px 0 4px}.meta{font-size:13px;color:#444;margin:2px 0}
.caption{font-size:12px;color:#444;margin:4px 0 0}.note{font-size:13px;color:#666}
.warn{color:#a60;font-size:13px}table{border-collapse:collapse;font-size:13px}
td,th{border:1px solid #ccc;padding:3px 8px;text-align:right}td:first-child,th:first-child{text-align:left}
table.switches td{text-align:left}.swatch{display:inline-block;width:12px;height:12px;margin-right:6px;vertical-align:-1px}
.panels{display:flex;flex-wrap:wrap;gap:6px}.readout{font-size:11px;color:#555;height:14px;font-family:monospace}
.flag{color:#a60;font-weight:bold;cursor:help;margin-right:2px}.fixed{font-size:13px;color:#444;margin:4px 0}
.eig{font-size:11px;font-family:monospace;margin-left:64px}pre{font-size:12px;background:#f6f6f6;padding:6px}svg text{font-family:sans-serif}
)";

// Hover read-out: the data coordinates under the mouse, from the data-* attributes of each plot.
const char* const kScript = R"(<script>
(function () {
  var plots = document.querySelectorAll('svg.plot');
  for (var i = 0; i < plots.length; ++i) {
    (function (svg) {
      var out = document.createElement('div');
      out.className = 'readout';
      svg.parentNode.appendChild(out);
      var d = svg.dataset;
      var x0 = +d.x0, x1 = +d.x1, px0 = +d.px0, px1 = +d.px1;
      var y0 = +d.y0, y1 = +d.y1, py0 = +d.py0, py1 = +d.py1, logy = d.logy === '1';
      svg.addEventListener('mousemove', function (ev) {
        var m = svg.getScreenCTM();
        if (!m) return;
        var pt = svg.createSVGPoint();
        pt.x = ev.clientX;
        pt.y = ev.clientY;
        var p = pt.matrixTransform(m.inverse());
        if (p.x < px0 || p.x > px1 || p.y < py1 || p.y > py0) { out.textContent = ''; return; }
        var x = x0 + (p.x - px0) / (px1 - px0) * (x1 - x0);
        var a = (p.y - py0) / (py1 - py0);
        var y = logy ? Math.pow(10, Math.log10(y0) + a * (Math.log10(y1) - Math.log10(y0))) : y0 + a * (y1 - y0);
        out.textContent = 'x = ' + x.toPrecision(5) + ', y = ' + y.toPrecision(5);
      });
      svg.addEventListener('mouseleave', function () { out.textContent = ''; });
    })(plots[i]);
  }
})();
</script>
)";


std::string pageHead(const ReportData& data, const ReportOptions& options) {
  std::ostringstream os;
  os << "<!DOCTYPE html>\n<html lang=\"en\">\n<head>\n<meta charset=\"utf-8\">\n<title>" << escapeXml(options.title)
     << ": " << escapeXml(data.dir) << "</title>\n<style>\n" << kStyle << "</style>\n</head>\n<body>\n";
  os << "<h1>" << escapeXml(options.title) << "</h1>\n";
  os << "<p class=\"meta\">Runs: <code>" << escapeXml(data.dir) << "</code>. Time axes: seconds since the start of "
     << "the recording's data (stamp " << fmt(data.t0, "%.3f") << ").</p>\n";
  if (data.hasGroundTruth()) {
    const Trajectory& gt = data.ground_truth;
    os << "<p class=\"meta\">Ground truth: <code>" << escapeXml(data.gt_file) << "</code>, " << gt.size() << " poses, "
       << fmt(gt.back().t - gt.front().t, "%.1f") << " s, " << fmt(pathLength(gt, gt.front().t, gt.back().t), "%.1f")
       << " m, heading change " << fmt(data.gt_heading_change_deg, "%.1f") << " deg.</p>\n";
  } else {
    os << "<p class=\"meta\" id=\"no-ground-truth\">No ground truth (no groundtruth.tum, no --gt): the run's own "
          "figures" << (data.gps.empty() ? "" : " and the comparison against the GPS") << ".</p>\n";
  }
  os << "<p class=\"meta\">Calibration: "
     << (data.calibration_file.empty() ? std::string("none (no true extrinsic, no kappa threshold)")
                                       : "<code>" + escapeXml(data.calibration_file) + "</code>");
  if (data.T_B_L_true) {
    const Vec3 p = data.T_B_L_true->translation();
    os << ", true T_B_L translation (" << fmt(p.x(), "%.3f") << ", " << fmt(p.y(), "%.3f") << ", " << fmt(p.z(), "%.3f")
       << ") m";
  }
  if (data.kappa_threshold) os << ", kappa threshold " << svg::formatNumber(*data.kappa_threshold);
  os << ".</p>\n";
  if (!data.gps.empty()) {
    os << "<p class=\"meta\">GPS: topic <code>" << escapeXml(data.gps_topic) << "</code> of <code>"
       << escapeXml(data.gps_bag) << "</code>, " << data.gps.size() << " fixes.</p>\n";
  }
  for (const std::string& w : data.warnings) os << "<p class=\"warn\">Warning: " << escapeXml(w) << "</p>\n";
  return os.str();
}

std::string groundTruthFigures(const ReportData& data, const ReportOptions& options, double t0) {
  std::string out;
  out += figure("Metrics", metricsTable(data),
                "The paper's Table 1 metrics: each estimate is re-expressed so that its first associated pose equals the "
                "ground truth's (no other alignment); t (m) is the RMSE of the position error, t (%) = t (m) / path "
                "length, R (rad) the RMSE of the attitude error, and the final error is at the last associated pose. ATE "
                "after SE(3) Umeyama alignment (no scale); RPE over " +
                    svg::formatNumber(options.eval.rpe_delta) +
                    " m of ground-truth path (as <code>lion eval</code>). A <span class=\"flag\">~</span> marks a "
                    "number that means little (hover it for why).");
  out += figure("Position error over time (Fig. 5)", errorFigure(data, options, t0, false),
                "Norm of the position error of each method against the ground truth (estimate re-expressed at its "
                "first pose, as t (m)). Shaded: the stretches a method reported as degenerate (observability.csv), "
                "in its colour. Methods drawn in order, each narrower and with its own dash pattern, so coinciding "
                "curves stay visible.");
  out += figure("Error per axis", axisErrorFigures(data, options, t0),
                "p_est' - p_gt along the world x, y and z axes (estimate re-expressed at its first pose); degenerate "
                "stretches shaded.");
  out += figure("Attitude error over time (Fig. 6)", errorFigure(data, options, t0, true),
                "Geodesic angle between the estimated and true attitude [rad] (as R (rad)); degenerate stretches "
                "shaded.");
  out += figure("x-y trajectories (Fig. 7)", trajectoryFigure(data, options, t0),
                "Top view, equal axis scale. The ground truth dashed, each method re-expressed at its first pose; the "
                "white circle is the start.");
  out += figure("Lateral error along the path", lateralErrorFigure(data, options),
                "The top view's error across the direction of travel, against the distance travelled, at a scale where "
                "it shows (on a long straight run the top view is a thin strip).");
  return out;
}

}  // namespace

std::string renderReportHtml(const ReportData& data, const ReportOptions& options) {
  const double t0 = data.t0;
  std::ostringstream os;
  os << pageHead(data, options);
  if (data.hasGroundTruth()) os << groundTruthFigures(data, options, t0);
  const std::string switches = switchesTable(data, t0);
  if (!switches.empty()) {
    os << figure("Source switches", switches,
                 "Output-source switches of the supervisor (switches.csv): dotted vertical lines on the time plots, "
                 "circles on the x-y plot.");
  }
  os << gpsSection(data, options);
  os << runFigures(data, options, !data.hasGroundTruth());
  const std::string maps = mapFigures(data, options);
  if (!maps.empty()) {
    os << figure("Maps (top view)", maps,
                 "The map each method wrote (map.pcd in its directory, from lion run --map): the voxelized keyframe "
                 "points in the estimator's W, grey, with the method's trajectory as estimated (not re-expressed).");
  }
  os << figure("Extrinsic calibration (Fig. 8)", extrinsicsFigures(data, options, t0),
               "Online estimate of the lidar-to-IMU translation (T_B_L) per keyframe, solid, against the true value from "
               "the calibration, dashed (when there is one). A panel marked <b>fixed</b> shows an extrinsic that was "
               "not estimated (constant).");
  os << figure("Observability (Figs. 9 and 10)", observabilityFigure(data, options, t0),
               "Top: kappa(A_tt) per scan, log scale, dashed line at the threshold above which LION reports low "
               "observability, the stretches each method flagged degenerate shaded in its colour; yellow circles mark "
               "the snapshots. Bottom: eigenvectors of A_tt (lidar frame) projected "
               "into the x-y plane, each drawn both ways with length eigenvalue / largest eigenvalue (red: smallest, the "
               "least observable direction; blue: largest); below each panel the lengths and the 3D components.");
  if (data.hasGroundTruth()) {
    os << "<section>\n<h2>lion eval output</h2>\n";
    for (const ReportMethod& m : data.methods) {
      os << "<details><summary>" << escapeXml(m.name) << " (<code>" << escapeXml(m.dir) << "</code>)</summary><pre>"
         << escapeXml(formatEvalTable(m.eval)) << "</pre></details>\n";
    }
    os << "</section>\n";
  }
  os << kScript << "</body>\n</html>\n";
  return os.str();
}

}  // namespace lion
