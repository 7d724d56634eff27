// policy_node: runs a trained student on the student topics (see tgrl_ros/policy_node.hpp).
#include "tgrl_ros/policy_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "policy_node");
  try {
    tgrl_ros::PolicyNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("policy", "%s", e.what());
    return 1;
  }
  return 0;
}
