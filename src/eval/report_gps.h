#pragma once
// `lion report`: the GPS track of the recording a run read, and each method against it.
#include "lion/eval/report.h"

namespace lion {

/// Finds the recording (options.gps_bag, else the first method's run.txt bag) and its
/// NavSatFix topic (options.gps_topic, else the only one), reads the fixes into data.gps
/// (ENU) and compares every method with them (ReportMethod::gps). Without a recording or a
/// NavSatFix topic there is no comparison (a note in data.warnings when a recording named by
/// a run.txt cannot be read). Throws std::runtime_error when options.gps_bag or
/// options.gps_topic was given and cannot be read.
void loadGpsComparison(ReportData& data, const ReportOptions& options);

}  // namespace lion
