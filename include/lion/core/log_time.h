#pragma once
/// The one time base of log lines: seconds since the start of the recording being processed
/// (its first message), with the recording's own stamp next to it where that helps to find
/// the message in the bag ("12.38 s (bag 112.381)"). The origin is process-wide, as the
/// logger is: feed() sets it at the first message of each recording, lion_node at the first
/// message it receives. Before an origin is set a time is shown as the stamp itself
/// ("t=112.381"). Thread-safe.
#include <optional>
#include <string>

#include "lion/core/log_time.h"

namespace lion {

/// t0 [s]: the stamp that is "0 s" in the log lines from now on.
void setLogTimeOrigin(double t0);
void clearLogTimeOrigin();
std::optional<double> logTimeOrigin();

/// "12.38 s": t - t0 with two decimals; "t=112.381" without an origin.
std::string sinceStart(double t);
/// "12.38 s (bag 112.381)": sinceStart(t) and the stamp with stamp_decimals (0..9);
/// "t=112.381" without an origin.
std::string sinceStartAndStamp(double t, int stamp_decimals = 3);

}  // namespace lion
