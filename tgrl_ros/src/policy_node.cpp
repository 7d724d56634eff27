#include "tgrl_ros/policy_node.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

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
  std::string inputs;
  pnh_.param<std::string>("inputs", inputs, "observation");
  pnh_.param("sync_tolerance", sync_tolerance_, 0.02);
  if (inputs == "sensors") {
    const auto* hand = dynamic_cast<const tgrl::envs::HandPen*>(env_.get());
    if (!hand || hand->config().privileged)
      throw tgrl::ConfigError("rosparam " + pnh_.resolveName("inputs") +
                              ": sensors needs env hand_pen with observe: student (env is " + env_->name() + ")");
    sensors_ = true;
    prev_action_.assign(static_cast<size_t>(env_->action_spec().n), 0.0f);
    joints_sub_ = nh_.subscribe<sensor_msgs::JointState>(
        "joint_states", 10, [this](const sensor_msgs::JointState::ConstPtr& m) { joints_ = m; });
    goal_sub_ = nh_.subscribe<geometry_msgs::PoseStamped>(
        "goal", 10, [this](const geometry_msgs::PoseStamped::ConstPtr& m) { goal_ = m; });
    tactile_sub_ = nh_.subscribe("tactile", 10, &PolicyNode::on_tactile, this, ros::TransportHints().tcpNoDelay());
    student_obs_pub_ = pnh_.advertise<tgrl::EnvObservation>("student_observation", 10);
  } else if (inputs == "observation") {
    obs_sub_ = nh_.subscribe("observation", 100, &PolicyNode::on_observation, this, ros::TransportHints().tcpNoDelay());
  } else {
    throw tgrl::ConfigError("rosparam " + pnh_.resolveName("inputs") + ": '" + inputs +
                            "' (expected observation or sensors)");
  }
  snap_sub_ = nh_.subscribe("policy_snapshot", 10, &PolicyNode::on_snapshot, this);
  ROS_INFO_NAMED(kLog, "%s policy for %s, %s actions; %s", algo_->name().c_str(), env_->name().c_str(),
                 deterministic_ ? "deterministic" : "sampled",
                 path.empty() ? "waiting for policy_snapshot" : ("loaded " + path).c_str());
}

void PolicyNode::load(const std::string& path) {
  const auto sections = tgrl::read_checkpoint(path);  // throws naming the file
  const std::string* state = tgrl::find_section(sections, "algorithm");
  if (!state) throw std::runtime_error(path + ": no 'algorithm' section (expected a snapshot.tgrl or checkpoint.tgrl)");
  algo_->load_state(*state);
  actor_ = algo_->make_actor(tgrl::PolicyId::Main);
  have_episode_ = acted_ = false;
  loaded_path_ = path;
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

void PolicyNode::on_tactile(const tgrl::TactileArray::ConstPtr& msg) {
  try {
    if (!joints_ || !goal_) {
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "waiting for joint_states and goal");
      return;
    }
    if (std::abs((msg->header.stamp - joints_->header.stamp).toSec()) > sync_tolerance_)
      throw tgrl::InvalidInput("tactile stamp " + std::to_string(msg->header.stamp.toSec()) + " is more than " +
                               std::to_string(sync_tolerance_) + " s from joint_states " +
                               std::to_string(joints_->header.stamp.toSec()));
    const auto& hand = static_cast<const tgrl::envs::HandPen&>(*env_);
    const geometry_msgs::Pose& g = goal_->pose;
    const bool new_goal = !have_episode_ || g.orientation.w != episode_goal_.orientation.w ||
                          g.orientation.x != episode_goal_.orientation.x || g.orientation.y != episode_goal_.orientation.y ||
                          g.orientation.z != episode_goal_.orientation.z;
    std::vector<std::string> names;
    for (const auto& j : hand.hand().joints()) names.push_back(j.name);
    if (new_goal) std::fill(prev_action_.begin(), prev_action_.end(), 0.0f);
    tgrl::Vec obs = hand_student_obs(*msg, *joints_, g, prev_action_, hand.config(), names, hand.hand().touch_names().size());
    if (new_goal) {
      if (actor_) actor_->reset();
      have_episode_ = true;
      episode_goal_ = g;
      ++episode_;
    }
    StepIndex idx{0, episode_, 0, sensor_steps_++, false};
    student_obs_pub_.publish(to_msg(obs, spec_, idx, msg->header));
    if (!actor_) {
      ROS_WARN_THROTTLE_NAMED(5.0, kLog, "no policy loaded yet (set ~policy or publish policy_snapshot)");
      return;
    }
    prev_action_ = actor_->act(obs, deterministic_, rng_);
    cmd_pub_.publish(to_command(prev_action_, std::numeric_limits<uint64_t>::max(), make_header(msg->header.frame_id)));
  } catch (const tgrl::InvalidInput& e) {
    ++rejected_;
    ROS_WARN_THROTTLE_NAMED(1.0, kLog, "sensor input rejected (%lu so far): %s", static_cast<unsigned long>(rejected_), e.what());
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
