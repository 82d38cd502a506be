#include "lion/config/lion_config.h"

#include <fstream>
#include <sstream>

#include "lion/config/yaml_io.h"

namespace lion {

LionConfig loadConfigString(const std::string& yaml) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError("<root>", std::string("invalid YAML: ") + e.what());
  }
  LionConfig config;
  cfg::readSection(node, config);
  return config;
}

LionConfig loadConfigFile(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ConfigError("<file>", "cannot open config file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return loadConfigString(ss.str());
  } catch (const ConfigError& e) {
    throw ConfigError(e.key(), std::string(e.what()).substr(std::string(e.what()).find(": ") + 2) + " (in " + path + ")");
  }
}

void overlayConfigFile(LionConfig& config, const std::string& path) {
  YAML::Node node;
  try {
    node = YAML::LoadFile(path);
  } catch (const YAML::BadFile&) {
    throw ConfigError("<file>", "cannot open config file '" + path + "'");
  } catch (const YAML::Exception& e) {
    throw ConfigError("<root>", std::string("invalid YAML: ") + e.what() + " (in " + path + ")");
  }
  LionConfig out = config;
  try {
    cfg::readSection(node, out);
    validateConfig(out);
  } catch (const ConfigError& e) {
    throw ConfigError(e.key(), std::string(e.what()).substr(std::string(e.what()).find(": ") + 2) + " (in " + path + ")");
  }
  config = out;
}

std::string dumpConfig(const LionConfig& config) { return cfg::dumpSection(config); }

}  // namespace lion
