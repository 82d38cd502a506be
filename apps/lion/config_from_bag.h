#pragma once
/// `lion config --from-bag BAG`: a starting config written from what a recording holds
/// (any format lion/io/recording.h opens): the IMU, lidar and wheel topics it finds, T_B_L
/// from /tf_static, the IMU and lidar rates from the header stamps, the lidar's point layout
/// and time field. The YAML holds the sensor sections (imu, lidar, wheel, extrinsics), every
/// key with its description and unit as a comment, and comments on what was found in the
/// recording, what was chosen among several candidates and what is left to set.
#include <string>
#include <vector>

#include "lion/config/lion_config.h"

namespace lion::cli {

/// A line for stderr: a warning (a choice to check, something missing) or information.
struct ConfigNote {
  bool warning = true;
  std::string text;
};

struct ConfigFromBag {
  std::string yaml;                ///< the config text (loads with loadConfigString)
  LionConfig config;               ///< what it loads as
  std::vector<ConfigNote> notes;   ///< for stderr: candidates not chosen, sensors not found, the extrinsic
};

/// Reads the recording at `path` (summarizeBag, readStaticExtrinsic); keys it gives no value
/// for keep their values in `base`. Throws BagError for a recording that cannot be read.
ConfigFromBag configFromBag(const std::string& path, const LionConfig& base = {});

}  // namespace lion::cli
