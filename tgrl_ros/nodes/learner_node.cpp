// learner_node: trains through the sim/teacher nodes or in-process (see tgrl_ros/learner_node.hpp).
#include <cstdio>
#include <iostream>

#include "tgrl_ros/learner_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "learner_node");
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines show up live under roslaunch
  try {
    tgrl_ros::LearnerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("learner", "%s", e.what());
    std::cerr << "learner_node: " << e.what() << std::endl;  // rosconsole may drop it at exit
    return 1;
  }
}
