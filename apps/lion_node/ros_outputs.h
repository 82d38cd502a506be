#pragma once
/// LION outputs -> ROS messages for lion_node (the io module converts the inputs).
#include <diagnostic_msgs/DiagnosticStatus.h>
#include <geometry_msgs/PoseStamped.h>
#include <geometry_msgs/TransformStamped.h>
#include <nav_msgs/Odometry.h>
#include <sensor_msgs/PointCloud2.h>

#include <Eigen/Core>
#include <string>
#include <vector>

#include "lion/core/types.h"
#include "lion/estimator/outputs.h"

namespace lion::node {

/// Pose of B in W, twist in B (v = R^T v_W, omega_B). The pose covariance is the
/// estimator's [phi; rho] right-perturbation covariance turned into ROS order (x y z,
/// rot x y z) in the odometry frame: blockdiag(R, R) P blockdiag(R, R)^T. The twist
/// covariance is not estimated: left zero.
nav_msgs::Odometry toOdometryMsg(const OdometryOutput& o, const std::string& odom_frame, const std::string& base_frame);

geometry_msgs::TransformStamped toTransformMsg(double t, const Pose& T_parent_child, const std::string& parent,
                                               const std::string& child);

geometry_msgs::PoseStamped toPoseStampedMsg(double t, const Pose& T, const std::string& frame);

/// x y z float32 points.
sensor_msgs::PointCloud2 toCloudMsg(double t, const std::vector<Eigen::Vector3f>& points, const std::string& frame);

/// diagnostic_msgs level of a health state (INITIALIZING is reported as WARN).
std::uint8_t diagnosticLevel(HealthState s);

/// Appends key/value to a status.
void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key, const std::string& value);
void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key, double value);
void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key, std::size_t value);

}  // namespace lion::node
