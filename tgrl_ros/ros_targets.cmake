# catkin part 2: the ROS nodes (tgrl_ros/ is the only place that includes ROS headers), their
# install rules and the rostests.
set(TGRL_ROS_DIR ${PROJECT_SOURCE_DIR}/tgrl_ros)

# Converter, node configuration, sim and teacher nodes (no torch).
add_library(tgrl_ros_base STATIC
  ${TGRL_ROS_DIR}/src/convert.cpp
  ${TGRL_ROS_DIR}/src/node_config.cpp
  ${TGRL_ROS_DIR}/src/sim_node.cpp
  ${TGRL_ROS_DIR}/src/spin.cpp
  ${TGRL_ROS_DIR}/src/hand_publisher.cpp
  ${TGRL_ROS_DIR}/src/teacher_node.cpp
)
target_include_directories(tgrl_ros_base PUBLIC ${TGRL_ROS_DIR}/include ${catkin_INCLUDE_DIRS})
target_link_libraries(tgrl_ros_base PUBLIC tgrl_envs ${catkin_LIBRARIES})
target_compile_options(tgrl_ros_base PRIVATE -Wall -Wextra)
add_dependencies(tgrl_ros_base ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

# Learner (same Trainer and run assembly as tgrl_train) and student policy.
add_library(tgrl_ros STATIC
  ${TGRL_ROS_DIR}/src/ros_env.cpp
  ${TGRL_ROS_DIR}/src/learner_node.cpp
  ${TGRL_ROS_DIR}/src/policy_node.cpp
)
target_link_libraries(tgrl_ros PUBLIC tgrl_ros_base tgrl_run)
target_compile_options(tgrl_ros PRIVATE -Wall -Wextra)
add_dependencies(tgrl_ros ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})

set(TGRL_NODES sim_node teacher_node learner_node policy_node)
foreach(node ${TGRL_NODES})
  add_executable(${node} ${TGRL_ROS_DIR}/nodes/${node}.cpp)
  add_dependencies(${node} ${${PROJECT_NAME}_EXPORTED_TARGETS} ${catkin_EXPORTED_TARGETS})
endforeach()
target_link_libraries(sim_node tgrl_ros_base)
target_link_libraries(teacher_node tgrl_ros_base)
target_link_libraries(learner_node tgrl_ros)
target_link_libraries(policy_node tgrl_ros)

install(TARGETS ${TGRL_NODES} RUNTIME DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})
install(DIRECTORY launch config rviz urdf DESTINATION ${CATKIN_PACKAGE_SHARE_DESTINATION})
catkin_install_python(PROGRAMS scripts/eval_bag.py scripts/touch_markers.py DESTINATION ${CATKIN_PACKAGE_BIN_DESTINATION})

if(CATKIN_ENABLE_TESTING AND TGRL_BUILD_TESTS)
  find_package(rostest REQUIRED)
  # Each starts its own roscore and nodes; all run under `ctest` in .ws/build.
  add_rostest(test/rostest/sim_teacher_contract.test DEPENDENCIES sim_node teacher_node)
  add_rostest(test/rostest/train_smoke.test DEPENDENCIES sim_node teacher_node learner_node policy_node)
  add_rostest(test/rostest/bag_eval.test DEPENDENCIES sim_node teacher_node)
  # Xvfb + rviz + robot_state_publisher; the screenshot goes to /tmp/tgrl_rviz_replay.png.
  add_rostest(test/rostest/rviz_replay.test DEPENDENCIES sim_node)
  add_rostest(test/rostest/hand_policy_sensors.test DEPENDENCIES sim_node policy_node)
endif()
