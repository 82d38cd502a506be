#include "lion/config/yaml_io.h"

#include <algorithm>

namespace lion::cfg {

namespace {
bool startsWith(const std::string& s, const std::string& prefix) { return s.compare(0, prefix.size(), prefix) == 0; }

/// The first key at or below `path` in `value` that the table lists.
const MovedKey* firstMoved(const std::string& path, const YAML::Node& value, const MovedKeys& moved) {
  for (const MovedKey& m : moved) {
    if (path == m.from) return &m;
  }
  if (!value.IsMap()) return nullptr;
  for (const auto& kv : value) {
    if (const MovedKey* m = firstMoved(path + "." + kv.first.as<std::string>(), kv.second, moved)) return m;
  }
  return nullptr;
}
}  // namespace

ConfigError unknownKeyError(const std::string& path, const YAML::Node& value, const MovedKeys* moved) {
  if (!moved) return ConfigError(path, "unknown key");
  if (const MovedKey* m = firstMoved(path, value, *moved)) return ConfigError::moved(m->from, m->to);
  // A section whose keys all moved (e.g. an empty one): name where they went.
  std::vector<std::string> sections;
  for (const MovedKey& m : *moved) {
    if (!startsWith(m.from, path + ".")) continue;
    const std::string to = m.to;
    const std::string section = to.substr(0, to.find('.'));
    if (std::find(sections.begin(), sections.end(), section) == sections.end()) sections.push_back(section);
  }
  if (sections.empty()) return ConfigError(path, "unknown key");
  std::string list;
  for (const auto& s : sections) list += (list.empty() ? "" : ", ") + s;
  return ConfigError(path, "unknown key (its keys have moved to: " + list + ")");
}

}  // namespace lion::cfg
