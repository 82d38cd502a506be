// lion_node: LION as a ROS1 node (see lion_node.h and docs/modules/apps.md).
#include <ros/ros.h>

#include <exception>

#include "lion_node.h"
#include "node_settings.h"

int main(int argc, char** argv) {
  ros::init(argc, argv, "lion_node");
  ros::NodeHandle nh, pnh("~");
  std::unique_ptr<lion::node::LionNode> node;
  try {
    node = std::make_unique<lion::node::LionNode>(nh, pnh, lion::node::loadNodeSettings(pnh));
  } catch (const std::exception& e) {
    ROS_FATAL("lion_node: %s", e.what());
    return 1;
  }
  ros::spin();
  node.reset();
  return 0;
}
