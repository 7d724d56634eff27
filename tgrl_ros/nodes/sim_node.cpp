// sim_node: hosts a registered environment (see tgrl_ros/sim_node.hpp for topics and parameters).
#include <cstdio>
#include <iostream>

#include "tgrl_ros/sim_node.hpp"
#include "tgrl_ros/spin.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "sim_node");
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines show up live under roslaunch
  try {
    tgrl_ros::SimNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    tgrl_ros::spin_polling(*ros::getGlobalCallbackQueue(), node.poll_wait());
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("sim", "%s", e.what());
    std::cerr << "sim_node: " << e.what() << std::endl;  // rosconsole may drop it at exit
    return 1;
  }
  return 0;
}
