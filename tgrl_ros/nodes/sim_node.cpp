// sim_node: hosts a registered environment (see tgrl_ros/sim_node.hpp for topics and parameters).
#include "tgrl_core/config.hpp"
#include "tgrl_ros/sim_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  try {
    tgrl_ros::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("sim", "%s", e.what());
    return 1;
  }
  return 0;
}
