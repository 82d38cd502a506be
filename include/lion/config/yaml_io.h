#pragma once
/// YAML <-> config sections, through each section's visit(). Unknown keys are errors.
#include <yaml-cpp/yaml.h>

#include <set>
#include <sstream>
#include <string>

#include "lion/config/field.h"

namespace lion::cfg {

/// Reads fields present in a YAML map into a section, leaving absent ones at their
/// current (default) values. Throws ConfigError for unknown keys and wrong types.
class YamlReader {
 public:
  YamlReader(const YAML::Node& node, std::string prefix) : node_(node), prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* key, T& value, const Constraint& = {}) {
    known_.insert(key);
    const YAML::Node child = node_[key];
    if (!child) return;
    const std::string path = join(key);
    if constexpr (kIsSection<T>) {
      read(child, value, path);
    } else {
      try {
        if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
          if (!child.IsSequence()) throw ConfigError(path, "expected a list");
        } else {
          if (!child.IsScalar()) throw ConfigError(path, "expected a scalar value");
        }
        value = child.as<T>();
      } catch (const YAML::Exception& e) {
        throw ConfigError(path, std::string("cannot be read as the expected type (") + e.what() + ")");
      }
    }
  }

  /// Reads `node` into `section` and rejects keys the section does not declare.
  template <class S>
  static void read(const YAML::Node& node, S& section, const std::string& path) {
    if (!node || node.IsNull()) return;
    if (!node.IsMap()) throw ConfigError(path.empty() ? "<root>" : path, "expected a mapping");
    YamlReader r(node, path);
    section.visit(r);
    for (const auto& kv : node) {
      const std::string k = kv.first.as<std::string>();
      if (!r.known_.count(k)) throw ConfigError(r.join(k), "unknown key");
    }
  }

 private:
  std::string join(const std::string& k) const { return prefix_.empty() ? k : prefix_ + "." + k; }
  YAML::Node node_;
  std::string prefix_;
  std::set<std::string> known_;
};

/// Writes a section's fields into a YAML emitter (block style, nested sections as maps).
class YamlWriter {
 public:
  explicit YamlWriter(YAML::Emitter& out) : out_(out) {}

  template <class T>
  void operator()(const char* key, T& value, const Constraint& = {}) {
    out_ << YAML::Key << key << YAML::Value;
    if constexpr (kIsSection<T>) {
      out_ << YAML::BeginMap;
      value.visit(*this);
      out_ << YAML::EndMap;
    } else if constexpr (std::is_same_v<T, std::vector<double>> || std::is_same_v<T, std::vector<std::string>>) {
      out_ << YAML::Flow << value;
    } else if constexpr (std::is_same_v<T, double>) {
      out_ << YAML::Precision(10) << value;
    } else {
      out_ << value;
    }
  }

 private:
  YAML::Emitter& out_;
};

/// Loads a section from YAML text/node, validates it; throws ConfigError.
template <class S>
void readSection(const YAML::Node& node, S& section) {
  YamlReader::read(node, section, "");
  validateConfig(section);
}

template <class S>
std::string dumpSection(S section) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  YamlWriter w(out);
  section.visit(w);
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace lion::cfg
