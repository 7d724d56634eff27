#include "tgrl_ros/convert.hpp"

#include <algorithm>
#include <cmath>

#include <ros/time.h>

namespace tgrl_ros {

namespace {
[[noreturn]] void bad(const std::string& what) { throw tgrl::InvalidInput(what); }
}  // namespace

std_msgs::Header make_header(const std::string& frame_id) {
  std_msgs::Header h;
  h.stamp = ros::Time::now();
  h.frame_id = frame_id;
  return h;
}

sensor_msgs::JointState to_joint_state(const std::vector<std::string>& names, const double* pos,
                                       const double* vel, const std_msgs::Header& header) {
  sensor_msgs::JointState m;
  m.header = header;
  m.name = names;
  m.position.assign(pos, pos + names.size());
  if (vel) m.velocity.assign(vel, vel + names.size());
  return m;
}

tgrl::TactileArray to_tactile(const std::vector<std::string>& names, const double* values, const double* xyz,
                              const std_msgs::Header& header) {
  tgrl::TactileArray m;
  m.header = header;
  m.names = names;
  m.values.resize(names.size());
  for (size_t i = 0; i < names.size(); ++i) m.values[i] = static_cast<float>(values[i]);
  if (xyz) {
    m.positions.resize(names.size());
    for (size_t i = 0; i < names.size(); ++i) {
      m.positions[i].x = xyz[3 * i];
      m.positions[i].y = xyz[3 * i + 1];
      m.positions[i].z = xyz[3 * i + 2];
    }
  }
  return m;
}

geometry_msgs::Pose to_pose(const double* xyz, const double* q) {
  geometry_msgs::Pose p;
  p.position.x = xyz[0];
  p.position.y = xyz[1];
  p.position.z = xyz[2];
  const double n = std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]);
  const double s = n > 0 ? 1.0 / n : 0.0;
  p.orientation.w = n > 0 ? q[0] * s : 1.0;
  p.orientation.x = q[1] * s;
  p.orientation.y = q[2] * s;
  p.orientation.z = q[3] * s;
  return p;
}

geometry_msgs::TransformStamped to_transform(const geometry_msgs::Pose& pose, const std_msgs::Header& header,
                                             const std::string& child_frame) {
  geometry_msgs::TransformStamped t;
  t.header = header;
  t.child_frame_id = child_frame;
  t.transform.translation.x = pose.position.x;
  t.transform.translation.y = pose.position.y;
  t.transform.translation.z = pose.position.z;
  t.transform.rotation = pose.orientation;
  return t;
}

tgrl::Vec hand_student_obs(const tgrl::TactileArray& tactile, const sensor_msgs::JointState& joints,
                           const geometry_msgs::Pose& goal, const tgrl::Vec& prev_action,
                           const tgrl::envs::HandPenConfig& cfg, const std::vector<std::string>& joint_names,
                           size_t n_touch) {
  constexpr double kVelClip = 10.0;  // HandPen's clip of joint velocities
  if (tactile.values.size() != n_touch)
    bad("tactile: " + std::to_string(tactile.values.size()) + " values, expected " + std::to_string(n_touch));
  check_finite(tactile.values.data(), tactile.values.size(), "tactile.values");
  if (joints.position.size() != joints.name.size() || (cfg.velocities && joints.velocity.size() != joints.name.size()))
    bad("joint_states: " + std::to_string(joints.name.size()) + " names, " + std::to_string(joints.position.size()) +
        " positions, " + std::to_string(joints.velocity.size()) + " velocities");
  std::vector<size_t> idx(joint_names.size());
  for (size_t j = 0; j < joint_names.size(); ++j) {
    size_t k = 0;
    while (k < joints.name.size() && joints.name[k] != joint_names[j]) ++k;
    if (k == joints.name.size()) bad("joint_states: no joint " + joint_names[j]);
    if (!std::isfinite(joints.position[k]) || (cfg.velocities && !std::isfinite(joints.velocity[k])))
      bad("joint_states: " + joint_names[j] + " is not finite");
    idx[j] = k;
  }
  const double q[4] = {goal.orientation.w, goal.orientation.x, goal.orientation.y, goal.orientation.z};
  for (double v : q)
    if (!std::isfinite(v)) bad("goal: orientation is not finite");
  tgrl::Vec o;
  for (float f : tactile.values) {
    switch (cfg.touch) {
      case tgrl::envs::HandPenConfig::Touch::Raw: o.push_back(f); break;
      case tgrl::envs::HandPenConfig::Touch::Log: o.push_back(static_cast<float>(std::log1p(std::max(0.0, double(f))))); break;
      case tgrl::envs::HandPenConfig::Touch::Boolean: o.push_back(f > 0.0f ? 1.0f : 0.0f); break;
    }
  }
  for (size_t k : idx) o.push_back(static_cast<float>(joints.position[k]));
  if (cfg.velocities)
    for (size_t k : idx) o.push_back(static_cast<float>(std::clamp(joints.velocity[k], -kVelClip, kVelClip)));
  if (cfg.prev_action) o.insert(o.end(), prev_action.begin(), prev_action.end());
  if (cfg.student_goal)
    for (double v : q) o.push_back(static_cast<float>(v));
  return o;
}

void check_finite(const float* v, size_t n, const std::string& what) {
  for (size_t i = 0; i < n; ++i)
    if (!std::isfinite(v[i])) bad(what + "[" + std::to_string(i) + "] is not finite");
}

