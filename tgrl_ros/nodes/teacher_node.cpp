// teacher_node: labels every privileged observation (see tgrl_ros/teacher_node.hpp).
#include "tgrl_ros/teacher_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "teacher_node");
  try {
    tgrl_ros::TeacherNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("teacher", "%s", e.what());
    return 1;
  }
  return 0;
}
