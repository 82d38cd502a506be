#include "lion/config/field.h"

#include <cmath>
#include <sstream>

namespace lion::cfg {

std::string describe(const Constraint& c) {
  std::ostringstream os;
  if (!c.choices.empty()) {
    os << "one of {";
    for (std::size_t i = 0; i < c.choices.size(); ++i) os << (i ? ", " : "") << c.choices[i];
    os << "}";
    return os.str();
  }
  os << (c.lo_open ? "(" : "[") << c.lo << ", " << c.hi << (c.hi_open ? ")" : "]");
  return os.str();
}

std::string check(double value, const Constraint& c) {
  if (!std::isfinite(value)) return "must be a finite number";
  const bool below = c.lo_open ? value <= c.lo : value < c.lo;
  const bool above = c.hi_open ? value >= c.hi : value > c.hi;
  if (below || above) {
    std::ostringstream os;
    os << "value " << value << " is out of range " << describe(c);
    return os.str();
  }
  return "";
}

std::string check(const std::string& value, const Constraint& c) {
  if (c.choices.empty()) return "";
  for (const auto& s : c.choices) {
    if (s == value) return "";
  }
  return "'" + value + "' is not " + describe(c);
}

std::string check(const std::vector<double>& value, const Constraint& c) {
  if (c.size != 0 && value.size() != c.size) {
    return "expected " + std::to_string(c.size) + " numbers, got " + std::to_string(value.size());
  }
  for (double x : value) {
    if (!std::isfinite(x)) return "must contain finite numbers only";
  }
  return "";
}

}  // namespace lion::cfg
