#pragma once
/// Non-repetitive scan pattern of a Livox Mid-360 (lidar model `livox-mid360`).
///
/// Four laser lines fire together (one "column" of 4 beams) every 20 us: 200 000 points per
/// second, 20 000 per 0.1 s frame (Livox Mid-360 user manual: 200 000 points/s, 10 Hz).
/// The field of view is 360 deg in azimuth and -7..+52 deg in elevation (same manual).
/// Livox does not publish the pattern itself; this one is assumed: the head turns at
/// kRotorHz about z_L (the four lines 90 deg apart in azimuth) while each line's elevation
/// sweeps the vertical field as a triangle wave at kSweepHz (a different phase per line).
/// Both rates are incommensurate with each other and with 10 Hz, so the beams of one frame
/// do not repeat in the next and the coverage of the field densifies over time, as Livox's
/// non-repetitive patterns do. Per 0.1 s frame the traces cross the field about 360 times,
/// about 1 deg apart in azimuth, and a crossing holds about 55 beams, about 1 deg apart in
/// elevation.
///
/// Angles follow the spinning presets' convention: the beam of azimuth az and elevation el
/// points along (cos el cos az, -cos el sin az, sin el) in L (az clockwise from x_L).
namespace lion::sim {

struct LivoxBeam {
  double azimuth = 0.0;    ///< [rad] in [0, 2 pi)
  double elevation = 0.0;  ///< [rad] in [kMinElevation, kMaxElevation]
};

struct LivoxMid360Pattern {
  static constexpr int kLines = 4;
  static constexpr double kFiringPeriod = 20.0e-6;             ///< one firing of the 4 lines [s]
  static constexpr double kMinElevationDeg = -7.0;             ///< [deg]
  static constexpr double kMaxElevationDeg = 52.0;             ///< [deg]
  static constexpr double kRotorHz = 12.360679774997896;       ///< head rotation [rev/s] (assumed)
  static constexpr double kSweepHz = 447.21359549995793;       ///< elevation triangle waves per second (assumed)

  /// Nominal direction of `line` (0..3) fired at time t [s] (any epoch: the pattern is a
  /// function of the device's free-running clock).
  static LivoxBeam beam(double t, int line);
  /// Angle between consecutive firings of one line (about 1.1 deg) [rad].
  static double firingStep();
};

}  // namespace lion::sim
