#pragma once
/// Field descriptions for config structs. A config struct lists its fields once, in
/// `template <class V> void visit(V& v)`, as v("key", member, constraint, "description [unit]").
/// The YAML reader, the dumper, the validator, the ROS parameter override and the
/// documentation generator (docs/configuration.md) all walk that list, so defaults live only
/// in the struct's member initializers and no key is restated anywhere else.
///
/// Enum members: an enum class E is a config enum when a function `enumNames(E)` declared
/// next to it (found by argument-dependent lookup) returns the names of its values 0..N-1 in
/// order. The YAML reads and writes such a member by name; any other name is a ConfigError
/// that names the key and the allowed values.
#include <array>
#include <cstddef>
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
      : ConfigError(key, "config key '" + key + "': " + what, Message{}) {}
  /// A key the config no longer has at this place: "config key 'old' has moved to 'new'".
  static ConfigError moved(const std::string& old_key, const std::string& new_key) {
    return ConfigError(old_key, "config key '" + old_key + "' has moved to '" + new_key + "'", Message{});
  }
  /// The same error with a context (e.g. " (in FILE)") appended to the message.
  ConfigError withContext(const std::string& context) const { return ConfigError(key_, what() + context, Message{}); }
  const std::string& key() const { return key_; }

 private:
  struct Message {};
  ConfigError(const std::string& key, const std::string& message, Message) : std::runtime_error(message), key_(key) {}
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

/// A key that moved: old dotted path -> new dotted path (both from the root section).
struct MovedKey {
  const char* from;
  const char* to;
};
using MovedKeys = std::vector<MovedKey>;

/// Config structs derive from Section; the walkers recurse into members that are Sections.
struct Section {};
template <class T>
constexpr bool kIsSection = std::is_base_of_v<Section, T>;

template <class T, class = void>
struct HasValidate : std::false_type {};
template <class T>
struct HasValidate<T, std::void_t<decltype(std::declval<const T&>().validate())>> : std::true_type {};

// ---- enums ----------------------------------------------------------------------------
template <class E, class = void>
struct IsConfigEnum : std::false_type {};
template <class E>
struct IsConfigEnum<E, std::void_t<decltype(enumNames(std::declval<E>()))>> : std::is_enum<E> {};
template <class E>
constexpr bool kIsEnum = IsConfigEnum<E>::value;

template <class T>
struct IsEnumList : std::false_type {};
template <class E>
struct IsEnumList<std::vector<E>> : IsConfigEnum<E> {};
template <class T>
constexpr bool kIsEnumList = IsEnumList<T>::value;

/// The name of an enum value ("<invalid>" for a value outside the names table).
template <class E>
std::string enumName(E e) {
  const auto names = enumNames(e);
  const auto i = static_cast<std::size_t>(e);
  return i < names.size() ? names[i] : "<invalid>";
}

/// The allowed names of an enum type, in order.
template <class E>
std::vector<std::string> enumChoices() {
  const auto names = enumNames(E{});
  return std::vector<std::string>(names.begin(), names.end());
}

std::string describe(const Constraint& c);

/// The value named `name`; throws ConfigError naming `key` and the allowed names.
template <class E>
E enumFromName(const std::string& key, const std::string& name) {
  const auto names = enumNames(E{});
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (name == names[i]) return static_cast<E>(i);
  }
  throw ConfigError(key, "'" + name + "' is not " + describe(oneOf(enumChoices<E>())));
}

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
  void operator()(const char* key, T& value, const Constraint& c = {}, const char* /*doc*/ = "") {
    const std::string path = prefix_.empty() ? key : prefix_ + "." + key;
    if constexpr (kIsSection<T>) {
      Validator sub(path);
      run(value, sub, path);
    } else if constexpr (kIsEnum<T>) {
      checkEnum(path, value);
    } else if constexpr (kIsEnumList<T>) {
      for (const auto& e : value) checkEnum(path, e);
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
  template <class E>
  static void checkEnum(const std::string& path, E e) {
    if (static_cast<std::size_t>(e) >= enumNames(e).size()) {
      throw ConfigError(path, "invalid value, expected " + describe(oneOf(enumChoices<E>())));
    }
  }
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
