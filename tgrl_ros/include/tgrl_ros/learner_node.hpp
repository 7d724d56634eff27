// learner_node: trains with the same Trainer and the same config assembly (tools/run_setup) as
// tgrl_train. By default the training env and the teacher are proxies of the sim and teacher nodes
// of the first namespace in ~namespaces (RosEnv / RosTeacher over a SimLink, lockstep by step id);
// evaluation episodes run through the same link (so the reported success is measured through the
// graph). With ~in_process: true everything runs in-process (no sim node needed).
//   publishes  training_stats (TrainingStats, after every iteration)
//              policy_snapshot (PolicySnapshot, latched; after every checkpoint and at the end)
// Private parameters:
//   ~config, ~overrides, ~seed   the run configuration (node_config.hpp), validated like tgrl_train's
//   ~out                         output directory (default runs/ros_latest): metrics.csv,
//                                final_eval.json, policy.pt, checkpoint.tgrl, snapshot.tgrl
//   ~resume                      continue from <out>/checkpoint.tgrl if it exists (default false)
//   ~in_process                  default false
//   ~namespaces                  sim namespaces (list or space-separated); default: ~ns_prefix +
//                                0..~num_sims-1, i.e. [sim0]. Each collects in its own thread
//                                (train.collectors is set to their number; evaluation uses the
//                                first). One namespace reproduces in-process training exactly;
//                                N namespaces reproduce in-process train.collectors=N.
//   ~step_timeout, ~reset_timeout, ~connect_timeout   seconds (5, 10, 60)
//   ~wait_for_stats_subscribers  once the sim links are up and before the Trainer exists (so
//                                outside the run's wall clock), wait up to ~connect_timeout
//                                until training_stats has this many subscribers,
//                                so that they see every message (default 0: do not wait; the
//                                train_smoke rostest and train.launch record:=true set 1)
//   ~poll_wait                   s to poll for an awaited step before blocking (default 0; spin.hpp)
#pragma once
#include <memory>
#include <string>
#include <vector>

#include <ros/ros.h>

#include "tgrl_core/trainer.hpp"
#include "tgrl_ros/ros_env.hpp"

namespace tgrl_ros {

class LearnerNode {
 public:
  /// Builds the run; throws tgrl::ConfigError / std::runtime_error on bad parameters.
  LearnerNode(ros::NodeHandle nh, ros::NodeHandle pnh);
  /// Trains to the budget (or until shutdown); returns the process exit code.
  int run();

 private:
  void publish_stats();
  void publish_snapshot();
  void wait_for_stats_subscribers() const;

  ros::NodeHandle nh_, pnh_;
  std::string out_, env_name_;
  bool in_process_ = false;
  int wait_for_stats_subscribers_ = 0;
  double connect_timeout_ = 60.0;
  std::vector<std::shared_ptr<SimLink>> links_;
  std::unique_ptr<tgrl::Trainer> trainer_;
  ros::Publisher stats_pub_, snapshot_pub_;
  uint32_t snapshot_version_ = 0;
  int64_t last_steps_ = 0;
  double last_wall_ = 0;
};

}  // namespace tgrl_ros
