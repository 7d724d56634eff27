// policy_node: runs a trained student on the student topics (see tgrl_ros/policy_node.hpp).
#include <cstdio>
#include <iostream>

#include "tgrl_ros/policy_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "policy_node");
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines show up live under roslaunch
  try {
    tgrl_ros::PolicyNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("policy", "%s", e.what());
    std::cerr << "policy_node: " << e.what() << std::endl;  // rosconsole may drop it at exit
    return 1;
  }
  return 0;
}
