// Proxies that let the unchanged tgrl::Trainer train through a sim node and a teacher node.
//
// SimLink: the learner's connection to one sim namespace (e.g. /sim0), with its own callback
// queue, serviced only by the thread that waits on it (so several links can run in parallel
// threads without locks).
//   reset(seed): calls the sim's `reset` service; the returned observation's step id becomes current.
//   step(a):     publishes Command{current step id, a} and waits for the sim's EnvTransition of
//                that id (its EnvStepResult and the EnvObservation of id + 1, in one message).
//   label():     waits for the teacher's ActionDistribution for exactly the current step id.
//   episode_labels(n): the labels of the episode's n observations (step ids from the reset
//                observation's on), waiting only for those not in yet. With defer_labels (the
//                default) the Trainer asks once per episode, so the learner acts on each
//                observation as soon as it arrives and the teacher node labels in parallel: the
//                teacher is off the step's critical path.
// Anything that does not arrive within ~step_timeout seconds throws tgrl::EpisodeAborted: the
// Trainer drops the partial episode and collects another one, so no step is ever trained on with
// a missing or stale label (labels are matched by step id; ids never repeat within a sim run).
// Malformed messages are dropped with a throttled warning (and then time out).
#pragma once
#include <cstdint>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ros/callback_queue.h>
#include <ros/ros.h>

#include "tgrl/ActionDistribution.h"
#include "tgrl/EnvObservation.h"
#include "tgrl/EnvTransition.h"
#include "tgrl_core/env.hpp"
#include "tgrl_core/teacher.hpp"

namespace tgrl_ros {

struct LinkOptions {
  double step_timeout = 5.0;      // s to wait for a step's result / a label
  double reset_timeout = 10.0;    // s for the reset service call
  double connect_timeout = 30.0;  // s to wait for the sim and teacher nodes at start
  bool need_teacher = true;       // wait for a teacher/action publisher at start
  bool defer_labels = true;       // RosTeacher collects the episode's labels at its end (see above)
  double poll_wait = 0.0;         // s to poll (yielding) for an awaited message before blocking (spin.hpp)
};

/// Thrown when ROS shuts down while a link waits (not an EpisodeAborted: training stops).
struct Shutdown : std::runtime_error {
  using std::runtime_error::runtime_error;
};

class SimLink {
 public:
  /// `ns` is the sim's namespace ("sim0", "/robot1/sim"); specs come from the locally built env.
  SimLink(const std::string& ns, const tgrl::Env& spec_env, LinkOptions opt);
  /// Blocks until the reset service, the command subscriber and the transition (and
  /// teacher/action) publishers are connected. Throws std::runtime_error after connect_timeout.
  void wait_connected();
  tgrl::Observation reset(uint64_t seed);
  tgrl::StepResult step(const tgrl::Vec& action);
  tgrl::ActionDist label();
  std::vector<tgrl::ActionDist> episode_labels(size_t n);
  bool defer_labels() const { return opt_.defer_labels; }
  const std::string& ns() const { return ns_; }
  uint64_t current_step_id() const { return current_; }
  uint64_t steps() const { return steps_; }

 private:
  void on_transition(const tgrl::EnvTransition::ConstPtr& m);
  void on_label(const tgrl::ActionDistribution::ConstPtr& m);
  /// Services the queue until `ready()` or the timeout (then throws EpisodeAborted with `what`).
  template <class Ready>
  void wait_for(Ready ready, double timeout, const std::string& what);
  void prune();
  /// Waits for the teacher's label of step `id` (dropping malformed ones); EpisodeAborted on timeout.
  tgrl::ActionDist label_for(uint64_t id);

  std::string ns_;
  LinkOptions opt_;
  tgrl::ObsSpec student_;
  tgrl::ActionSpec action_;
  ros::CallbackQueue queue_;
  ros::NodeHandle nh_;
  ros::Publisher cmd_pub_;
  ros::Subscriber transition_sub_, label_sub_;
  ros::ServiceClient reset_client_;
  std::map<uint64_t, tgrl::EnvTransition::ConstPtr> transitions_;  // by result.step_id
  std::map<uint64_t, tgrl::ActionDistribution::ConstPtr> labels_;
  size_t label_cap_;  // the label queue's depth (node_config.hpp: two full-length episodes)
  uint64_t current_ = 0;
  uint64_t episode_start_ = 0;  // the reset observation's step id (labels are kept from here)
  bool active_ = false;
  uint64_t steps_ = 0, rejected_ = 0;
};

/// tgrl::Env over a SimLink (specs copied from the locally built env). Observation::teacher is
/// left empty: the privileged observation goes from the sim to the teacher node only.
class RosEnv : public tgrl::Env {
 public:
  RosEnv(std::shared_ptr<SimLink> link, const tgrl::Env& spec_env);
  std::string name() const override { return name_; }
  tgrl::ObsSpec student_obs_spec() const override { return student_; }
  tgrl::ObsSpec teacher_obs_spec() const override { return teacher_; }
  tgrl::ActionSpec action_spec() const override { return action_; }
  int max_steps() const override { return max_steps_; }
  tgrl::Observation reset(uint64_t seed) override { return link_->reset(seed); }
  tgrl::StepResult step(const tgrl::Vec& action) override { return link_->step(action); }

 private:
  std::shared_ptr<SimLink> link_;
  std::string name_;
  tgrl::ObsSpec student_, teacher_;
  tgrl::ActionSpec action_;
  int max_steps_;
};

/// tgrl::Teacher answering with the teacher node's label for the link's current step id. reset()
/// is a no-op: the teacher node resets itself from the episode seed in the observation.
class RosTeacher : public tgrl::Teacher {
 public:
  explicit RosTeacher(std::shared_ptr<SimLink> link) : link_(std::move(link)) {}
  tgrl::ActionDist act(const tgrl::Vec& teacher_obs) override {
    (void)teacher_obs;
    return link_->label();
  }
  bool deferred() const override { return link_->defer_labels(); }
  std::vector<tgrl::ActionDist> episode_labels(size_t n) override { return link_->episode_labels(n); }

 private:
  std::shared_ptr<SimLink> link_;
};

}  // namespace tgrl_ros
