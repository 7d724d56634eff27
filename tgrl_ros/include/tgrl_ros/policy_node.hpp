// policy_node: runs a trained student, the way it would run on a robot.
//   subscribes observation (EnvObservation; the student's topics only, never privileged/*),
//              policy_snapshot (PolicySnapshot: loads each new version)
//   publishes  command (Command for the observation's step id)
// Private parameters: ~config / ~overrides (node_config.hpp; `env:` for the specs, `algo:` for the
// networks), ~policy (snapshot.tgrl or checkpoint.tgrl of a run; empty: wait for policy_snapshot),
// ~deterministic (default true: the policy's mode), ~seed (sampling RNG).
// The recurrent state is reset at the first observation of every episode; no command is sent for
// an observation that ends its episode. For the hand it will subscribe to joint_states + tactile.
#pragma once
#include <memory>
#include <random>
#include <string>

#include <ros/ros.h>

#include "tgrl/EnvObservation.h"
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
  uint64_t rejected_ = 0;
};

}  // namespace tgrl_ros
