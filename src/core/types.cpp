#include "lion/core/types.h"

namespace lion {

const char* toString(HealthState s) {
  switch (s) {
    case HealthState::kOk: return "OK";
    case HealthState::kWarn: return "WARN";
    case HealthState::kError: return "ERROR";
    case HealthState::kInitializing: return "INITIALIZING";
  }
  return "UNKNOWN";
}

}  // namespace lion
