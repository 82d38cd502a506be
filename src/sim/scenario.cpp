#include "lion/sim/scenario.h"

#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <set>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "lion/config/yaml_io.h"
#include "lion/sim/realism.h"

namespace lion::sim {

std::string Scenario::validate() const {
  if (name.empty()) return "name must not be empty";
  for (char c : name) {
    if (c == '/' || c == '\\' || c == ' ') return "name must be usable as a file name (no '/', '\\' or spaces)";
  }
  if (platform == "handheld" && wheel.enabled) return "a handheld rig has no wheel odometry: set wheel.enabled: false";
  return "";
}

namespace {

struct RealismOnly : cfg::Section {
  std::string realism = "ideal";
  template <class V>
  void visit(V& v) {
    v("realism", realism, cfg::oneOf({"ideal", "field"}));
  }
};

// The profile named by the file's `realism` key (read on its own, before the other keys).
std::string realismOf(const YAML::Node& node, const std::string& realism_override) {
  if (!realism_override.empty()) return realism_override;
  if (!node.IsMap() || !node["realism"]) return "ideal";
  RealismOnly only;
  YAML::Node just;
  just["realism"] = node["realism"];
  cfg::readSection(just, only);
  return only.realism;
}

}  // namespace

Scenario loadScenarioString(const std::string& yaml, const std::string& realism_override) {
  YAML::Node node;
  try {
    node = YAML::Load(yaml);
  } catch (const YAML::Exception& e) {
    throw ConfigError("<root>", std::string("invalid YAML: ") + e.what());
  }
  const std::string realism = realismOf(node, realism_override);
  Scenario s;
  try {
    applyRealismProfile(s, realism);
  } catch (const std::invalid_argument& e) {
    throw ConfigError("realism", e.what());
  }
  cfg::readSection(node, s);
  s.realism = realism;
  return s;
}

Scenario loadScenarioFile(const std::string& path, const std::string& realism_override) {
  std::ifstream in(path);
  if (!in) throw ConfigError("<file>", "cannot open scenario file '" + path + "'");
  std::stringstream ss;
  ss << in.rdbuf();
  try {
    return loadScenarioString(ss.str(), realism_override);
  } catch (const ConfigError& e) {
    const std::string what = e.what();
    throw ConfigError(e.key(), what.substr(what.find(": ") + 2) + " (in " + path + ")");
  }
}

std::string dumpScenario(const Scenario& scenario) { return cfg::dumpSection(scenario); }

std::vector<std::string> scenarioSearchPath(const std::vector<std::string>& extra) {
  namespace fs = std::filesystem;
  std::vector<std::string> dirs;
  if (const char* env = std::getenv("LION_SCENARIO_DIR"); env != nullptr && *env != '\0') dirs.emplace_back(env);
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec) {
    const fs::path dir = exe.parent_path();
    dirs.push_back((dir / ".." / ".." / "config" / "scenarios").lexically_normal().string());
    dirs.push_back((dir / ".." / "config" / "scenarios").lexically_normal().string());
  }
  dirs.emplace_back("config/scenarios");
  dirs.insert(dirs.end(), extra.begin(), extra.end());
  return dirs;
}

std::string findScenario(const std::string& name_or_path, const std::vector<std::string>& extra_dirs) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (fs::is_regular_file(name_or_path, ec)) return name_or_path;
  const bool looks_like_path = name_or_path.find('/') != std::string::npos ||
                               (name_or_path.size() > 5 && name_or_path.substr(name_or_path.size() - 5) == ".yaml");
  if (looks_like_path) throw std::runtime_error("scenario file '" + name_or_path + "' does not exist");
  std::string tried;
  for (const std::string& dir : scenarioSearchPath(extra_dirs)) {
    const fs::path p = fs::path(dir) / (name_or_path + ".yaml");
    if (fs::is_regular_file(p, ec)) return p.string();
    tried += "\n  " + dir;
  }
  throw std::runtime_error("no scenario named '" + name_or_path + "'; looked for " + name_or_path + ".yaml in:" + tried);
}

std::vector<std::string> scenarioNames(const std::vector<std::string>& extra_dirs) {
  namespace fs = std::filesystem;
  std::set<std::string> names;
  for (const std::string& dir : scenarioSearchPath(extra_dirs)) {
    std::error_code ec;
    for (fs::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
      if (it->path().extension() == ".yaml" && it->is_regular_file(ec)) names.insert(it->path().stem().string());
    }
  }
  return {names.begin(), names.end()};
}

}  // namespace lion::sim
