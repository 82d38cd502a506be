#pragma once
/// The online extrinsic as `lion run` and `lion calibrate` print it: the estimate with its
/// sigmas, the observed / not observed verdict of each axis (judgeExtrinsic), and the
/// calibrated T_B_L (the estimate on the observed axes, the configured value on the others).
#include "lion/config/sensor_config.h"
#include "lion/estimator/estimator.h"
#include "lion/estimator/extrinsic_verdict.h"

namespace lion::cli {

/// Prints the lines to stdout, indented by two spaces. config: the configured extrinsic
/// (the prior's mean) and its prior sigmas.
void printExtrinsicReport(const EstimatorSummary& s, const ExtrinsicsConfig& config, const ExtrinsicVerdict& verdict);

}  // namespace lion::cli
