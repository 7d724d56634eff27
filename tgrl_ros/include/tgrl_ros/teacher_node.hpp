// teacher_node: the teacher of a sim namespace.
//   subscribes privileged/observation (EnvObservation)
//   publishes  teacher/action (ActionDistribution for the observation's step id)
// Private parameters: ~config / ~overrides (node_config.hpp; reads `env:` for the specs and
// `teacher:`). At the first observation of every episode it calls Teacher::reset with
// tgrl::teacher_seed(episode_seed), the derivation tgrl::run_episode uses, so labels over ROS equal
// in-process labels. Malformed observations are refused with a throttled warning.
#pragma once
#include <memory>

#include <ros/ros.h>

#include "tgrl/EnvObservation.h"
#include "tgrl_core/env.hpp"
#include "tgrl_core/teacher.hpp"

namespace tgrl_ros {

class TeacherNode {
 public:
  TeacherNode(ros::NodeHandle nh, ros::NodeHandle pnh);

 private:
  void on_observation(const tgrl::EnvObservation::ConstPtr& msg);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<tgrl::Env> env_;  // built for its specs only
  std::unique_ptr<tgrl::Teacher> teacher_;
  tgrl::ObsSpec spec_;
  ros::Subscriber sub_;
  ros::Publisher pub_;
  bool have_episode_ = false;
  uint32_t episode_ = 0;
  uint64_t episode_seed_ = 0, labels_ = 0, rejected_ = 0;
};

}  // namespace tgrl_ros
