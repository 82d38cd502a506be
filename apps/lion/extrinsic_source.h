#pragma once
/// Where a run's T_B_L comes from: the config file when it sets extrinsics.T_B_L, else the
/// recording's /tf_static (extrinsics.from_tf), else the default; `lion run` and
/// `lion calibrate` resolve it the same way.
#include <string>

#include "lion/config/lion_config.h"

namespace lion::cli {

/// Whether the config file (may be "") writes extrinsics.T_B_L itself.
bool configSetsExtrinsic(const std::string& config_file);

/// Sets config.extrinsics.T_B_L from the config file or the recording's /tf_static, logs
/// the choice and any clash.
void resolveExtrinsic(const std::string& recording, const std::string& config_file, LionConfig& config);

}  // namespace lion::cli
