#include "tgrl_ros/policy_node.hpp"

#include "tgrl_core/checkpoint.hpp"
#include "tgrl_envs/registry.hpp"
#include "tgrl_ros/convert.hpp"
#include "tgrl_ros/node_config.hpp"

namespace tgrl_ros {

namespace {
constexpr const char* kLog = "policy";
}

PolicyNode::PolicyNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  NodeConfig cfg = load_node_config(pnh_, false, kLog);
  tgrl::ConfigReader top(cfg.root, cfg.source);
  env_ = tgrl::envs::make_env(top.child("env"));
  spec_ = env_->student_obs_spec();
  tgrl::set_compute_threads(1);
  tgrl::AlgorithmContext ctx{spec_, env_->action_spec(), 0};
  algo_ = tgrl::make_algorithm(ctx, top.child("algo"));
  pnh_.param("deterministic", deterministic_, true);
  int seed = 0;
  pnh_.param("seed", seed, 0);
  rng_.seed(static_cast<uint64_t>(seed));
  std::string path;
  pnh_.param<std::string>("policy", path, "");
  if (!path.empty()) load(path);
  cmd_pub_ = nh_.advertise<tgrl::Command>("command", 100);
  obs_sub_ = nh_.subscribe("observation", 100, &PolicyNode::on_observation, this, ros::TransportHints().tcpNoDelay());
  snap_sub_ = nh_.subscribe("policy_snapshot", 10, &PolicyNode::on_snapshot, this);
  ROS_INFO_NAMED(kLog, "%s policy for %s, %s actions; %s", algo_->name().c_str(), env_->name().c_str(),
                 deterministic_ ? "deterministic" : "sampled",
                 path.empty() ? "waiting for policy_snapshot" : ("loaded " + path).c_str());
}

void PolicyNode::load(const std::string& path) {
  const auto sections = tgrl::read_checkpoint(path);  // throws naming the file
  for (const auto& kv : sections) {
    if (kv.first != "algorithm") continue;
    algo_->load_state(kv.second);
    actor_ = algo_->make_actor(tgrl::PolicyId::Main);
    have_episode_ = acted_ = false;
    loaded_path_ = path;
    return;
  }
  throw std::runtime_error(path + ": no 'algorithm' section (expected a snapshot.tgrl or checkpoint.tgrl)");
}

void PolicyNode::on_snapshot(const tgrl::PolicySnapshot::ConstPtr& msg) {
  if (msg->version == loaded_version_ && msg->path == loaded_path_) return;
  try {
    load(msg->path);
    loaded_version_ = msg->version;
    ROS_INFO_NAMED(kLog, "loaded snapshot %u (%lu env steps): %s", msg->version,
                   static_cast<unsigned long>(msg->env_steps), msg->path.c_str());
  } catch (const std::exception& e) {
    ROS_ERROR_NAMED(kLog, "snapshot %u not loaded: %s", msg->version, e.what());
  }
}

void PolicyNode::on_observation(const tgrl::EnvObservation::ConstPtr& msg) {
  if (!actor_) {
    ROS_WARN_THROTTLE_NAMED(5.0, kLog, "no policy loaded yet (set ~policy or publish policy_snapshot)");
    return;
  }
  try {
    tgrl::Vec obs = from_msg(*msg, spec_);
    if (!have_episode_ || msg->episode != episode_ || msg->episode_seed != episode_seed_ || msg->step == 0) {
      actor_->reset();
      have_episode_ = true;
      episode_ = msg->episode;
      episode_seed_ = msg->episode_seed;
    }
    if (msg->done) return;  // the episode ended with this observation
    if (acted_ && msg->step_id == last_step_id_) {
      // The same observation again (a real-time sim re-publishes while it waits): same answer,
      // without advancing the recurrent state.
      cmd_pub_.publish(to_command(last_action_, msg->step_id, make_header(msg->header.frame_id)));
      return;
    }
    last_action_ = actor_->act(obs, deterministic_, rng_);
    last_step_id_ = msg->step_id;
    acted_ = true;
    cmd_pub_.publish(to_command(last_action_, msg->step_id, make_header(msg->header.frame_id)));
  } catch (const tgrl::InvalidInput& e) {
    ++rejected_;
    ROS_WARN_THROTTLE_NAMED(1.0, kLog, "observation %lu rejected (%lu so far): %s",
                            static_cast<unsigned long>(msg->step_id), static_cast<unsigned long>(rejected_), e.what());
  }
}

}  // namespace tgrl_ros
