// policy_node: runs a trained student, the way it would run on a robot.
//   subscribes observation (EnvObservation; the student's topics only, never privileged/*),
//              policy_snapshot (PolicySnapshot: loads each new version)
//   publishes  command (Command for the observation's step id)
// Private parameters: ~config / ~overrides (node_config.hpp; `env:` for the specs, `algo:` for the
// networks), ~policy (snapshot.tgrl or checkpoint.tgrl of a run; empty: wait for policy_snapshot),
// ~deterministic (default true: the policy's mode), ~seed (sampling RNG).
// The recurrent state is reset at the first observation of every episode; no command is sent for
// an observation that ends its episode.
// ~inputs: observation (default) | sensors (hand_pen only: the robot's topics, no sim step ids)
//   sensors: subscribes joint_states (sensor_msgs/JointState), tactile (tgrl/TactileArray) and
//   goal (geometry_msgs/PoseStamped; deploy.launch remaps it to privileged/goal_pose) and
//   assembles the student observation in HandPen's layout (hand_student_obs in convert.hpp): touch
//   per env.touch, joints, velocities, its own previous action, the goal. It acts on each tactile
//   message whose stamp is within ~sync_tolerance (0.02 s) of the latest joint_states. A new goal
//   starts a new episode (recurrent state and previous action reset). Commands carry step id
//   2^64-1 (a real-time sim takes them as the latest command; lockstep needs ~inputs observation).
//   Each assembled observation is also published on ~student_observation (EnvObservation), also
//   without a loaded policy (the rostest compares it with the sim's own observation).
#pragma once
#include <memory>
#include <random>
#include <string>

#include <ros/ros.h>

#include <geometry_msgs/PoseStamped.h>
#include <sensor_msgs/JointState.h>

#include "tgrl/EnvObservation.h"
#include "tgrl/TactileArray.h"
#include "tgrl/PolicySnapshot.h"
#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/env.hpp"

namespace tgrl_ros {

class PolicyNode {
 public:
  PolicyNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Loads the algorithm state from a snapshot/checkpoint file; throws std::runtime_error.
  void load(const std::string& path);

 private:
  void on_observation(const tgrl::EnvObservation::ConstPtr& msg);
  void on_snapshot(const tgrl::PolicySnapshot::ConstPtr& msg);
  void on_tactile(const tgrl::TactileArray::ConstPtr& msg);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<tgrl::Env> env_;  // for its specs
  tgrl::ObsSpec spec_;
  std::unique_ptr<tgrl::Algorithm> algo_;
  std::unique_ptr<tgrl::Actor> actor_;
  std::string loaded_path_;
  uint32_t loaded_version_ = 0;
  bool deterministic_ = true;
  std::mt19937_64 rng_;
  bool have_episode_ = false;
  uint32_t episode_ = 0;
  uint64_t episode_seed_ = 0;
  bool acted_ = false;
  uint64_t last_step_id_ = 0;
  tgrl::Vec last_action_;
  ros::Subscriber obs_sub_, snap_sub_;
  ros::Publisher cmd_pub_;
  // ~inputs sensors (hand_pen)
  bool sensors_ = false;
  double sync_tolerance_ = 0.02;
  sensor_msgs::JointState::ConstPtr joints_;
  geometry_msgs::PoseStamped::ConstPtr goal_;
  geometry_msgs::Pose episode_goal_;
  tgrl::Vec prev_action_;
  uint64_t sensor_steps_ = 0;
  ros::Subscriber joints_sub_, tactile_sub_, goal_sub_;
  ros::Publisher student_obs_pub_;
  uint64_t rejected_ = 0;
};

}  // namespace tgrl_ros
