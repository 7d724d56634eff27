#include "tgrl_ros/ros_env.hpp"

#include "tgrl/Command.h"
#include "tgrl/Reset.h"
#include "tgrl_ros/convert.hpp"
#include "tgrl_ros/node_config.hpp"
#include "tgrl_ros/spin.hpp"

namespace tgrl_ros {

namespace {
constexpr const char* kLog = "learner";
std::string id_str(uint64_t id) { return std::to_string(id); }
}  // namespace

SimLink::SimLink(const std::string& ns, const tgrl::Env& spec_env, LinkOptions opt)
    : ns_(ns),
      opt_(opt),
      student_(spec_env.student_obs_spec()),
      action_(spec_env.action_spec()),
      nh_(ns),
      label_cap_(episode_queue_size(spec_env.max_steps())) {
  nh_.setCallbackQueue(&queue_);
  const auto hints = ros::TransportHints().tcpNoDelay();
  cmd_pub_ = nh_.advertise<tgrl::Command>("command", 100);
  transition_sub_ = nh_.subscribe("transition", 100, &SimLink::on_transition, this, hints);
  if (opt_.need_teacher)
    label_sub_ = nh_.subscribe("teacher/action", static_cast<uint32_t>(label_cap_), &SimLink::on_label, this, hints);
  reset_client_ = nh_.serviceClient<tgrl::Reset>("reset", true);
}

void SimLink::wait_connected() {
  const ros::WallTime end = ros::WallTime::now() + ros::WallDuration(opt_.connect_timeout);
  for (;;) {
    const bool srv = reset_client_.exists();
    const bool cmd = cmd_pub_.getNumSubscribers() > 0;
    const bool obs = transition_sub_.getNumPublishers() > 0;
    const bool lab = !opt_.need_teacher || label_sub_.getNumPublishers() > 0;
    if (srv && cmd && obs && lab) break;
    if (!ros::ok()) throw Shutdown("shutdown while waiting for " + ns_);
    if (ros::WallTime::now() > end)
      throw std::runtime_error(ns_ + ": sim/teacher nodes not connected after " + std::to_string(opt_.connect_timeout) +
                               " s (reset service " + (srv ? "ok" : "missing") + ", command subscriber " +
                               (cmd ? "ok" : "missing") + ", transition " + (obs ? "ok" : "missing") +
                               ", teacher/action " + (lab ? "ok" : "missing") + ")");
    queue_.callAvailable(ros::WallDuration(0.05));
  }
  if (!reset_client_.isValid()) reset_client_ = nh_.serviceClient<tgrl::Reset>("reset", true);
  ROS_INFO_NAMED(kLog, "connected to %s", nh_.getNamespace().c_str());
}

template <class Ready>
void SimLink::wait_for(Ready ready, double timeout, const std::string& what) {
  const ros::WallTime start = ros::WallTime::now();
  const ros::WallTime poll_end = start + ros::WallDuration(opt_.poll_wait);
  const ros::WallTime end = start + ros::WallDuration(timeout);
  for (;;) {
    if (ready()) return;
    if (!ros::ok()) throw Shutdown("shutdown while waiting for " + what);
    const ros::WallTime now = ros::WallTime::now();
    if (now > end) {
      active_ = false;
      throw tgrl::EpisodeAborted(nh_.getNamespace() + ": no " + what + " within " + std::to_string(timeout) + " s");
    }
    // Poll first (the awaited message normally comes within the step's time), then block.
    call_one_polling(queue_, now < poll_end ? (poll_end - now).toSec() : 0.0, 0.002);
  }
}

void SimLink::prune() {
  transitions_.erase(transitions_.begin(), transitions_.lower_bound(current_));
  // Labels: the whole current episode's, for a deferred episode_labels().
  labels_.erase(labels_.begin(), labels_.lower_bound(opt_.defer_labels ? episode_start_ : current_));
}

void SimLink::on_transition(const tgrl::EnvTransition::ConstPtr& m) {
  if (m->result.step_id < current_) return;  // an earlier step's (never asked for again)
  if (transitions_.size() < 1000) transitions_[m->result.step_id] = m;
}
void SimLink::on_label(const tgrl::ActionDistribution::ConstPtr& m) {
  if (m->step_id < (opt_.defer_labels ? episode_start_ : current_)) return;  // stale: never used
  if (labels_.size() < label_cap_) labels_[m->step_id] = m;
}

tgrl::Observation SimLink::reset(uint64_t seed) {
  queue_.callAvailable();  // take in whatever is pending first
  tgrl::Reset srv;
  srv.request.seed = seed;
  // The persistent connection is used as it is (waitForExistence asks the master and opens a probe
  // connection: ~3 ms per episode); only a dropped one (e.g. a restarted sim) is waited for anew.
  bool called = reset_client_.isValid() && reset_client_.call(srv);
  if (!called) {
    if (!ros::ok()) throw Shutdown("shutdown during reset of " + ns_);
    reset_client_ = nh_.serviceClient<tgrl::Reset>("reset", true);
    called = reset_client_.waitForExistence(ros::Duration(opt_.reset_timeout)) && reset_client_.call(srv);
  }
  if (!called) {
    if (!ros::ok()) throw Shutdown("shutdown during reset of " + ns_);
    reset_client_ = nh_.serviceClient<tgrl::Reset>("reset", true);
    throw tgrl::EpisodeAborted(nh_.getNamespace() + ": reset service call failed");
  }
  if (!srv.response.ok) throw tgrl::EpisodeAborted(nh_.getNamespace() + ": reset refused: " + srv.response.message);
  tgrl::Observation o;
  try {
    o.student = from_msg(srv.response.obs, student_);
  } catch (const tgrl::InvalidInput& e) {
    throw tgrl::EpisodeAborted(nh_.getNamespace() + ": bad reset observation: " + e.what());
  }
  current_ = srv.response.obs.step_id;
  episode_start_ = current_;
  active_ = true;
  prune();
  return o;
}

tgrl::StepResult SimLink::step(const tgrl::Vec& action) {
  if (!active_) throw tgrl::EpisodeAborted(nh_.getNamespace() + ": step without a running episode");
  const uint64_t id = current_;
  cmd_pub_.publish(to_command(action, id, make_header()));
  for (;;) {
    wait_for([&] { return transitions_.count(id) != 0; }, opt_.step_timeout, "transition for step id " + id_str(id));
    try {
      const tgrl::EnvTransition& t = *transitions_.at(id);
      if (t.observation.step_id != id + 1)
        throw tgrl::InvalidInput("transition's observation has step id " + id_str(t.observation.step_id) +
                                 ", expected " + id_str(id + 1));
      tgrl::StepResult r = from_msg(t.result);
      r.obs.student = from_msg(t.observation, student_);
      current_ = id + 1;
      if (r.terminated || r.truncated) active_ = false;
      ++steps_;
      prune();
      return r;
    } catch (const tgrl::InvalidInput& e) {
      ++rejected_;
      ROS_WARN_THROTTLE_NAMED(1.0, kLog, "%s: step %lu: malformed message dropped: %s", ns_.c_str(),
                              static_cast<unsigned long>(id), e.what());
      transitions_.erase(id);
    }
  }
}

tgrl::ActionDist SimLink::label() { return label_for(current_); }

tgrl::ActionDist SimLink::label_for(uint64_t id) {
  for (;;) {
    wait_for([&] { return labels_.count(id) != 0; }, opt_.step_timeout, "teacher/action for step id " + id_str(id));
    try {
      return from_msg(*labels_.at(id), action_);
    } catch (const tgrl::InvalidInput& e) {
      ++rejected_;
      ROS_WARN_THROTTLE_NAMED(1.0, kLog, "%s: label for step %lu dropped: %s", ns_.c_str(),
                              static_cast<unsigned long>(id), e.what());
      labels_.erase(id);
    }
  }
}

std::vector<tgrl::ActionDist> SimLink::episode_labels(size_t n) {
  const uint64_t first = episode_start_;
  if (current_ + 1 < first + n)
    throw tgrl::EpisodeAborted(ns_ + ": " + std::to_string(n) + " labels asked for an episode of " +
                               std::to_string(current_ + 1 - first) + " observations");
  std::vector<tgrl::ActionDist> out;
  out.reserve(n);
  for (uint64_t id = first; id < first + n; ++id) out.push_back(label_for(id));
  return out;
}

RosEnv::RosEnv(std::shared_ptr<SimLink> link, const tgrl::Env& spec_env)
    : link_(std::move(link)),
      name_(spec_env.name()),
      student_(spec_env.student_obs_spec()),
      teacher_(spec_env.teacher_obs_spec()),
      action_(spec_env.action_spec()),
      max_steps_(spec_env.max_steps()) {}

}  // namespace tgrl_ros
