// Builds a training run from one validated YAML tree: the top-level keys are
//   seed, threads, env: {...}, teacher: {...}, algo: {...}, train: {...}
// Shared by tgrl_train and the ROS learner node (same validation for files, overrides, rosparams).
#pragma once
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "tgrl_core/trainer.hpp"

namespace tgrl {

struct RunSetup {
  uint64_t seed = 0;
  int threads = 1;
  std::unique_ptr<Trainer> trainer;
  YAML::Node config;  // the tree the run was built from (file + overrides + seed), for run_info.yaml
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

/// Environment variables that select numerical kernels or thread counts. A run repeats exactly
/// only with the same ones on the same kind of CPU (README, Design decisions: "Exact repeats").
const std::vector<std::string>& numeric_env_vars();

/// Appends one entry to `<out_dir>/run_info.yaml` (written atomically; nothing if out_dir is
/// empty): the UTC time, host, CPU model, `command`, the env step the run starts from (0, or where
/// a checkpoint resumed it), the numeric_env_vars() that are set, and `run.config`. Every start of
/// a run gets its own entry, so a resume with a new budget keeps the first start's record. A
/// run_info.yaml that does not parse is an error naming the file and line (it is not overwritten).
void record_run_start(const std::string& out_dir, const RunSetup& run, const std::string& command);

}  // namespace tgrl