tgrl::EnvObservation to_msg(const tgrl::Vec& data, const tgrl::ObsSpec& spec, const StepIndex& idx,
                            const std_msgs::Header& header) {
  tgrl::EnvObservation m;
  m.header = header;
  m.episode_seed = idx.episode_seed;
  m.episode = idx.episode;
  m.step = idx.step;
  m.step_id = idx.step_id;
  m.done = idx.done;
  m.data = data;
  m.shape = spec.shape;
  return m;
}

tgrl::EnvStepResult to_msg(const tgrl::StepResult& r, const StepIndex& acted_on, const std_msgs::Header& header) {
  tgrl::EnvStepResult m;
  m.header = header;
  m.step_id = acted_on.step_id;
  m.episode = acted_on.episode;
  m.step = acted_on.step;
  m.reward = r.reward;
  m.terminated = r.terminated;
  m.truncated = r.truncated;
  m.success = r.success;
  return m;
}

tgrl::ActionDistribution to_msg(const tgrl::ActionDist& d, uint64_t step_id, const std_msgs::Header& header) {
  tgrl::ActionDistribution m;
  m.header = header;
  m.step_id = step_id;
  m.probs = d.probs;
  m.mean = d.mean;
  m.std = d.std;
  return m;
}

tgrl::Command to_command(const tgrl::Vec& action, uint64_t step_id, const std_msgs::Header& header) {
  tgrl::Command m;
  m.header = header;
  m.step_id = step_id;
  m.action = action;
  return m;
}

tgrl::Vec from_msg(const tgrl::EnvObservation& m, const tgrl::ObsSpec& spec) {
  if (!m.shape.empty() && m.shape != spec.shape)
    bad("observation shape " + tgrl::ObsSpec::shape_string(m.shape) + ", expected " + spec.shape_string());
  if (static_cast<int64_t>(m.data.size()) != spec.size())
    bad("observation has " + std::to_string(m.data.size()) + " values, expected " + std::to_string(spec.size()));
  check_finite(m.data.data(), m.data.size(), "observation.data");
  return tgrl::Vec(m.data.begin(), m.data.end());
}

StepIndex index_of(const tgrl::EnvObservation& m) {
  StepIndex i;
  i.episode_seed = m.episode_seed;
  i.episode = m.episode;
  i.step = m.step;
  i.step_id = m.step_id;
  i.done = m.done;
  return i;
}

tgrl::ActionDist from_msg(const tgrl::ActionDistribution& m, const tgrl::ActionSpec& spec) {
  tgrl::ActionDist d;
  const size_t n = static_cast<size_t>(spec.n);
  if (spec.discrete()) {
    if (m.probs.size() != n)
      bad("action distribution has " + std::to_string(m.probs.size()) + " probabilities, expected " +
          std::to_string(n));
    if (!m.mean.empty() || !m.std.empty()) bad("action distribution for discrete actions has mean/std");
    check_finite(m.probs.data(), n, "probs");
    double sum = 0;
    for (float p : m.probs) {
      if (p < 0.0f || p > 1.0f) bad("action distribution has a probability outside [0, 1]");
      sum += p;
    }
    if (std::abs(sum - 1.0) > 1e-3) bad("action probabilities sum to " + std::to_string(sum) + ", not 1");
    d.probs.assign(m.probs.begin(), m.probs.end());
  } else {
    if (m.mean.size() != n || m.std.size() != n)
      bad("action distribution has " + std::to_string(m.mean.size()) + " means and " +
          std::to_string(m.std.size()) + " stds, expected " + std::to_string(n) + " each");
    if (!m.probs.empty()) bad("action distribution for Box actions has probabilities");
    check_finite(m.mean.data(), n, "mean");
    check_finite(m.std.data(), n, "std");
    for (float s : m.std)
      if (!(s > 0.0f)) bad("action distribution has a std <= 0");
    d.mean.assign(m.mean.begin(), m.mean.end());
    d.std.assign(m.std.begin(), m.std.end());
  }
  return d;
}

tgrl::Vec from_msg(const tgrl::Command& m, const tgrl::ActionSpec& spec) {
  const size_t want = static_cast<size_t>(spec.stored_size());
  if (m.action.size() != want)
    bad("command has " + std::to_string(m.action.size()) + " values, expected " + std::to_string(want));
  check_finite(m.action.data(), m.action.size(), "command.action");
  if (spec.discrete()) {
    const float a = m.action[0];
    if (a != std::floor(a) || a < 0.0f || a >= static_cast<float>(spec.n))
      bad("command action " + std::to_string(a) + " is not an action index in [0, " + std::to_string(spec.n) + ")");
  } else {
    for (size_t i = 0; i < want; ++i) {
      const bool have_bounds = spec.low.size() == want && spec.high.size() == want;
      if (have_bounds && (m.action[i] < spec.low[i] || m.action[i] > spec.high[i]))
        bad("command action[" + std::to_string(i) + "] = " + std::to_string(m.action[i]) + " outside [" +
            std::to_string(spec.low[i]) + ", " + std::to_string(spec.high[i]) + "]");
    }
  }
  return tgrl::Vec(m.action.begin(), m.action.end());
}

tgrl::StepResult from_msg(const tgrl::EnvStepResult& m) {
  if (!std::isfinite(m.reward)) bad("step result reward is not finite");
  tgrl::StepResult r;
  r.reward = m.reward;
  r.terminated = m.terminated;
  r.truncated = m.truncated;
  r.success = m.success;
  return r;
}

}  // namespace tgrl_ros
