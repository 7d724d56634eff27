#include "run_setup.hpp"

#include "tgrl_core/algorithm.hpp"
#include "tgrl_envs/registry.hpp"

namespace tgrl {

RunSetup build_run(YAML::Node root, const std::string& source, const std::string& out_dir,
                   const RunHooks& hooks) {
  ConfigReader top(root, source);
  RunSetup s;
  s.seed = static_cast<uint64_t>(top.get_int("seed", 0, 0, int64_t(1) << 62));
  s.threads = static_cast<int>(top.get_int("threads", 1, 1, 256));
  set_compute_threads(s.threads);
  auto env = envs::make_env(top.child("env"));
  auto eval_env = envs::make_env(top.child("env"));
  ConfigReader tsec = top.child("teacher");
  std::unique_ptr<Teacher> teacher = envs::make_teacher(*env, tsec);
  AlgorithmContext ctx{env->student_obs_spec(), env->action_spec(), s.seed};
  ConfigReader asec = top.child("algo");
  auto algo = make_algorithm(ctx, asec);
  if (!teacher && algo->needs_teacher())
    tsec.fail("name", "'none', but algorithm '" + algo->name() + "' needs a teacher");
  TrainConfig tc = TrainConfig::from(top.child("train"));
  top.finish();
  if (hooks.teacher) teacher = hooks.teacher(*env);
  if (hooks.eval_env) eval_env = hooks.eval_env(*eval_env);
  if (hooks.env) env = hooks.env(*env);
  s.trainer = std::make_unique<Trainer>(tc, std::move(env), std::move(eval_env), std::move(teacher), std::move(algo),
                                        out_dir, s.seed);
  return s;
}

RunSetup build_run_from_file(const std::string& path, const std::vector<std::string>& overrides,
                             const std::string& out_dir, const uint64_t* seed_override,
                             const RunHooks& hooks) {
  YAML::Node root = load_yaml_file(path);
  for (const auto& o : overrides) apply_override(root, o);
  if (seed_override) root["seed"] = *seed_override;
  return build_run(root, path, out_dir, hooks);
}

}  // namespace tgrl
