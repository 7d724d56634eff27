# catkin part 1: messages and catkin_package(). Nodes come with the ROS issue.
catkin_package(
  INCLUDE_DIRS tgrl_core/include tgrl_envs/include
  CATKIN_DEPENDS roscpp std_msgs
)
