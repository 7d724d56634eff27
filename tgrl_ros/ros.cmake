# catkin part 1: dependencies, messages, services and catkin_package() (must precede targets).
# Order required by catkin: find_package -> add_message_files -> add_service_files ->
# generate_messages -> catkin_package.
find_package(catkin REQUIRED COMPONENTS
  roscpp
  rosbag
  std_msgs
  sensor_msgs
  geometry_msgs
  visualization_msgs
  tf2_ros
  message_generation
)

add_message_files(DIRECTORY msg FILES
  ActionDistribution.msg
  Command.msg
  EnvObservation.msg
  PolicySnapshot.msg
  EnvStepResult.msg
  EnvTransition.msg
  TactileArray.msg
  TrainingStats.msg
)
add_service_files(DIRECTORY srv FILES
  Reset.srv
)
generate_messages(DEPENDENCIES std_msgs sensor_msgs geometry_msgs visualization_msgs)

catkin_package(
  INCLUDE_DIRS tgrl_core/include tgrl_envs/include
  CATKIN_DEPENDS roscpp rosbag std_msgs sensor_msgs geometry_msgs visualization_msgs tf2_ros
                 message_runtime
)
