// Run configuration for the nodes, from private parameters, validated by the same ConfigReader as
// tgrl_train's files and CLI overrides:
//   ~config     path of a run YAML (seed, env:, teacher:, algo:, train:), e.g. config/tiger_door/tgrl.yaml
//   ~env        environment name (alternative to ~config for the nodes that only need env:)
//   ~overrides  "a.b=value" assignments: a list, or one string separated by spaces
//   ~seed       overrides the file's top-level `seed` (>= 0; -1 keeps it)
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include <ros/node_handle.h>
#include <yaml-cpp/yaml.h>

namespace tgrl_ros {

struct NodeConfig {
  YAML::Node root;
  std::string source;  // the file name (or "rosparam") for error messages
  std::vector<std::string> overrides;
};

/// Throws tgrl::ConfigError when neither ~config nor (if allowed) ~env is given, the file is
/// invalid, or an override is malformed. Logs the resolved values.
NodeConfig load_node_config(const ros::NodeHandle& pnh, bool env_name_suffices, const std::string& logger);

/// ~poll_wait: seconds a lockstep node polls for its next message before blocking (spin.hpp),
/// in [0, 0.1]; `def` when unset. Throws tgrl::ConfigError outside the range.
double get_poll_wait(const ros::NodeHandle& pnh, double def);

/// Queue depth of a topic that carries one message per observation of an episode
/// (privileged/observation, teacher/action): two full-length episodes (2 (max_steps + 1)), at least
/// 100. With deferred labels the learner runs up to an episode ahead of the teacher's labels, so a
/// teacher that gets no CPU for a while must hold a whole episode; a shorter queue drops the oldest
/// messages, silently (roscpp).
uint32_t episode_queue_size(int max_steps);

/// A list-or-string parameter as a list of strings (empty if unset).
std::vector<std::string> get_string_list(const ros::NodeHandle& pnh, const std::string& name);

}  // namespace tgrl_ros
