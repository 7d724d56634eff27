#include "tgrl_ros/sim_node.hpp"

#include "tgrl_envs/registry.hpp"
#include "tgrl_ros/node_config.hpp"
#include "tgrl_ros/spin.hpp"

namespace tgrl_ros {

namespace {
constexpr const char* kLog = "sim";
}

SimNode::SimNode(ros::NodeHandle nh, ros::NodeHandle pnh) : nh_(nh), pnh_(pnh) {
  NodeConfig cfg = load_node_config(pnh_, true, kLog);
  tgrl::ConfigReader top(cfg.root, cfg.source);
  env_ = tgrl::envs::make_env(top.child("env"));
  student_spec_ = env_->student_obs_spec();
  teacher_spec_ = env_->teacher_obs_spec();
  action_spec_ = env_->action_spec();

  std::string mode;
  pnh_.param<std::string>("mode", mode, "lockstep");
  if (mode == "lockstep") mode_ = Mode::Lockstep;
  else if (mode == "realtime") mode_ = Mode::Realtime;
  else throw tgrl::ConfigError("rosparam " + pnh_.resolveName("mode") + ": '" + mode + "' (expected lockstep or realtime)");
  double rate = 25.0;
  pnh_.param("rate", rate, 25.0);
  if (!(rate > 0.0 && rate <= 10000.0))
    throw tgrl::ConfigError("rosparam " + pnh_.resolveName("rate") + ": " + std::to_string(rate) + " outside (0, 10000]");
  pnh_.param<std::string>("frame_id", frame_id_, "world");
  poll_wait_ = get_poll_wait(pnh_, 0.0);
  // In lockstep with a teacher in the run config, the first reset waits (up to ~wait_for_teacher
  // s, default 10) until the teacher node has subscribed to privileged/observation, so it cannot
  // miss the first episode's observations (the learner only sees the teacher's publisher).
  const YAML::Node t = cfg.root["teacher"];
  const bool has_teacher = !(t && t["name"] && t["name"].IsScalar() && t["name"].as<std::string>() == "none");
  pnh_.param("wait_for_teacher", wait_teacher_s_, 10.0);
  if (mode_ != Mode::Lockstep || !has_teacher) wait_teacher_s_ = 0;
  int seed = 0;
  pnh_.param("seed", seed, 0);
  auto_seed_ = static_cast<uint64_t>(seed < 0 ? 0 : seed);

  obs_pub_ = nh_.advertise<tgrl::EnvObservation>("observation", 100);
  priv_pub_ = nh_.advertise<tgrl::EnvObservation>("privileged/observation", episode_queue_size(env_->max_steps()));
  result_pub_ = nh_.advertise<tgrl::EnvStepResult>("step_result", 100);
  transition_pub_ = nh_.advertise<tgrl::EnvTransition>("transition", 100);
  cmd_sub_ = nh_.subscribe("command", 100, &SimNode::on_command, this, ros::TransportHints().tcpNoDelay());
  reset_srv_ = nh_.advertiseService("reset", &SimNode::on_reset, this);
  if (const auto* hand = dynamic_cast<const tgrl::envs::HandPen*>(env_.get()))
    hand_ = std::make_unique<HandPublisher>(nh_, *hand, frame_id_);
  if (mode_ == Mode::Realtime) timer_ = nh_.createTimer(ros::Duration(1.0 / rate), &SimNode::on_timer, this);
  ROS_INFO_NAMED(kLog, "env %s: student obs %ld values, teacher obs %ld, %s actions (%ld), mode %s%s",
                 env_->name().c_str(), static_cast<long>(student_spec_.size()), static_cast<long>(teacher_spec_.size()),
                 action_spec_.discrete() ? "discrete" : "box", static_cast<long>(action_spec_.n), mode.c_str(),
                 mode_ == Mode::Realtime ? (" at " + std::to_string(rate) + " Hz").c_str() : "");
}

void SimNode::publish_extras(const tgrl::Env& env, const ros::Time& stamp) {
  if (hand_) hand_->publish(static_cast<const tgrl::envs::HandPen&>(env), stamp);
}

void SimNode::publish_observation(const tgrl::Observation& o, const std_msgs::Header& h,
                                  const tgrl::EnvStepResult* result) {
  if (&o != &last_obs_) last_obs_ = o;
  // What the learner waits for first (a step's result with the observation after it, as one
  // transition), then the separate student topics, the teacher's privileged observation and the
  // visualisation topics, off its critical path. ros::Publisher serializes only for subscribers.
  if (!result) {
    obs_pub_.publish(to_msg(o.student, student_spec_, cur_, h));
  } else {
    tgrl::EnvTransition t;
    t.result = *result;
    t.observation = to_msg(o.student, student_spec_, cur_, h);
    transition_pub_.publish(t);
    obs_pub_.publish(t.observation);
    result_pub_.publish(t.result);
  }
  priv_pub_.publish(to_msg(o.teacher, teacher_spec_, cur_, h));
  publish_extras(*env_, h.stamp);
}

tgrl::EnvObservation SimNode::start_episode(uint64_t seed) {
  tgrl::Observation o = env_->reset(seed);
  if (started_) ++episodes_;
  started_ = true;
  cur_ = StepIndex{seed, episodes_, 0, next_step_id_++, false};
  episode_first_id_ = cur_.step_id;
  active_ = true;
  latest_.reset();
  const auto h = make_header(frame_id_);
  publish_observation(o, h);
  ROS_DEBUG_NAMED(kLog, "episode %u (seed %lu) starts at step id %lu", cur_.episode,
                  static_cast<unsigned long>(seed), static_cast<unsigned long>(cur_.step_id));
  return to_msg(o.student, student_spec_, cur_, h);
}

bool SimNode::on_reset(tgrl::Reset::Request& req, tgrl::Reset::Response& res) {
  if (wait_teacher_s_ > 0) {
    if (!wait_for_subscribers(priv_pub_, 1, wait_teacher_s_))
      ROS_WARN_NAMED(kLog, "no teacher subscribed to %s after %.1f s; starting anyway",
                     priv_pub_.getTopic().c_str(), wait_teacher_s_);
    wait_teacher_s_ = 0;  // once
  }
  try {
    res.obs = start_episode(req.seed);
    res.ok = true;
  } catch (const std::exception& e) {
    res.ok = false;
    res.message = e.what();
    ROS_WARN_NAMED(kLog, "reset(seed %lu) failed: %s", static_cast<unsigned long>(req.seed), e.what());
  }
  return true;
}

void SimNode::do_step(const tgrl::Vec& action) {
  const StepIndex acted = cur_;
  tgrl::StepResult r = env_->step(action);  // InvalidInput leaves the state unchanged
  ++steps_;
  const bool done = r.terminated || r.truncated;
  cur_ = StepIndex{acted.episode_seed, acted.episode, acted.step + 1, next_step_id_++, done};
  if (done) active_ = false;
  const auto h = make_header(frame_id_);
  const tgrl::EnvStepResult result = to_msg(r, acted, h);
  publish_observation(r.obs, h, &result);
}

void SimNode::on_command(const tgrl::Command::ConstPtr& msg) {
  try {
    if (mode_ == Mode::Lockstep) {
      if (!active_)
        throw tgrl::InvalidInput("no running episode (call reset); command for step id " + std::to_string(msg->step_id));
      if (msg->step_id != cur_.step_id)
        throw tgrl::InvalidInput("command for step id " + std::to_string(msg->step_id) + ", current step id is " +
                                 std::to_string(cur_.step_id));
      do_step(from_msg(*msg, action_spec_));
    } else {
      tgrl::Vec a = from_msg(*msg, action_spec_);
      if (msg->step_id < episode_first_id_) {
        ROS_DEBUG_NAMED(kLog, "command for step id %lu of an earlier episode ignored", static_cast<unsigned long>(msg->step_id));
        return;
      }
      latest_ = std::move(a);
    }
  } catch (const tgrl::InvalidInput& e) {
    ++rejected_;
    ROS_WARN_THROTTLE_NAMED(1.0, kLog, "command rejected (%lu so far): %s", static_cast<unsigned long>(rejected_), e.what());
  } catch (const std::exception& e) {
    ++rejected_;
    ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "step failed: %s", e.what());
  }
}

void SimNode::on_timer(const ros::TimerEvent&) {
  try {
    if (!active_) {
      start_episode(auto_seed_++);
      return;
    }
    if (!latest_) {
      // Holding: publish the current observation again (sensors keep publishing), so a policy
      // that started late or missed it still gets to act.
      ROS_DEBUG_THROTTLE_NAMED(5.0, kLog, "holding: no command yet for episode %u", cur_.episode);
      publish_observation(last_obs_, make_header(frame_id_));
      return;
    }
    do_step(*latest_);
  } catch (const std::exception& e) {
    ROS_ERROR_THROTTLE_NAMED(1.0, kLog, "realtime step failed: %s", e.what());
  }
}

}  // namespace tgrl_ros
