#pragma once
/// A lidar + IMU rig carried by a walking person (platform `handheld`): 6-DoF motion on top
/// of the planar walk that the route follower produces (planar_motion.h, with walking limits
/// in the `robot:` section). Added to the walk:
///  - the carry height above the floor under the walker (World::floorHeight, averaged over
///    the footprint; the rig does not tilt with the floor);
///  - the gait: a vertical bob at the step frequency, a lateral sway and roll/yaw sway at
///    half of it (one stride = two steps), a pitch nod at the step frequency; the gait fades
///    in with the walking speed, so the rig is still wherever the walker stands;
///  - hand tremor (two sines per axis, 3-8 Hz), off while standing at the start;
///  - look-around yaw excursions (there and back, sin^2 shaped, peak yaw rate drawn up to
///    `look_rate_max`) while the walker goes straight, and occasional pitch swings of 15-30 deg
///    (looking up to the ceiling or down to the floor);
///  - an optional calibration wave (off by default): the rig swung on purpose in roll, pitch,
///    yaw and height by sines of fixed, mutually incommensurate periods (wave_period times 1,
///    1.37, 0.71 and 1.19), faded in over 2 s once the walker sets off.
/// The result is the same C2 spline of the IMU body B as for the ground robot
/// (GroundTruthTrajectory, frames as in terrain_follower.h): the IMU samples its exact
/// derivatives, the lidar its poses.
#include "lion/config/field.h"
#include "lion/sim/planar_motion.h"
#include "lion/sim/terrain_follower.h"

namespace lion::sim {

struct HandheldConfig : cfg::Section {
  double carry_height = 1.3;        ///< IMU (body B) above the floor [m]
  double nominal_speed = 1.25;      ///< walking speed of the full gait and the nominal step frequency [m/s]
  double step_frequency = 2.0;      ///< steps per second at nominal_speed (scales with sqrt(speed)) [Hz]
  double bob_amplitude = 0.015;     ///< vertical bob amplitude (peak to peak: twice) [m]
  double sway_lateral = 0.02;       ///< lateral sway amplitude at half the step frequency [m]
  double sway_roll = 0.035;         ///< roll sway amplitude at half the step frequency [rad]
  double sway_pitch = 0.02;         ///< pitch nod amplitude at the step frequency [rad]
  double sway_yaw = 0.025;          ///< yaw sway amplitude at half the step frequency [rad]
  double tremor_angle = 0.002;      ///< hand tremor amplitude per axis [rad]
  double look_rate = 0.08;          ///< look-around excursions per second (Poisson) [1/s]
  double look_angle_min = 0.5;      ///< excursion amplitude range [rad]
  double look_angle_max = 1.1;      ///< [rad]
  double look_rate_min = 1.0;       ///< peak yaw rate range of an excursion [rad/s]
  double look_rate_max = 1.6;       ///< [rad/s] (92 deg/s; sway and tremor add a few deg/s)
  double tilt_rate = 0.03;          ///< pitch swings per second (Poisson) [1/s]
  double tilt_angle_min = 0.26;     ///< pitch swing amplitude range [rad] (15 deg)
  double tilt_angle_max = 0.5;      ///< [rad] (29 deg)
  double tilt_duration = 3.0;       ///< duration of one pitch swing, there and back [s]
  double floor_footprint = 0.6;     ///< the floor height is averaged over a cross of this size [m]
  double wave_roll = 0.0;           ///< calibration wave: roll amplitude [rad]
  double wave_pitch = 0.0;          ///< calibration wave: pitch amplitude [rad]
  double wave_yaw = 0.0;            ///< calibration wave: yaw amplitude [rad]
  double wave_height = 0.0;         ///< calibration wave: vertical amplitude [m]
  double wave_period = 4.0;         ///< calibration wave: period of the roll sine (the others scale with it) [s]

  template <class V>
  void visit(V& v) {
    v("carry_height", carry_height, cfg::range(0.2, 3.0));
    v("nominal_speed", nominal_speed, cfg::range(0.2, 5.0));
    v("step_frequency", step_frequency, cfg::range(0.3, 5.0));
    v("bob_amplitude", bob_amplitude, cfg::range(0.0, 0.2));
    v("sway_lateral", sway_lateral, cfg::range(0.0, 0.2));
    v("sway_roll", sway_roll, cfg::range(0.0, 0.5));
    v("sway_pitch", sway_pitch, cfg::range(0.0, 0.5));
    v("sway_yaw", sway_yaw, cfg::range(0.0, 0.5));
    v("tremor_angle", tremor_angle, cfg::range(0.0, 0.05));
    v("look_rate", look_rate, cfg::range(0.0, 2.0));
    v("look_angle_min", look_angle_min, cfg::range(0.0, 3.0));
    v("look_angle_max", look_angle_max, cfg::range(0.0, 3.0));
    v("look_rate_min", look_rate_min, cfg::range(0.05, 10.0));
    v("look_rate_max", look_rate_max, cfg::range(0.05, 10.0));
    v("tilt_rate", tilt_rate, cfg::range(0.0, 2.0));
    v("tilt_angle_min", tilt_angle_min, cfg::range(0.0, 1.2));
    v("tilt_angle_max", tilt_angle_max, cfg::range(0.0, 1.2));
    v("tilt_duration", tilt_duration, cfg::range(0.5, 30.0));
    v("floor_footprint", floor_footprint, cfg::range(0.0, 3.0));
    v("wave_roll", wave_roll, cfg::range(0.0, 0.8));
    v("wave_pitch", wave_pitch, cfg::range(0.0, 0.8));
    v("wave_yaw", wave_yaw, cfg::range(0.0, 1.5));
    v("wave_height", wave_height, cfg::range(0.0, 0.5));
    v("wave_period", wave_period, cfg::range(0.5, 60.0));
  }
  std::string validate() const {
    if (look_angle_max < look_angle_min) return "look_angle_max must not be below look_angle_min";
    if (look_rate_max < look_rate_min) return "look_rate_max must not be below look_rate_min";
    if (tilt_angle_max < tilt_angle_min) return "tilt_angle_max must not be below tilt_angle_min";
    return "";
  }
};

/// `world` may be null: a flat floor at z = 0.
GroundTruthTrajectory followHandheld(const PlanarMotion& motion, const World* world, const HandheldConfig& config,
                                     double t_start, Rng& rng);

}  // namespace lion::sim
