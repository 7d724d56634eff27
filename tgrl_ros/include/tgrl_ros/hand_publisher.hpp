// HandPublisher: the Shadow Hand's robot-side topics for sim_node (env hand_pen), published with
// the stamp of each observation (after every reset and step):
//   joint_states            sensor_msgs/JointState: the 24 joints rh_WRJ2 .. rh_THJ1 (HandModel
//                           order), positions (rad) and velocities (rad/s)
//   tactile                 tgrl/TactileArray: the 92 touch sensors, raw values (N) and the
//                           sites' centres in `world`
//   privileged/pen_pose     geometry_msgs/PoseStamped of the pen body in `world`
//   privileged/goal_pose    geometry_msgs/PoseStamped of the goal (mocap) in `world`
//   tf                      world -> pen, world -> goal, world -> rh_forearm (the hand's mount in
//                           the MuJoCo world; robot_state_publisher adds the links below it)
// and sets the `robot_description` parameter (in the node's namespace) to the URDF the env read.
// Topics without subscribers are skipped (the lockstep training loop pays only for tf).
#pragma once
#include <string>

#include <ros/ros.h>
#include <tf2_ros/transform_broadcaster.h>

#include "tgrl_envs/hand_pen.hpp"

namespace tgrl_ros {

class HandPublisher {
 public:
  /// `world` is the frame id of poses and tf parents. Throws tgrl::ConfigError if the URDF
  /// cannot be read.
  HandPublisher(ros::NodeHandle nh, const tgrl::envs::HandPen& env, const std::string& world);
  void publish(const tgrl::envs::HandPen& env, const ros::Time& stamp);

 private:
  std::string world_;
  int forearm_body_ = -1;
  ros::Publisher joints_pub_, tactile_pub_, pen_pub_, goal_pub_;
  tf2_ros::TransformBroadcaster tf_;
};

}  // namespace tgrl_ros
