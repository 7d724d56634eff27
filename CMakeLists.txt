cmake_minimum_required(VERSION 3.16)
project(tgrl CXX)

# One catkin package. tgrl_core/ and tgrl_envs/ are plain CMake libraries with no ROS
# dependency; with -DTGRL_WITH_ROS=OFF (or when catkin is missing) only they, their tests and the
# command-line tools are built.
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
option(TGRL_WITH_ROS "Build the ROS nodes, messages and rostests (needs catkin)" ON)
option(TGRL_BUILD_TESTS "Build the gtest suites" ON)

find_package(Eigen3 REQUIRED)
find_package(yaml-cpp REQUIRED)
find_package(Torch REQUIRED)
find_package(CLI11 REQUIRED)
find_package(PNG REQUIRED)
find_package(mujoco REQUIRED)   # libmujoco-dev (its config needs libqhull-dev)
find_package(urdfdom REQUIRED)  # liburdfdom-dev

if(TGRL_WITH_ROS)
  find_package(catkin QUIET COMPONENTS roscpp message_generation std_msgs)
  if(NOT catkin_FOUND)
    message(WARNING "catkin not found: building without ROS")
    set(TGRL_WITH_ROS OFF)
  endif()
endif()

if(TGRL_WITH_ROS)
  include(tgrl_ros/ros.cmake)  # messages, catkin_package() (must precede targets)
endif()

add_subdirectory(tgrl_core)
add_subdirectory(tgrl_envs)
add_subdirectory(tools)

if(TGRL_WITH_ROS)
  include(tgrl_ros/ros_targets.cmake)
endif()

if(TGRL_BUILD_TESTS)
  enable_testing()
  add_subdirectory(test)
endif()
