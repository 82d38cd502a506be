#pragma once
/// Summary statistics of a list of errors (as evo prints them).
#include <cstddef>
#include <vector>

namespace lion {

struct ErrorStats {
  std::size_t count = 0;
  double rmse = 0.0;
  double mean = 0.0;
  double median = 0.0;
  double std = 0.0;      ///< population standard deviation
  double min = 0.0;
  double max = 0.0;
};

/// All zeros for an empty list.
ErrorStats computeErrorStats(std::vector<double> errors);

}  // namespace lion
