// learner_node: trains through the sim/teacher nodes or in-process (see tgrl_ros/learner_node.hpp).
#include "tgrl_ros/learner_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "learner_node");
  try {
    tgrl_ros::LearnerNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    return node.run();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("learner", "%s", e.what());
    return 1;
  }
}
