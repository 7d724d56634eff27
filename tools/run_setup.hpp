// Builds a training run from one validated YAML tree: the top-level keys are
//   seed, threads, env: {...}, teacher: {...}, algo: {...}, train: {...}
// Shared by tgrl_train and the ROS learner node (same validation for files, overrides, rosparams).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "tgrl_core/trainer.hpp"

namespace tgrl {

struct RunSetup {
  uint64_t seed = 0;
  int threads = 1;
  std::unique_ptr<Trainer> trainer;
};

/// Substitutes the training / evaluation environment and the teacher (the ROS learner puts proxies
/// of remote sim and teacher nodes here). Each hook gets the component built locally from the same
/// validated config (its specs size the networks) and returns its replacement; an unset hook keeps
/// the local one. The teacher hook is called first, and only when the config has a teacher.
/// Collector hooks get the collector's index (1 .. train.collectors - 1; 0 is the main env).
struct RunHooks {
  std::function<std::unique_ptr<Env>(const Env& local)> env, eval_env;
  std::function<std::unique_ptr<Teacher>(const Env& local_env)> teacher;
  std::function<std::unique_ptr<Env>(size_t index, const Env& local)> collector_env;
  std::function<std::unique_ptr<Teacher>(size_t index, const Env& local_env)> collector_teacher;
};

/// `source` names the file for error messages. Throws ConfigError on any invalid key.
RunSetup build_run(YAML::Node root, const std::string& source, const std::string& out_dir,
                   const RunHooks& hooks = {});

/// Loads `path`, applies `overrides` ("a.b=v"), and builds the run.
RunSetup build_run_from_file(const std::string& path, const std::vector<std::string>& overrides,
                             const std::string& out_dir, const uint64_t* seed_override,
                             const RunHooks& hooks = {});

}  // namespace tgrl
