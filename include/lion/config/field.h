#pragma once
/// Field descriptions for config structs. A config struct lists its fields once, in
/// `template <class V> void visit(V& v)`, as v("key", member, constraint). The YAML
/// reader, the dumper and the validator all walk that list, so defaults live only in the
/// struct's member initializers and no key is restated anywhere else.
#include <array>
#include <limits>
#include <stdexcept>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace lion {

/// A bad config: names the key (dotted path) and what is wrong with it.
class ConfigError : public std::runtime_error {
 public:
  ConfigError(const std::string& key, const std::string& what)
      : std::runtime_error("config key '" + key + "': " + what), key_(key) {}
  const std::string& key() const { return key_; }

 private:
  std::string key_;
};

namespace cfg {

/// Constraint on a field: numeric range and/or a list of allowed strings.
struct Constraint {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;  ///< lo itself is excluded
  bool hi_open = false;
  std::vector<std::string> choices;  ///< for strings: allowed values (empty = any)
  std::size_t size = 0;              ///< for std::vector<double>: required length (0 = any)
};

inline Constraint any() { return {}; }
inline Constraint positive() { Constraint c; c.lo = 0.0; c.lo_open = true; return c; }
inline Constraint nonNegative() { Constraint c; c.lo = 0.0; return c; }
inline Constraint range(double lo, double hi) { Constraint c; c.lo = lo; c.hi = hi; return c; }
inline Constraint atLeast(double lo) { Constraint c; c.lo = lo; return c; }
inline Constraint oneOf(std::vector<std::string> choices) { Constraint c; c.choices = std::move(choices); return c; }
inline Constraint ofSize(std::size_t n) { Constraint c; c.size = n; return c; }

/// Config structs derive from Section; the walkers recurse into members that are Sections.
struct Section {};
template <class T>
constexpr bool kIsSection = std::is_base_of_v<Section, T>;

template <class T, class = void>
struct HasValidate : std::false_type {};
template <class T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

std::string describe(const Constraint& c);

/// Checks one scalar against its constraint; returns an error message or "".
std::string check(double value, const Constraint& c);
std::string check(const std::string& value, const Constraint& c);
std::string check(const std::vector<double>& value, const Constraint& c);

/// Walks a section and throws ConfigError for the first field out of its constraint or
/// the first section whose validate() returns a message.
class Validator {
 public:
  explicit Validator(std::string prefix = "") : prefix_(std::move(prefix)) {}

  template <class T>
  void operator()(const char* key, T& value, const Constraint& c = {}) {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if constexpr (kIsSection<T>) {
      Validator sub(path);
      run(value, sub, path);
    } else if constexpr (std::is_same_v<T, bool>) {
      (void)c;
    } else if constexpr (std::is_arithmetic_v<T>) {
      fail(path, check(static_cast<double>(value), c));
    } else if constexpr (std::is_same_v<T, std::string> || std::is_same_v<T, std::vector<double>>) {
      fail(path, check(value, c));
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
      for (const auto& s : value) fail(path, check(s, c));
    }
  }

  template <class S>
  static void run(S& section, Validator& v, const std::string& path) {
    section.visit(v);
    if constexpr (HasValidate<S>::value) {
      const std::string msg = section.validate();
      if (!msg.empty()) throw ConfigError(path.empty() ? "<root>" : path, msg);
    }
  }

 private:
  static void fail(const std::string& path, const std::string& msg) {
    if (!msg.empty()) throw ConfigError(path, msg);
  }
  std::string prefix_;
};

}  // namespace cfg

/// Validates a config section (recursively); throws ConfigError naming the key.
template <class S>
void validateConfig(S& section) {
  cfg::Validator v;
  cfg::Validator::run(section, v, "");
}

}  // namespace lion
