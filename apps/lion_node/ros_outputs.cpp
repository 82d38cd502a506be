// LION outputs -> ROS messages (see ros_outputs.h).
#include "ros_outputs.h"

#include <sensor_msgs/PointField.h>

#include <cstring>
#include <cstdio>

namespace lion::node {
namespace {

geometry_msgs::Quaternion toQuat(const Pose& T) {
  const Quat q(T.linear());
  geometry_msgs::Quaternion m;
  m.x = q.x();
  m.y = q.y();
  m.z = q.z();
  m.w = q.w();
  return m;
}

}  // namespace

nav_msgs::Odometry toOdometryMsg(const OdometryOutput& o, const std::string& odom_frame, const std::string& base_frame) {
  nav_msgs::Odometry m;
  m.header.stamp = ros::Time(o.t);
  m.header.frame_id = odom_frame;
  m.child_frame_id = base_frame;
  const Vec3 p = o.T_W_B.translation();
  m.pose.pose.position.x = p.x();
  m.pose.pose.position.y = p.y();
  m.pose.pose.position.z = p.z();
  m.pose.pose.orientation = toQuat(o.T_W_B);

  const Mat3 R = o.T_W_B.linear();
  Mat6 G = Mat6::Zero();  // [dp_W; dtheta_W] = G [phi; rho]
  G.block<3, 3>(0, 3) = R;
  G.block<3, 3>(3, 0) = R;
  const Mat6 C = G * o.covariance * G.transpose();
  for (int r = 0; r < 6; ++r) {
    for (int c = 0; c < 6; ++c) m.pose.covariance[static_cast<std::size_t>(r * 6 + c)] = C(r, c);
  }
  const Vec3 v_B = R.transpose() * o.v_W;
  m.twist.twist.linear.x = v_B.x();
  m.twist.twist.linear.y = v_B.y();
  m.twist.twist.linear.z = v_B.z();
  m.twist.twist.angular.x = o.omega_B.x();
  m.twist.twist.angular.y = o.omega_B.y();
  m.twist.twist.angular.z = o.omega_B.z();
  return m;
}

geometry_msgs::TransformStamped toTransformMsg(double t, const Pose& T, const std::string& parent,
                                               const std::string& child) {
  geometry_msgs::TransformStamped m;
  m.header.stamp = ros::Time(t);
  m.header.frame_id = parent;
  m.child_frame_id = child;
  m.transform.translation.x = T.translation().x();
  m.transform.translation.y = T.translation().y();
  m.transform.translation.z = T.translation().z();
  m.transform.rotation = toQuat(T);
  return m;
}

geometry_msgs::PoseStamped toPoseStampedMsg(double t, const Pose& T, const std::string& frame) {
  geometry_msgs::PoseStamped m;
  m.header.stamp = ros::Time(t);
  m.header.frame_id = frame;
  m.pose.position.x = T.translation().x();
  m.pose.position.y = T.translation().y();
  m.pose.position.z = T.translation().z();
  m.pose.orientation = toQuat(T);
  return m;
}

sensor_msgs::PointCloud2 toCloudMsg(double t, const std::vector<Eigen::Vector3f>& points, const std::string& frame) {
  sensor_msgs::PointCloud2 m;
  m.header.stamp = ros::Time(t);
  m.header.frame_id = frame;
  m.height = 1;
  m.width = static_cast<std::uint32_t>(points.size());
  const char* names[] = {"x", "y", "z"};
  for (std::uint32_t i = 0; i < 3; ++i) {
    sensor_msgs::PointField f;
    f.name = names[i];
    f.offset = 4 * i;
    f.datatype = sensor_msgs::PointField::FLOAT32;
    f.count = 1;
    m.fields.push_back(f);
  }
  m.is_bigendian = false;
  m.point_step = 12;
  m.row_step = m.point_step * m.width;
  m.data.resize(static_cast<std::size_t>(m.row_step));
  for (std::size_t i = 0; i < points.size(); ++i) std::memcpy(m.data.data() + 12 * i, points[i].data(), 12);
  m.is_dense = true;
  return m;
}

std::uint8_t diagnosticLevel(HealthState s) {
  switch (s) {
    case HealthState::kOk: return diagnostic_msgs::DiagnosticStatus::OK;
    case HealthState::kWarn:
    case HealthState::kInitializing: return diagnostic_msgs::DiagnosticStatus::WARN;
    case HealthState::kError: return diagnostic_msgs::DiagnosticStatus::ERROR;
  }
  return diagnostic_msgs::DiagnosticStatus::ERROR;
}

void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key, const std::string& value) {
  diagnostic_msgs::KeyValue kv;
  kv.key = key;
  kv.value = value;
  s.values.push_back(kv);
}

void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key, double value) {
  char buf[64];
  std::snprintf(buf, sizeof(buf), "%.6g", value);
  addValue(s, key, std::string(buf));
}

void addValue(diagnostic_msgs::DiagnosticStatus& s, const std::string& key, std::size_t value) {
  addValue(s, key, std::to_string(value));
}

}  // namespace lion::node
