#include <cmath>
#include <optional>

#include "lion/io/navsat.h"

namespace lion {
namespace {
constexpr double kA = 6378137.0;                 // WGS84 semi-major axis [m]
constexpr double kF = 1.0 / 298.257223563;       // flattening
constexpr double kE2 = kF * (2.0 - kF);          // first eccentricity squared
constexpr double kDeg = M_PI / 180.0;
}  // namespace

Vec3 geodeticToEcef(double latitude_deg, double longitude_deg, double altitude_m) {
  const double lat = latitude_deg * kDeg, lon = longitude_deg * kDeg;
  const double s = std::sin(lat), c = std::cos(lat);
  const double N = kA / std::sqrt(1.0 - kE2 * s * s);  // prime vertical radius of curvature
  return Vec3((N + altitude_m) * c * std::cos(lon), (N + altitude_m) * c * std::sin(lon),
              (N * (1.0 - kE2) + altitude_m) * s);
}

LocalEnu::LocalEnu(double latitude_deg, double longitude_deg, double altitude_m)
    : origin_ecef_(geodeticToEcef(latitude_deg, longitude_deg, altitude_m)) {
  const double lat = latitude_deg * kDeg, lon = longitude_deg * kDeg;
  const double sl = std::sin(lat), cl = std::cos(lat), so = std::sin(lon), co = std::cos(lon);
  R_enu_ecef_ << -so, co, 0.0,                //
      -sl * co, -sl * so, cl,                 //
      cl * co, cl * so, sl;
}

Vec3 LocalEnu::toEnu(double latitude_deg, double longitude_deg, double altitude_m) const {
  return R_enu_ecef_ * (geodeticToEcef(latitude_deg, longitude_deg, altitude_m) - origin_ecef_);
}

std::vector<StampedPosition> fixesToEnu(const std::vector<NavSatFix>& fixes) {
  std::vector<StampedPosition> out;
  std::optional<LocalEnu> enu;
  for (const NavSatFix& f : fixes) {
    if (f.status < 0 || !std::isfinite(f.latitude) || !std::isfinite(f.longitude) || !std::isfinite(f.altitude)) continue;
    if (!enu) enu.emplace(f.latitude, f.longitude, f.altitude);
    out.push_back({f.t, enu->toEnu(f.latitude, f.longitude, f.altitude)});
  }
  return out;
}

}  // namespace lion
