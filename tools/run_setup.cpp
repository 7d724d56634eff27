#include "run_setup.hpp"

#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <ctime>
#include <filesystem>
#include <fstream>

#include "tgrl_core/algorithm.hpp"
#include "tgrl_core/checkpoint.hpp"
#include "tgrl_envs/registry.hpp"

namespace tgrl {

RunSetup build_run(YAML::Node root, const std::string& source, const std::string& out_dir,
                   const RunHooks& hooks) {
  ConfigReader top(root, source);
  RunSetup s;
  s.config = YAML::Clone(root);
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
  // train.collectors - 1 extra env + teacher pairs collecting in parallel threads.
  std::vector<std::pair<std::unique_ptr<Env>, std::unique_ptr<Teacher>>> extra;
  for (int64_t i = 1; i < tc.collectors; ++i) {
    auto e = envs::make_env(top.child("env"));
    auto t = envs::make_teacher(*e, top.child("teacher"));
    extra.emplace_back(std::move(e), std::move(t));
  }
  top.finish();
  if (hooks.teacher && teacher) teacher = hooks.teacher(*env);  // (teacher 'none' stays none)
  if (hooks.eval_env) eval_env = hooks.eval_env(*eval_env);
  for (size_t i = 0; i < extra.size(); ++i) {
    auto& [e, t] = extra[i];
    if (hooks.collector_teacher && t) t = hooks.collector_teacher(i + 1, *e);
    if (hooks.collector_env) e = hooks.collector_env(i + 1, *e);
  }
  if (hooks.env) env = hooks.env(*env);
  s.trainer = std::make_unique<Trainer>(tc, std::move(env), std::move(eval_env), std::move(teacher), std::move(algo),
                                        out_dir, s.seed);
  for (auto& [e, t] : extra) s.trainer->add_collector(std::move(e), std::move(t));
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

const std::vector<std::string>& numeric_env_vars() {
  // OPENBLAS_CORETYPE and ATEN_CPU_CAPABILITY pick the kernels; the rest set thread counts.
  static const std::vector<std::string> names{"OPENBLAS_CORETYPE", "ATEN_CPU_CAPABILITY", "OPENBLAS_NUM_THREADS",
                                              "OMP_NUM_THREADS", "MKL_NUM_THREADS"};
  return names;
}

namespace {
std::string utc_now() {
  const std::time_t t = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm tm{};
  gmtime_r(&t, &tm);
  char buf[32];
  std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", &tm);
  return buf;
}

std::string cpu_model() {
  std::ifstream in("/proc/cpuinfo");
  for (std::string line; std::getline(in, line);)
    if (line.rfind("model name", 0) == 0) {
      const auto colon = line.find(':');
      if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
    }
  return "unknown";
}
}  // namespace

void record_run_start(const std::string& out_dir, const RunSetup& run, const std::string& command) {
  if (out_dir.empty()) return;
  const std::string path = out_dir + "/run_info.yaml";
  YAML::Node info = std::filesystem::exists(path) ? load_yaml_file(path) : YAML::Node(YAML::NodeType::Map);
  if (!info.IsMap() || (info["starts"] && !info["starts"].IsSequence()))
    throw std::runtime_error(path + ": not a run_info file (expected a map with a 'starts' list)");
  YAML::Node start(YAML::NodeType::Map);
  start["time"] = utc_now();
  char host[256] = {0};
  start["host"] = gethostname(host, sizeof host - 1) == 0 ? std::string(host) : std::string("unknown");
  start["cpu"] = cpu_model();
  start["command"] = command;
  start["from_env_step"] = run.trainer ? run.trainer->env_steps() : 0;
  YAML::Node vars(YAML::NodeType::Map);
  for (const auto& name : numeric_env_vars())
    if (const char* v = std::getenv(name.c_str())) vars[name] = std::string(v);
  start["environment"] = vars;
  start["config"] = run.config;
  info["starts"].push_back(start);
  YAML::Emitter out;
  out << info;
  std::filesystem::create_directories(out_dir);  // (the Trainer makes it too, but not every caller has one)
  write_file_atomic(path, std::string(out.c_str()) + "\n");
}

}  // namespace tgrl
