#pragma once
// `lion report` page: the styles of the methods and the helpers the figure files share
// (internal to lion_eval).
#include <string>
#include <utility>
#include <vector>

#include "lion/eval/report.h"
#include "lion/eval/report_svg.h"

namespace lion::report {

/// Colour, width and dash pattern of method i: earlier methods are drawn first, wider and
/// solid, later ones narrower and dashed, so two coinciding curves both stay visible.
svg::Style methodStyle(std::size_t i);
std::string methodColor(std::size_t i);

std::string fmt(double v, const char* format);  ///< "&ndash;" for a non-finite value
svg::Style solid(const std::string& color, double width = 1.5);
svg::Style dashed(const std::string& color, const std::string& dash = "6 4", double width = 1.5);

/// A time series (decimated, keeping peaks) against t - t0.
void addTimeSeries(svg::Plot& plot, const std::string& name, const std::vector<double>& t, const std::vector<double>& y,
                   double t0, std::size_t max_points, const svg::Style& style);
std::string switchText(const ReportMethod& m, const SwitchEvent& s, double t0);
/// Each method's switches as dotted vertical lines in its colour.
void addSwitchLines(svg::Plot& plot, const ReportData& data, double t0);
/// The stretches [t_begin, t_end] of consecutive degenerate scans (observability.csv);
/// a stretch ends at the next scan's stamp (at the last scan's own at the end).
std::vector<std::pair<double, double>> degenerateStretches(const std::vector<ObservabilitySample>& obs);
/// Every method's degenerate stretches shaded in its colour (against t - t0).
void addDegenerateBands(svg::Plot& plot, const ReportData& data, double t0);

std::string figure(const std::string& heading, const std::string& body, const std::string& caption);
std::string plotBox(const svg::Plot& plot);

/// Figures of the run itself, with or without ground truth (report_run_figures.cpp):
/// top view (when `top_view`) and side view as estimated, speed, health and source over
/// time, cost per scan; "" for a figure without its data.
std::string runFigures(const ReportData& data, const ReportOptions& options, bool top_view);
/// The comparison against the GPS track (report_gps_figures.cpp); "" without one.
std::string gpsSection(const ReportData& data, const ReportOptions& options);

}  // namespace lion::report
