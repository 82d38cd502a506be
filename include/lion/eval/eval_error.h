#pragma once
/// Errors of trajectory evaluation: empty trajectories, no overlap in time, too few pairs.
#include <stdexcept>
#include <string>

namespace lion {

class EvalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace lion
