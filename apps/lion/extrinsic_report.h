#pragma once
/// The online extrinsic axis by axis, as `lion run` and `lion calibrate` print it: each axis's
/// estimate, sigma, prior and observed / not observed verdict (judgeExtrinsic), then the
/// calibrated T_B_L (the estimate on the observed axes, the configured value on the others).
#include "lion/config/sensor_config.h"
#include "lion/estimator/estimator.h"
#include "lion/estimator/extrinsic_verdict.h"

namespace lion::cli {

/// Prints the lines to stdout, indented by two spaces. config: the configured extrinsic
/// (the prior's mean) and its prior sigmas.
void printExtrinsicReport(const EstimatorSummary& s, const ExtrinsicsConfig& config, const ExtrinsicVerdict& verdict);

}  // namespace lion::cli
