// sim_node: hosts any registered environment and serves it on the step-id protocol.
//   publishes  observation (EnvObservation, student), privileged/observation (teacher's),
//              step_result (EnvStepResult), transition (EnvTransition: a step's result and the
//              observation after it in one message, what the learner waits for)
//   subscribes command (Command for a step id)
//   service    reset (Reset: seed -> first observation)
// Private parameters: ~config / ~env / ~overrides / ~seed (node_config.hpp; only `env:` is read),
//   ~mode      lockstep (default): steps as soon as the Command for the current step id arrives;
//              commands for any other step id are refused (throttled warning).
//              realtime: steps at ~rate Hz with the latest valid command of the episode (zero-order
//              hold); while there is none it holds and re-publishes the current observation
//              every tick. Episodes restart by themselves with seeds ~seed, ~seed + 1, ... (the
//              reset service still works).
//   ~rate      realtime rate in Hz (default 25)
//   ~frame_id  header frame id (default "world")
//   ~poll_wait s to poll for the next command after each callback before blocking (spin.hpp;
//              default 0: block at once, as ros::spin)
// For hand_pen it also publishes joint_states, tactile, privileged/{pen,goal}_pose and tf, and sets
// robot_description (tgrl_ros/hand_publisher.hpp).
// Malformed commands (size, NaN/Inf, out of range) are refused with a throttled warning; the node
// never dies of a message.
#pragma once
#include <cstdint>
#include <memory>
#include <optional>
#include <string>

#include <ros/ros.h>

#include "tgrl/Command.h"
#include "tgrl/Reset.h"
#include "tgrl_core/env.hpp"
#include "tgrl_ros/convert.hpp"
#include "tgrl_ros/hand_publisher.hpp"

namespace tgrl_ros {

class SimNode {
 public:
  enum class Mode { Lockstep, Realtime };
  /// Throws tgrl::ConfigError on invalid parameters.
  SimNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  virtual ~SimNode() = default;
  const tgrl::Env& env() const { return *env_; }
  /// ~poll_wait: what main() passes to spin_polling (default 0).
  double poll_wait() const { return poll_wait_; }

 protected:
  /// Hook for env-specific topics, called after every reset and step with the same stamp as the
  /// observation: the Shadow Hand's joint_states, tactile, privileged pen/goal poses and tf go here
  /// (HandPublisher, made by the constructor when the env is a tgrl::envs::HandPen).
  virtual void publish_extras(const tgrl::Env& env, const ros::Time& stamp);

 private:
  bool on_reset(tgrl::Reset::Request& req, tgrl::Reset::Response& res);
  void on_command(const tgrl::Command::ConstPtr& msg);
  void on_timer(const ros::TimerEvent& ev);
  /// Resets the env and publishes the first observation; returns it.
  tgrl::EnvObservation start_episode(uint64_t seed);
  void do_step(const tgrl::Vec& action);
  /// Publishes `o` (for a step with its `result`: first the two as one transition, then each).
  void publish_observation(const tgrl::Observation& o, const std_msgs::Header& h,
                           const tgrl::EnvStepResult* result = nullptr);

  ros::NodeHandle nh_, pnh_;
  std::unique_ptr<tgrl::Env> env_;
  tgrl::ObsSpec student_spec_, teacher_spec_;
  tgrl::ActionSpec action_spec_;
  Mode mode_ = Mode::Lockstep;
  std::string frame_id_;
  double poll_wait_ = 0;
  ros::Publisher obs_pub_, priv_pub_, result_pub_, transition_pub_;
  ros::Subscriber cmd_sub_;
  ros::ServiceServer reset_srv_;
  ros::Timer timer_;
  std::unique_ptr<HandPublisher> hand_;  // env hand_pen only

  double wait_teacher_s_ = 0;  // lockstep + a teacher in the config: first reset waits for its subscription
  bool active_ = false;          // an episode is running (reset done, not ended)
  bool started_ = false;         // at least one episode was started
  StepIndex cur_;                // index of the current (last published) observation
  uint64_t next_step_id_ = 0;
  uint64_t episode_first_id_ = 0;
  uint32_t episodes_ = 0;
  uint64_t auto_seed_ = 0;       // realtime: seed of the next automatic episode
  std::optional<tgrl::Vec> latest_;  // realtime: latest valid command of this episode
  tgrl::Observation last_obs_;       // the current observation (realtime re-publishes it while holding)
  uint64_t steps_ = 0, rejected_ = 0;
};

}  // namespace tgrl_ros
