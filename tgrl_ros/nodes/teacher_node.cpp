// teacher_node: labels every privileged observation (see tgrl_ros/teacher_node.hpp).
#include <cstdio>
#include <iostream>

#include "tgrl_ros/teacher_node.hpp"

int main(int argc, char** argv) {
  ros::init(argc, argv, "teacher_node");
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // progress lines show up live under roslaunch
  try {
    tgrl_ros::TeacherNode node(ros::NodeHandle(), ros::NodeHandle("~"));
    ros::spin();
  } catch (const std::exception& e) {
    ROS_FATAL_NAMED("teacher", "%s", e.what());
    std::cerr << "teacher_node: " << e.what() << std::endl;  // rosconsole may drop it at exit
    return 1;
  }
  return 0;
}
