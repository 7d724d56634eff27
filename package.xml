<?xml version="1.0"?>
<?xml-model href="http://download.ros.org/schema/package_format3.xsd" schematypens="http://www.w3.org/2001/XMLSchema"?>
<package format="3">
  <name>tgrl</name>
  <version>0.1.0</version>
  <description>
    Teacher Guided Reinforcement Learning (TGRL): guided discrete SAC with a Lagrange-adapted
    teacher coefficient, Tiger Door environment, command-line training tools and ROS nodes.
    tgrl_core/ and tgrl_envs/ are plain CMake libraries without ROS dependencies.
  </description>
  <maintainer email="tgrl@example.com">TGRL team</maintainer>
  <license>BSD-3-Clause</license>

  <buildtool_depend>catkin</buildtool_depend>

  <!-- ROS -->
  <depend>roscpp</depend>
  <depend>rosbag</depend>
  <depend>std_msgs</depend>
  <depend>sensor_msgs</depend>
  <depend>geometry_msgs</depend>
  <depend>visualization_msgs</depend>
  <depend>tf2_ros</depend>
  <exec_depend>roslaunch</exec_depend>
  <exec_depend>python3-rosbag</exec_depend>
  <build_depend>message_generation</build_depend>
  <exec_depend>message_runtime</exec_depend>
  <!-- replay.launch: robot_state_publisher, rviz, scripts/touch_markers.py (rospy) -->
  <exec_depend>robot_state_publisher</exec_depend>
  <exec_depend>rviz</exec_depend>
  <exec_depend>rospy</exec_depend>

  <!-- System libraries (rosdep keys) -->
  <depend>eigen</depend>
  <depend>yaml-cpp</depend>
  <depend>libpng-dev</depend>
  <depend>liburdfdom-dev</depend>
  <depend>liburdfdom-headers-dev</depend>
  <!-- No rosdep key is relied on for libmujoco-dev (MuJoCo 2.2.2, Debian; its CMake config
       needs libqhull-dev); scripts/install_deps.sh installs both. -->
  <!-- No rosdep key is relied on for libtorch-dev and libcli11-dev (Debian packages);
       scripts/install_deps.sh installs them. -->

  <!-- Tests and tooling -->
  <test_depend>rostest</test_depend>
  <test_depend>rospy</test_depend>
  <test_depend>gtest</test_depend>
  <!-- rviz_replay.test: Xvfb's framebuffer file, saved as PNG with PIL -->
  <test_depend>xvfb</test_depend>
  <test_depend>python3-pil</test_depend>
  <exec_depend>python3-matplotlib</exec_depend>
  <exec_depend>python3-numpy</exec_depend>
  <exec_depend>python3-yaml</exec_depend>

  <export>
  </export>
</package>
