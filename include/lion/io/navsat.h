#pragma once
/// GNSS fixes (sensor_msgs/NavSatFix) from a recording, and their conversion to a local
/// East-North-Up frame: WGS84 geodetic -> ECEF -> ENU at a reference fix.
#include <string>
#include <vector>

#include "lion/core/se3.h"

namespace lion {

/// One fix, as in sensor_msgs/NavSatFix.
struct NavSatFix {
  double t = 0.0;                 ///< header stamp [s] (record time when the stamp is 0)
  double latitude = 0.0;          ///< [deg]
  double longitude = 0.0;         ///< [deg]
  double altitude = 0.0;          ///< above the WGS84 ellipsoid [m]
  int status = 0;                 ///< -1 no fix, 0 fix, 1 SBAS, 2 GBAS
  Mat3 position_covariance = Mat3::Zero();  ///< ENU [m^2]
  int covariance_type = 0;        ///< 0 unknown, 1 approximated, 2 diagonal known, 3 known
};

struct StampedPosition {
  double t = 0.0;                 ///< [s]
  Vec3 p = Vec3::Zero();          ///< [m]
};

/// All fixes on `topic` of a recording (a ROS 1 bag, a rosbag2 directory, a bare .mcap or
/// .db3: lion/io/recording.h), in time order. Throws BagError (bag_reader.h) for a missing
/// or unreadable recording, a topic that is absent or not sensor_msgs/NavSatFix.
std::vector<NavSatFix> readNavSatFixes(const std::string& bag_path, const std::string& topic = "/fix");

/// WGS84 geodetic (degrees, metres) to Earth-centred Earth-fixed [m].
Vec3 geodeticToEcef(double latitude_deg, double longitude_deg, double altitude_m);

/// A local tangent frame: x east, y north, z up, origin at the reference point.
class LocalEnu {
 public:
  LocalEnu(double latitude_deg, double longitude_deg, double altitude_m);
  Vec3 toEnu(double latitude_deg, double longitude_deg, double altitude_m) const;
  /// Rotation from ECEF to ENU.
  const Mat3& R_enu_ecef() const { return R_enu_ecef_; }

 private:
  Vec3 origin_ecef_;
  Mat3 R_enu_ecef_;
};

/// Fixes with status >= 0 (a fix) converted to ENU at the first of them; non-finite
/// coordinates are skipped. Empty when there is no valid fix.
std::vector<StampedPosition> fixesToEnu(const std::vector<NavSatFix>& fixes);

}  // namespace lion
