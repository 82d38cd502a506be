// `lion report`: the comparison of every method against the GPS track of the recording
// (ENU at the first fix; each method fitted by a 2D rigid transform over the first
// PositionTrackOptions::align_distance metres, comparePositionTrack()).
#include <sstream>
#include <string>
#include <vector>

#include "report_html_common.h"

namespace lion::report {
namespace {

using svg::escapeXml;

std::string gpsTable(const ReportData& data) {
  std::ostringstream os;
  os << "<table class=\"gps\" id=\"gps-table\">\n<tr><th>method</th><th>fixes used</th><th>GPS path [m]</th>"
        "<th>horizontal RMSE [m]</th><th>RMSE (%)</th><th>max [m]</th><th>final [m]</th><th>final (%)</th>"
        "<th>heading fit [deg]</th></tr>\n";
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (!m.gps) continue;
    const PositionTrackResult& g = *m.gps;
    os << "<tr><td><span class=\"swatch\" style=\"background:" << methodColor(i) << "\"></span>" << escapeXml(m.name)
       << "</td><td>" << g.pairs << "</td><td>" << fmt(g.path_length, "%.1f") << "</td><td class=\"gps-rmse\">"
       << fmt(g.rmse, "%.3f") << "</td><td>" << fmt(g.rmse_percent, "%.2f") << "</td><td>" << fmt(g.max_error, "%.3f")
       << "</td><td>" << fmt(g.final_error, "%.3f") << "</td><td>" << fmt(g.final_percent, "%.2f") << "</td><td>"
       << fmt(g.heading_correction * 180.0 / M_PI, "%.1f") << "</td></tr>\n";
  }
  os << "</table>\n";
  return os.str();
}

std::string gpsTopView(const ReportData& data, const ReportOptions& options) {
  svg::Plot plot("fig-gps-xy", 1120, 620);
  plot.setTitle("Top view against the GPS (ENU)");
  plot.setXLabel("east [m]");
  plot.setYLabel("north [m]");
  plot.setEqualAspect(true);
  std::vector<double> gx, gy;
  for (const StampedPosition& p : data.gps) gx.push_back(p.p.x()), gy.push_back(p.p.y());
  svg::Style dot = solid("#000000", 2.2);
  dot.opacity = 0.6;
  plot.points(gx, gy, dot);
  plot.legendEntry("GPS fixes", solid("#000000", 2.2));
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (!m.gps) continue;
    std::vector<double> xs, ys;
    for (std::size_t k : svg::decimateStride(m.odometry.size(), options.max_points)) {
      const Vec3 p = m.gps->T_ref_est * m.odometry[k].T.translation();
      xs.push_back(p.x());
      ys.push_back(p.y());
    }
    plot.line(m.name, xs, ys, methodStyle(i));
  }
  return plotBox(plot);
}

std::string gpsErrorFigure(const ReportData& data, const ReportOptions& options) {
  svg::Plot plot("fig-gps-error", 1120, 320);
  plot.setTitle("Horizontal error against the GPS");
  plot.setXLabel("t [s] (since the start of the recording)");
  plot.setYLabel("horizontal error [m]");
  addDegenerateBands(plot, data, data.t0);
  for (std::size_t i = 0; i < data.methods.size(); ++i) {
    const ReportMethod& m = data.methods[i];
    if (m.gps) addTimeSeries(plot, m.name, m.gps->t, m.gps->errors, data.t0, options.max_points, methodStyle(i));
  }
  addSwitchLines(plot, data, data.t0);
  return plotBox(plot);
}

}  // namespace

std::string gpsSection(const ReportData& data, const ReportOptions& options) {
  bool any = false;
  for (const ReportMethod& m : data.methods) any = any || m.gps.has_value();
  if (!any) return "";
  return figure("Against the GPS", gpsTable(data) + gpsTopView(data, options) + gpsErrorFigure(data, options),
                "GPS fixes (topic " + escapeXml(data.gps_topic) +
                    ") in East-North-Up at the first fix. Each method's odometry is put in that frame by a 2D rigid fit "
                    "(yaw and shift) over the first " +
                    svg::formatNumber(options.gps.align_distance) +
                    " m of GPS track only, so everything after is drift; the error is horizontal, at each fix (the "
                    "estimate interpolated). The GPS's own error (metres for a plain receiver) is part of it.");
}

}  // namespace lion::report
