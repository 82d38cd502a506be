#pragma once
/// All metrics of `lion eval` for one estimate against one ground truth, and their
/// printed forms (a text table and JSON).
#include <string>

#include "lion/eval/ate.h"
#include "lion/eval/eval_config.h"
#include "lion/eval/kitti_drift.h"
#include "lion/eval/paper_metrics.h"
#include "lion/eval/rpe.h"

namespace lion {

struct EvalResult {
  std::size_t gt_poses = 0;
  std::size_t est_poses = 0;
  std::size_t pairs = 0;
  std::size_t interpolated = 0;
  std::size_t unmatched = 0;
  PaperMetrics paper;
  AteResult ate;
  RpeResult rpe;
  KittiDrift kitti;
};

/// Throws EvalError (empty input, no overlap, fewer than 3 associated poses).
EvalResult evaluate(const Trajectory& gt, const Trajectory& est, const EvalConfig& config);

/// Human-readable table (fixed precision, deterministic).
std::string formatEvalTable(const EvalResult& result);
/// One JSON object (keys stable, numbers with 9 significant digits).
std::string evalResultToJson(const EvalResult& result);

}  // namespace lion
