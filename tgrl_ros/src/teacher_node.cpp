#include "tgrl_ros/teacher_node.hpp"

#include "tgrl_core/trainer.hpp"
#include "tgrl_envs/registry.hpp"
#include "tgrl_ros/convert.hpp"
#include "tgrl_ros/node_config.hpp"

namespace tgrl_ros {

namespace {
constexpr const char* kLog = "teacher";
}

TeacherNode::TeacherNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  NodeConfig cfg = load_node_config(pnh_, true, kLog);
  tgrl::ConfigReader top(cfg.root, cfg.source);
  env_ = tgrl::envs::make_env(top.child("env"));
  teacher_ = tgrl::envs::make_teacher(*env_, top.child("teacher"));
  spec_ = env_->teacher_obs_spec();
  const uint32_t queue = episode_queue_size(env_->max_steps());
  pub_ = nh_.advertise<tgrl::ActionDistribution>("teacher/action", queue);
  sub_ = nh_.subscribe("privileged/observation", queue, &TeacherNode::on_observation, this,
                       ros::TransportHints().tcpNoDelay());
  ROS_INFO_NAMED(kLog, "teacher for %s ready (privileged obs %ld values, queues %u)", env_->name().c_str(),
                 static_cast<long>(spec_.size()), queue);
}

void TeacherNode::on_observation(const tgrl::EnvObservation::ConstPtr& msg) {
  try {
    tgrl::Vec obs = from_msg(*msg, spec_);
    // A new episode (normally step 0; also when the first observations were missed).
    if (!have_episode_ || msg->episode != episode_ || msg->episode_seed != episode_seed_ || msg->step == 0) {
      teacher_->reset(tgrl::teacher_seed(msg->episode_seed));
      have_episode_ = true;
      episode_ = msg->episode;
      episode_seed_ = msg->episode_seed;
      if (msg->step != 0)
        ROS_WARN_THROTTLE_NAMED(5.0, kLog, "joined episode %u at step %u (missed its start)", msg->episode, msg->step);
    }
    tgrl::ActionDist d = teacher_->act(obs);
    std_msgs::Header h = msg->header;  // the label carries the observation's stamp
    pub_.publish(to_msg(d, msg->step_id, h));
    ++labels_;
  } catch (const tgrl::InvalidInput& e) {
    ++rejected_;
    ROS_WARN_THROTTLE_NAMED(1.0, kLog, "privileged observation for step id %lu rejected (%lu so far): %s",
                            static_cast<unsigned long>(msg->step_id), static_cast<unsigned long>(rejected_), e.what());
  } catch (const std::exception& e) {
    ++rejected_;
    ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "teacher failed on step id %lu: %s", static_cast<unsigned long>(msg->step_id),
                             e.what());
  }
}

}  // namespace tgrl_ros
